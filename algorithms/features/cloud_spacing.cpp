#include "algorithms/features/cloud_spacing.h"

#include <cmath>
#include <vector>

#include "algorithms/features/grid_neighbours.h"

namespace wb {

double meanNeighbourSpacing(const Cloud& cloud, std::size_t samples) {
  const std::size_t n = cloud.size();
  if (n < 2) return 0.0;
  // The grid answers every point's nearest neighbour at once, faster than a
  // kd-tree's build alone, and coincident points (invalid pixels at the
  // origin) cost it nothing extra; a kd-tree cannot split them and took 8.7 s
  // for 10^5 copies of one point.
  const std::size_t m = std::min(n, samples);
  const double stride = double(n) / double(m);
  std::vector<float> nearestD2(n, 0.0f);
  const GridNeighbours grid(*cloud.points, nullptr, 2);
  grid.forEachPoint(
      Progress::none(),
      [&](const KnnAnswer& a, int) {
        // The two nearest are the point itself (or a copy, at distance 0) and its nearest other point.
        nearestD2[a.point] = std::max(a.d2(0), a.d2(1));
      },
      0, 0, 1, kKnnDistances);
  double sum = 0;
  for (std::size_t k = 0; k < m; ++k) sum += std::sqrt(double(nearestD2[static_cast<std::size_t>(double(k) * stride)]));
  return sum / double(m);
}

}  // namespace wb
