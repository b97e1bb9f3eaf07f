#pragma once
// Wall-clock milliseconds since t0: the timing_ms of every stage's result.
#include <chrono>

namespace wb {

inline double msSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

// The milliseconds since t, and t moved to now: one step's time after another's.
inline double lapMs(std::chrono::steady_clock::time_point& t) {
  const auto now = std::chrono::steady_clock::now();
  const double ms = std::chrono::duration<double, std::milli>(now - t).count();
  t = now;
  return ms;
}

}  // namespace wb
