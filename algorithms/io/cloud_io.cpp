// Format dispatch: by options.format or the file extension.
#include "algorithms/io/cloud_io.h"

#include <cmath>
#include <limits>

#include "algorithms/core/atomic_file.h"
#include "algorithms/io/io_detail.h"

namespace wb {

using namespace io_detail;

const std::vector<std::string>& knownCloudExtensions() {
  static const std::vector<std::string> e{".pcd", ".ply", ".xyz", ".asc", ".csv", ".pts", ".txt"};
  return e;
}

std::string knownCloudExtensionList() {
  std::string s;
  for (const auto& e : knownCloudExtensions()) s += (s.empty() ? "" : ", ") + e;
  return s;
}

namespace {

// "pcd", "ply" or "text"; throws for anything else.
std::string formatFor(const std::string& source, const CloudReadOptions& options) {
  std::string f;
  if (!options.format.empty()) {
    f = "." + toLower(options.format);
  } else {
    f = lowerExtension(source);
  }
  if (f == ".pcd") return "pcd";
  if (f == ".ply") return "ply";
  for (const auto& e : knownCloudExtensions())
    if (f == e) return "text";
  if (!options.format.empty())
    throwInput(source, "unknown cloud format " + quote(options.format) + " (known: " + knownCloudExtensionList() + ")");
  throwInput(source, (f.empty() ? std::string("no file extension") : "unknown cloud file extension " + quote(f)) +
                         " (known: " + knownCloudExtensionList() + ")");
}

// Drops the points a reader passed on that no stage can use (see
// CloudReadOptions). One pass that only reads when nothing is dropped.
std::shared_ptr<Cloud> dropUnusablePoints(std::shared_ptr<Cloud> cloud, const CloudReadOptions& options) {
  const float limit = float(std::min(options.max_coordinate, double(std::numeric_limits<float>::max())));
  const auto far = [limit](const pcl::PointXYZ& p) {
    return !(std::abs(p.x) <= limit && std::abs(p.y) <= limit && std::abs(p.z) <= limit);
  };
  const auto zero = [&options](const pcl::PointXYZ& p) {
    return options.drop_zeros && p.x == 0 && p.y == 0 && p.z == 0;
  };
  const auto& pts = cloud->points->points;
  std::size_t bad = 0;
  for (const auto& p : pts) bad += far(p) || zero(p);
  if (bad == 0) return cloud;
  Indices keep;
  keep.reserve(pts.size() - bad);
  std::size_t nFar = 0, nZero = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (far(pts[i]))
      ++nFar;
    else if (zero(pts[i]))
      ++nZero;
    else
      keep.push_back(int(i));
  }
  std::shared_ptr<Cloud> out = cloud->subset(keep);
  out->dropped = cloud->dropped + nFar + nZero;
  out->dropped_far = cloud->dropped_far + nFar;
  out->dropped_zero = cloud->dropped_zero + nZero;
  return out;
}

}  // namespace

std::shared_ptr<Cloud> parseCloud(std::string_view bytes, const std::string& source, const CloudReadOptions& options,
                                  Progress& progress) {
  if (!(options.max_coordinate > 0)) throwInput(source, "the largest coordinate allowed must be positive");
  const std::string format = formatFor(source, options);
  std::shared_ptr<Cloud> cloud = format == "pcd"   ? parsePcd(bytes, source, progress)
                                 : format == "ply" ? parsePly(bytes, source, progress)
                                                   : parseTextCloud(bytes, source, options, progress);
  return dropUnusablePoints(std::move(cloud), options);
}

std::shared_ptr<Cloud> readCloud(const std::string& path, const CloudReadOptions& options, Progress& progress) {
  formatFor(path, options);  // an unknown extension fails before the file is read
  progress.setStep("reading points");
  const FileBytes file(path);
  return parseCloud(file.view(), path, options, progress);
}

void checkCloudOutputName(const std::string& path) {
  const std::string ext = lowerExtension(path);
  if (ext == ".pcd" || ext == ".ply") return;
  throwInput(path, (ext.empty() ? std::string("no file extension") : "cannot write clouds as " + quote(ext)) +
                       " (known: .pcd, .ply)");
}

void writeCloud(const Cloud& cloud, const std::string& path, AtomicFileSet& files) {
  checkCloudOutputName(path);  // before a file is made
  const bool pcd = lowerExtension(path) == ".pcd";
  files.add(path, [&](std::ostream& out) {
    try {
      if (pcd)
        writePcd(cloud, out, PcdEncoding::Binary);
      else
        writePly(cloud, out, true);
    } catch (const InputError& e) {
      throwInput(path, e.what());
    }
  });
}

void writeCloud(const Cloud& cloud, const std::string& path) {
  AtomicFileSet files;
  writeCloud(cloud, path, files);
  files.commit();
}

}  // namespace wb
