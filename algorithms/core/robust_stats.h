#pragma once
// The medians the stages use for robust scales and centres.
#include <algorithm>
#include <cstddef>
#include <vector>

namespace wb {

// The element at n / 2 in sorted order (for an even count the upper of the two middle values); 0 when empty.
inline double upperMedian(std::vector<double> v) {
  if (v.empty()) return 0;
  const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

// The median (for an even count the mean of the two middle values); 0 when empty.
inline double median(std::vector<double> v) {
  if (v.empty()) return 0;
  const std::size_t n = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(n), v.end());
  if (v.size() % 2 == 1) return v[n];
  return 0.5 * (v[n] + *std::max_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(n)));
}

}  // namespace wb
