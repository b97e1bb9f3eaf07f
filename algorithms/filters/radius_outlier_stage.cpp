#include "algorithms/filters/radius_outlier_stage.h"

#include <pcl/filters/radius_outlier_removal.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "algorithms/features/grid_neighbours.h"
#include "algorithms/filters/pcl_peer.h"
#include "algorithms/filters/stage_support.h"

namespace wb {

const StageDecl& RadiusOutlierStage::decl() const {
  static const StageDecl d{
      "radius_outlier",
      QT_TRANSLATE_NOOP("wb::Params", "Radius outlier removal"),
      QT_TRANSLATE_NOOP("wb::Params", "Removes points with too few neighbours within a radius."),
      {
          Param::real("radius_mm")
              .label(QT_TRANSLATE_NOOP("wb::Params", "Radius"))
              .unit("mm")
              .range(0, 1000, Bound::Exclusive)
              .step(0.1)
              .byDefault(2.5)
              .help(QT_TRANSLATE_NOOP("wb::Params", "Neighbours are counted within this distance.")),
          Param::integer("min_neighbors")
              .label(QT_TRANSLATE_NOOP("wb::Params", "Minimum neighbours"))
              .range(1, 1000)
              .byDefault(12)
              .help(QT_TRANSLATE_NOOP("wb::Params", "A point with fewer other points within the radius is removed.")),
          Param::choice("method", {"fast", "pcl"})
              .label(QT_TRANSLATE_NOOP("wb::Params", "Method"))
              .byDefault("fast")
              .help(QT_TRANSLATE_NOOP(
                  "wb::Params", "fast: parallel neighbour search; pcl: pcl::RadiusOutlierRemoval (for comparison).")),
      }};
  return d;
}

StageResult RadiusOutlierStage::run(const InputPoints& input, const nlohmann::json& params, Progress& progress) const {
  using namespace stage_support;
  const Cloud& cloud = input.cloud();
  const double radius = params["radius_mm"].get<double>();
  const int min_nb = params["min_neighbors"].get<int>();
  requirePoints(input, "radius_outlier", 1);
  if (input.size() < std::size_t(min_nb) + 1)
    throwInput(cloud.source, "radius_outlier: min_neighbors = " + std::to_string(min_nb) + " needs at least " +
                                 std::to_string(min_nb + 1) + " points, the input has " + std::to_string(input.size()));
  const std::size_t n = input.size();
  StageResult r;

  if (params["method"] == "pcl") {
    pcl::RadiusOutlierRemoval<pcl::PointXYZ> ror;
    ror.setRadiusSearch(radius);
    ror.setMinNeighborsInRadius(min_nb);
    r.kept = runPclFilter(ror, input, progress);
    r.diagnostics = {{"removed", n - r.kept.size()}, {"method", "pcl"}};
    return r;
  }

  // Like PCL on a dense cloud: the (min_neighbors + 1) nearest points include
  // the query itself; the point stays when the farthest of them is within the
  // radius. A k-NN query with small k is cheaper than counting a full radius.
  const int want = min_nb + 1;
  const GridNeighbours grid(*cloud.points, input.indices(), want);
  progress.setProgress(0.1);
  const float r2 = static_cast<float>(radius * radius);
  std::vector<float> nth_distance(n);
  std::vector<char> keep(n, 0);
  grid.forEachPoint(
      progress,
      [&](const KnnAnswer& a, int) {
        float d2 = 0;
        for (int q = 0; q < a.found; ++q) d2 = std::max(d2, a.d2(q));
        if (a.found < want) d2 = std::numeric_limits<float>::infinity();
        nth_distance[a.point] = a.found == want ? std::sqrt(d2) : float(1e9);  // finite, for the histogram
        keep[a.point] = d2 <= r2;
      },
      0, 0.1, 0.95, kKnnDistances);
  r.kept.reserve(n);
  for (std::size_t j = 0; j < n; ++j)
    if (keep[j]) r.kept.push_back(input[j]);
  r.scalar = std::move(nth_distance);
  r.scalar_name = "neighbor_distance_mm";
  r.diagnostics = {{"removed", n - r.kept.size()}, {"method", "fast"}};
  return r;
}

}  // namespace wb
