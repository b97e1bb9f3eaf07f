// PCD writer: ascii, binary and binary_compressed, readable by PCL.
#include <limits>
#include <ostream>
#include <string>
#include <vector>

#include "algorithms/core/atomic_file.h"
#include "algorithms/io/cloud_io.h"
#include "algorithms/io/io_detail.h"
#include "algorithms/io/lzf.h"

namespace wb {

using namespace io_detail;

namespace {

std::string pcdHeader(const Cloud& c, const char* data, std::uint64_t width, std::uint64_t height) {
  const bool i = c.hasIntensity(), rgb = c.hasRgb(), n = c.hasNormals();
  std::string fields = "x y z", size = "4 4 4", type = "F F F", count = "1 1 1";
  auto add = [&](const char* name, char t) {
    fields += std::string(" ") + name;
    size += " 4";
    type += std::string(" ") + t;
    count += " 1";
  };
  if (i) add("intensity", 'F');
  if (rgb) add("rgb", 'U');  // packed 0x00RRGGBB as an integer, so no colour is a NaN float
  if (n) {
    add("normal_x", 'F');
    add("normal_y", 'F');
    add("normal_z", 'F');
  }
  if (c.hasLabel()) add("label", 'U');  // PCL's pcl::Label / PointXYZL field
  if (c.hasDistance()) add("distance", 'F');
  return "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS " + fields + "\nSIZE " + size + "\nTYPE " +
         type + "\nCOUNT " + count + "\nWIDTH " + std::to_string(width) + "\nHEIGHT " + std::to_string(height) +
         "\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " + std::to_string(width * height) + "\nDATA " + data + "\n";
}

// The records of a dense file: point k is record k.
struct DenseRecords {
  static constexpr bool kHoles = false;
  std::size_t size() const { return n; }
  std::int64_t operator[](std::size_t k) const { return std::int64_t(k); }
  std::size_t n;
};

// The records of an organised file: one per pixel, the point there or -1
// (written as NaN x y z and normal, 0 intensity and colour: PCL's convention).
struct OrganisedRecords {
  static constexpr bool kHoles = true;
  std::size_t size() const { return grid.size(); }
  std::int64_t operator[](std::size_t k) const { return grid[k]; }
  std::vector<std::int64_t> grid;
};

OrganisedRecords organisedRecords(const Cloud& c) {
  if (!c.isOrganised()) throwInput("", "the cloud is not organised (it has no width x height grid)");
  OrganisedRecords r;
  r.grid.assign(std::size_t(c.width) * c.height, -1);
  for (std::size_t k = 0; k < c.pixel.size(); ++k) {
    std::int64_t& cell = r.grid[c.pixel[k]];
    if (cell >= 0)
      throwInput("", "points " + std::to_string(cell) + " and " + std::to_string(k) + " share pixel (column " +
                         std::to_string(c.pixel[k] % c.width) + ", row " + std::to_string(c.pixel[k] / c.width) +
                         "): not an organised cloud");
    cell = std::int64_t(k);
  }
  return r;
}

template <class Records>
void writeRecords(const Cloud& c, const Records& rec, std::ostream& out, PcdEncoding encoding) {
  const auto& pts = c.points->points;
  const std::size_t n = rec.size();
  const bool hasI = c.hasIntensity(), hasRgb = c.hasRgb(), hasN = c.hasNormals();
  const bool hasL = c.hasLabel(), hasD = c.hasDistance();
  constexpr float kNan = std::numeric_limits<float>::quiet_NaN();
  const pcl::PointXYZ nanPoint(kNan, kNan, kNan);
  const Eigen::Vector3f nanNormal(kNan, kNan, kNan);
  // A dense file has no holes: its loops stay what they were before organised files (no test per point).
  auto hole = [](std::int64_t k) { return Records::kHoles && k < 0; };
  auto point = [&](std::int64_t k) -> const pcl::PointXYZ& { return hole(k) ? nanPoint : pts[std::size_t(k)]; };
  auto intensity = [&](std::int64_t k) { return hole(k) ? 0.0f : c.intensity[std::size_t(k)]; };
  auto rgb = [&](std::int64_t k) { return hole(k) ? 0u : c.rgb[std::size_t(k)]; };
  auto normal = [&](std::int64_t k) -> const Eigen::Vector3f& {
    return hole(k) ? nanNormal : c.normals[std::size_t(k)];
  };
  auto label = [&](std::int64_t k) { return hole(k) ? 0u : c.label[std::size_t(k)]; };
  auto distance = [&](std::int64_t k) { return hole(k) ? kNan : c.distance[std::size_t(k)]; };
  ChunkWriter w(out);

  if (encoding == PcdEncoding::Ascii) {
    for (std::size_t r = 0; r < n; ++r) {
      const std::int64_t k = rec[r];
      const pcl::PointXYZ& p = point(k);
      w.number(p.x), w.put(' '), w.number(p.y), w.put(' '), w.number(p.z);
      if (hasI) w.put(' '), w.number(intensity(k));
      if (hasRgb) w.put(' '), w.number(std::uint64_t(rgb(k)));
      if (hasN)
        for (int d = 0; d < 3; ++d) w.put(' '), w.number(normal(k)[d]);
      if (hasL) w.put(' '), w.number(std::uint64_t(label(k)));
      if (hasD) w.put(' '), w.number(distance(k));
      w.put('\n');
    }
    return;
  }

  if (encoding == PcdEncoding::Binary) {
    for (std::size_t r = 0; r < n; ++r) {
      const std::int64_t k = rec[r];
      const pcl::PointXYZ& p = point(k);
      const float xyz[3] = {p.x, p.y, p.z};
      w.pod(xyz);
      if (hasI) w.pod(intensity(k));
      if (hasRgb) w.pod(rgb(k));
      if (hasN) w.append(normal(k).data(), 3 * sizeof(float));
      if (hasL) w.pod(label(k));
      if (hasD) w.pod(distance(k));
    }
    return;
  }

  // binary_compressed: each field as one column (all x, then all y, ...), LZF compressed.
  std::vector<float> columns;
  const std::size_t nFields = 3 + (hasI ? 1 : 0) + (hasRgb ? 1 : 0) + (hasN ? 3 : 0) + (hasL ? 1 : 0) + (hasD ? 1 : 0);
  if (n > std::numeric_limits<std::uint32_t>::max() / (4 * nFields))
    throwInput("", "binary_compressed PCD holds at most 4 GB of point data; " + std::to_string(n) +
                       " points are too many (use binary)");
  columns.resize(n * nFields);
  float* col = columns.data();
  for (int d = 0; d < 3; ++d, col += n)
    for (std::size_t r = 0; r < n; ++r) col[r] = point(rec[r]).data[d];
  if (hasI) {
    for (std::size_t r = 0; r < n; ++r) col[r] = intensity(rec[r]);
    col += n;
  }
  if (hasRgb) {
    for (std::size_t r = 0; r < n; ++r) {
      const std::uint32_t v = rgb(rec[r]);
      std::memcpy(col + r, &v, 4);
    }
    col += n;
  }
  if (hasN)
    for (int d = 0; d < 3; ++d, col += n)
      for (std::size_t r = 0; r < n; ++r) col[r] = normal(rec[r])[d];
  if (hasL) {
    for (std::size_t r = 0; r < n; ++r) {
      const std::uint32_t v = label(rec[r]);
      std::memcpy(col + r, &v, 4);
    }
    col += n;
  }
  if (hasD) {
    for (std::size_t r = 0; r < n; ++r) col[r] = distance(rec[r]);
    col += n;
  }
  const std::size_t rawSize = columns.size() * sizeof(float);
  const std::string packed = lzf::compress(reinterpret_cast<const std::uint8_t*>(columns.data()), rawSize);
  if (packed.size() > std::numeric_limits<std::uint32_t>::max())
    throwInput("", "binary_compressed PCD holds at most 4 GB of compressed data (use binary)");
  const std::uint32_t sizes[2] = {std::uint32_t(packed.size()), std::uint32_t(rawSize)};
  w.pod(sizes);
  w.append(packed);
}

}  // namespace

void writePcd(const Cloud& c, std::ostream& out, PcdEncoding encoding, PcdLayout layout) {
  checkWritable(c);
  const char* data = encoding == PcdEncoding::Ascii    ? "ascii"
                     : encoding == PcdEncoding::Binary ? "binary"
                                                       : "binary_compressed";
  if (layout == PcdLayout::Organised) {
    const OrganisedRecords rec = organisedRecords(c);  // checked before anything is written
    const std::string header = pcdHeader(c, data, c.width, c.height);
    out.write(header.data(), std::streamsize(header.size()));
    writeRecords(c, rec, out, encoding);
    return;
  }
  const std::string header = pcdHeader(c, data, c.size(), 1);
  out.write(header.data(), std::streamsize(header.size()));
  writeRecords(c, DenseRecords{c.size()}, out, encoding);
}

void writePcd(const Cloud& cloud, const std::string& path, PcdEncoding encoding, PcdLayout layout) {
  writeFileAtomically(path, [&](std::ostream& out) {
    try {
      writePcd(cloud, out, encoding, layout);
    } catch (const InputError& e) {
      throwInput(path, e.what());
    }
  });
}

}  // namespace wb
