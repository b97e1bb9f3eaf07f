#include "algorithms/core/cloud.h"

#include <stdexcept>

namespace wb {

Cloud::Cloud() : points(new pcl::PointCloud<pcl::PointXYZ>) {}

std::vector<std::string> Cloud::fieldNames() const {
  std::vector<std::string> f{"x", "y", "z"};
  if (hasIntensity()) f.push_back("intensity");
  if (hasRgb()) f.insert(f.end(), {"r", "g", "b"});
  if (hasNormals()) f.insert(f.end(), {"normal_x", "normal_y", "normal_z"});
  if (hasLabel()) f.push_back("label");
  if (hasDistance()) f.push_back("distance");
  return f;
}

bool Cloud::hasField(const std::string& name) const {
  for (const auto& f : fieldNames())
    if (f == name) return true;
  return false;
}

float Cloud::field(const std::string& name, std::size_t i) const {
  const auto& p = (*points)[i];
  if (name == "x") return p.x;
  if (name == "y") return p.y;
  if (name == "z") return p.z;
  if (name == "intensity") return intensity.at(i);
  if (name == "r") return float((rgb.at(i) >> 16) & 0xff);
  if (name == "g") return float((rgb.at(i) >> 8) & 0xff);
  if (name == "b") return float(rgb.at(i) & 0xff);
  if (name == "normal_x") return normals.at(i).x();
  if (name == "normal_y") return normals.at(i).y();
  if (name == "normal_z") return normals.at(i).z();
  if (name == "label") return float(label.at(i));
  if (name == "distance") return distance.at(i);
  throw std::logic_error("Cloud::field: unknown field " + name);
}

std::shared_ptr<Cloud> Cloud::subset(const Indices& idx) const {
  auto out = std::make_shared<Cloud>();
  out->source = source;
  out->points->resize(idx.size());
  for (std::size_t k = 0; k < idx.size(); ++k) (*out->points)[k] = (*points)[idx[k]];
  out->points->width = static_cast<std::uint32_t>(idx.size());
  out->points->height = 1;
  out->points->is_dense = true;
  auto pick = [&](const auto& src, auto& dst) {
    if (src.empty()) return;
    dst.resize(idx.size());
    for (std::size_t k = 0; k < idx.size(); ++k) dst[k] = src[idx[k]];
  };
  pick(intensity, out->intensity);
  pick(rgb, out->rgb);
  pick(normals, out->normals);
  pick(label, out->label);
  pick(distance, out->distance);
  out->width = width;
  out->height = height;
  pick(pixel, out->pixel);
  return out;
}

void Cloud::checkConsistent() const {
  const auto n = size();
  if ((!intensity.empty() && intensity.size() != n) || (!rgb.empty() && rgb.size() != n) ||
      (!normals.empty() && normals.size() != n) || (!label.empty() && label.size() != n) ||
      (!distance.empty() && distance.size() != n))
    throw std::logic_error("Cloud attribute length does not match the point count");
  if (!isOrganised()) {
    if (height != 0 || !pixel.empty()) throw std::logic_error("Cloud: pixels or a height without a width");
    return;
  }
  const std::uint64_t cells = std::uint64_t(width) * height;
  if (pixel.size() != n || n > cells) throw std::logic_error("Cloud: organised, but not one pixel per point");
  for (std::uint32_t p : pixel)
    if (p >= cells) throw std::logic_error("Cloud: a pixel outside the width x height grid");
}

Bounds computeBounds(const Cloud& cloud, const Indices* idx) {
  Bounds b;
  const auto& pts = *cloud.points;
  const std::size_t n = idx ? idx->size() : pts.size();
  if (n == 0) return b;
  Eigen::Array3f lo = Eigen::Array3f::Constant(std::numeric_limits<float>::max());
  Eigen::Array3f hi = -lo;
  for (std::size_t k = 0; k < n; ++k) {
    const auto& p = pts[idx ? (*idx)[k] : k];
    const Eigen::Array3f v(p.x, p.y, p.z);
    lo = lo.min(v);
    hi = hi.max(v);
  }
  b.min = lo.matrix();
  b.max = hi.matrix();
  return b;
}

std::string guessUnit(const Bounds& b) { return b.extent() < 5.0f ? "m" : "mm"; }

}  // namespace wb
