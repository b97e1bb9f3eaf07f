// Format dispatch: by options.format or the file extension.
#include "algorithms/io/cloud_io.h"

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

}  // namespace

std::shared_ptr<Cloud> parseCloud(std::string_view bytes, const std::string& source, const CloudReadOptions& options,
                                  Progress& progress) {
  const std::string format = formatFor(source, options);
  if (format == "pcd") return parsePcd(bytes, source, progress);
  if (format == "ply") return parsePly(bytes, source, progress);
  return parseTextCloud(bytes, source, options, progress);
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
