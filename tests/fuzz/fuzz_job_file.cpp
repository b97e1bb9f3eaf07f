// Feeds arbitrary bytes to the production job parser and, for a job that
// parsed, a part id from a file name and a sidecar: each must accept or throw
// InputError, never crash, hang or read out of bounds.
#include <cstddef>
#include <cstdint>
#include <string>

#include "algorithms/core/error.h"
#include "production/job.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const wb::production::Job job = wb::production::parseJob(text, "fuzz/job.json");
    if (job.command.empty() || job.part_type.empty() || job.station.empty()) __builtin_trap();
    wb::production::partIdOf(job, "/in/P123_left.pcd", nullptr);
  } catch (const wb::InputError&) {
  }
  return 0;
}
