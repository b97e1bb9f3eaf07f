#include "production/scan_folder.h"

#include <algorithm>
#include <filesystem>
#include <system_error>

#include "algorithms/core/atomic_file.h"
#include "algorithms/core/error.h"
#include "algorithms/core/json_input.h"

namespace wb::production {

namespace fs = std::filesystem;

ScanFolder::ScanFolder(std::string folder, std::vector<std::string> extensions, double settle_s)
    : folder_(std::move(folder)),
      extensions_(std::move(extensions)),
      settle_(std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(settle_s))) {}

std::vector<std::string> sidecarsOf(const std::string& scan) {
  const fs::path p(scan);
  const fs::path stem = p.parent_path() / p.stem();
  std::vector<std::string> out;
  for (const fs::path& s : {fs::path(stem.string() + ".json"), fs::path(stem.string() + ".done"),
                            fs::path(scan + ".json"), fs::path(scan + ".done")}) {
    std::error_code ec;
    if (fs::is_regular_file(s, ec) && std::find(out.begin(), out.end(), s.string()) == out.end())
      out.push_back(s.string());
  }
  return out;
}

nlohmann::json sidecarJson(const std::string& scan) {
  for (const auto& s : sidecarsOf(scan))
    if (fs::path(s).extension() == ".json") return parseJson(readFile(s), s);
  return nullptr;
}

std::vector<std::string> ScanFolder::completeScans(Clock::time_point now) {
  std::vector<std::string> present, complete;
  std::error_code ec;
  for (fs::directory_iterator it(folder_, ec), end; !ec && it != end; it.increment(ec)) {
    const fs::path& p = it->path();
    const std::string name = p.filename().string();
    if (name.empty() || name[0] == '.') continue;  // hidden files, rsync's .NAME.XXXXXX temporaries
    std::string ext = p.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
    if (std::find(extensions_.begin(), extensions_.end(), ext) == extensions_.end()) continue;
    std::error_code e2;
    if (!it->is_regular_file(e2)) continue;
    present.push_back(p.string());
  }
  if (ec) throwInput(folder_, "cannot list the folder (" + ec.message() + ")");
  std::sort(present.begin(), present.end());
  for (auto it = seen_.begin(); it != seen_.end();)  // gone meanwhile
    it = std::binary_search(present.begin(), present.end(), it->first) ? std::next(it) : seen_.erase(it);
  for (const auto& scan : present) {
    std::error_code e1, e2;
    const auto size = fs::file_size(scan, e1);
    const auto mtime = fs::last_write_time(scan, e2);
    if (e1 || e2) continue;
    const std::int64_t ns = std::chrono::duration_cast<std::chrono::nanoseconds>(mtime.time_since_epoch()).count();
    auto it = seen_.find(scan);
    if (it == seen_.end() || it->second.size != size || it->second.mtime_ns != ns) {
      seen_[scan] = {size, ns, now};
      it = seen_.find(scan);
    }
    // A sidecar says the producer has finished; otherwise the file must have stopped changing.
    if (!sidecarsOf(scan).empty() || now - it->second.since >= settle_) complete.push_back(scan);
  }
  return complete;
}

namespace {

fs::path freeName(const fs::path& folder, const std::string& name) {
  fs::path target = folder / name;
  const fs::path stem = fs::path(name).stem(), ext = fs::path(name).extension();
  for (int i = 1; fs::exists(target); ++i) target = folder / (stem.string() + "-" + std::to_string(i) + ext.string());
  return target;
}

void moveFile(const fs::path& from, const fs::path& to) {
  std::error_code ec;
  fs::rename(from, to, ec);
  if (ec) throwInput(from.string(), "cannot move it to " + to.parent_path().string() + " (" + ec.message() + ")");
}

}  // namespace

std::string moveScan(const std::string& scan, const std::string& to_folder, const std::string& reason) {
  std::error_code ec;
  fs::create_directories(to_folder, ec);
  if (ec) throwInput(to_folder, "cannot create the folder (" + ec.message() + ")");
  const fs::path folder(to_folder), p(scan);
  const fs::path target = freeName(folder, p.filename().string());
  if (!reason.empty()) writeFileAtomically((folder / (target.stem().string() + ".reason.txt")).string(), reason + "\n");
  // The sidecars first: a watch killed between the two moves finds the scan alone, complete once settled, and
  // already recorded.
  for (const auto& s : sidecarsOf(scan)) {
    const std::string name = fs::path(s).filename().string();
    // NAME.json beside NAME-1.pcd stays NAME-1.json
    const std::string suffix = name.substr(name.find(p.stem().string()) + p.stem().string().size());
    moveFile(s, freeName(folder, target.stem().string() + suffix));
  }
  moveFile(p, target);
  return target.string();
}

}  // namespace wb::production
