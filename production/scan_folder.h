#pragma once
// The watched folder of `weldbench-cli watch`: which files are scans, when a
// scan is complete (a sidecar NAME.json or NAME.done beside it, or its size
// and modification time unchanged for the settle time), and moving a scan
// with its sidecars to done/ or failed/.
#include <chrono>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace wb::production {

class ScanFolder {
 public:
  using Clock = std::chrono::steady_clock;
  ScanFolder(std::string folder, std::vector<std::string> extensions, double settle_s);

  // The scans complete at `now`, by file name. A scan is looked at on every
  // call: a change of size or mtime starts its settle time again.
  std::vector<std::string> completeScans(Clock::time_point now);
  // Scans seen in the folder that are not complete yet (after completeScans).
  std::size_t pending() const { return seen_.size(); }
  // Forget a scan (it was moved away).
  void forget(const std::string& scan) { seen_.erase(scan); }

 private:
  struct Seen {
    std::uintmax_t size;
    std::int64_t mtime_ns;
    Clock::time_point since;
  };
  std::string folder_;
  std::vector<std::string> extensions_;
  Clock::duration settle_;
  std::map<std::string, Seen> seen_;
};

// The sidecars of a scan that exist: NAME.json, NAME.done (NAME without the
// scan's extension) and SCAN.json, SCAN.done.
std::vector<std::string> sidecarsOf(const std::string& scan);
// The scan's sidecar JSON (NAME.json or SCAN.json), or null; InputError naming it when it is not JSON.
nlohmann::json sidecarJson(const std::string& scan);

// Moves the scan's sidecars, then the scan, into `to_folder` (created), a
// name already there getting "-1", "-2", ... With `reason`, writes it first
// as NAME.reason.txt there. Returns the scan's new path.
std::string moveScan(const std::string& scan, const std::string& to_folder, const std::string& reason = "");

}  // namespace wb::production
