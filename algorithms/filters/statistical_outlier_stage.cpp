#include "algorithms/filters/statistical_outlier_stage.h"

#include <pcl/filters/statistical_outlier_removal.h>

#include <cmath>

#ifdef __SSE2__
#include <emmintrin.h>
#endif

#include "algorithms/features/grid_neighbours.h"
#include "algorithms/filters/pcl_peer.h"
#include "algorithms/filters/stage_support.h"

namespace wb {

const StageDecl& StatisticalOutlierStage::decl() const {
  static const StageDecl d{
      "statistical_outlier",
      QT_TRANSLATE_NOOP("wb::Params", "Statistical outlier removal"),
      QT_TRANSLATE_NOOP("wb::Params",
                        "Removes points whose mean distance to their k nearest neighbours is unusually large."),
      {
          Param::integer("k")
              .label(QT_TRANSLATE_NOOP("wb::Params", "Neighbours"))
              .range(1, 1000)
              .byDefault(50)
              .help(QT_TRANSLATE_NOOP("wb::Params",
                                      "How many nearest neighbours each point's mean distance is taken over.")),
          Param::real("std_mul")
              .label(QT_TRANSLATE_NOOP("wb::Params", "Standard deviations"))
              .range(0, 100)
              .step(0.1)
              .byDefault(1.0)
              .help(QT_TRANSLATE_NOOP("wb::Params",
                                      "A point is removed when its mean distance exceeds the mean of all by this many "
                                      "standard deviations.")),
          Param::choice("method", {"fast", "pcl"})
              .label(QT_TRANSLATE_NOOP("wb::Params", "Method"))
              .byDefault("fast")
              .help(QT_TRANSLATE_NOOP(
                  "wb::Params",
                  "fast: parallel neighbour search; pcl: pcl::StatisticalOutlierRemoval (for comparison).")),
      }};
  return d;
}

StageResult StatisticalOutlierStage::run(const InputPoints& input, const nlohmann::json& params,
                                         Progress& progress) const {
  using namespace stage_support;
  const Cloud& cloud = input.cloud();
  const int k = params["k"].get<int>();
  const double std_mul = params["std_mul"].get<double>();
  requirePoints(input, "statistical_outlier", 1);
  if (input.size() < std::size_t(k) + 1)
    throwInput(cloud.source, "statistical_outlier: k = " + std::to_string(k) + " needs at least " +
                                 std::to_string(k + 1) + " points, the input has " + std::to_string(input.size()));
  const std::size_t n = input.size();
  StageResult r;

  if (params["method"] == "pcl") {
    pcl::StatisticalOutlierRemoval<pcl::PointXYZ> sor;
    sor.setMeanK(k);
    sor.setStddevMulThresh(std_mul);
    r.kept = runPclFilter(sor, input, progress);
    r.diagnostics = {{"removed", n - r.kept.size()}, {"method", "pcl"}};
    return r;
  }

  // The k + 1 nearest include the query itself (distance 0), as in PCL.
  const GridNeighbours grid(*cloud.points, input.indices(), k + 1);
  progress.setProgress(0.1);
  std::vector<float> mean_distance(n);
  // Only the distances are needed: their square roots in double, as PCL
  // takes them, two at a time (the answer is padded with zeros).
  grid.forEachPoint(
      progress,
      [&](const KnnAnswer& a, int) {
        double sum = 0;
#ifdef __SSE2__
        __m128d lo = _mm_setzero_pd(), hi = _mm_setzero_pd();
        for (int q = 0; q < a.found; q += 4) {
          const __m128 d2 = _mm_loadu_ps(a.d2_ + q);
          lo = _mm_add_pd(lo, _mm_sqrt_pd(_mm_cvtps_pd(d2)));
          hi = _mm_add_pd(hi, _mm_sqrt_pd(_mm_cvtps_pd(_mm_movehl_ps(d2, d2))));
        }
        const __m128d both = _mm_add_pd(lo, hi);
        sum = _mm_cvtsd_f64(both) + _mm_cvtsd_f64(_mm_unpackhi_pd(both, both));
#else
        for (int q = 0; q < a.found; ++q) sum += std::sqrt(double(a.d2(q)));
#endif
        mean_distance[a.point] = static_cast<float>(sum / k);
      },
      0, 0.1, 0.95, kKnnDistances);
  // Threshold exactly as PCL computes it (float squares summed in double, n - 1).
  double sum = 0, sq_sum = 0;
  for (const float d : mean_distance) {
    sum += d;
    sq_sum += d * d;
  }
  const double mean = sum / double(n);
  const double variance = n > 1 ? (sq_sum - sum * sum / double(n)) / (double(n) - 1) : 0.0;
  const double threshold = mean + std_mul * std::sqrt(std::max(variance, 0.0));
  r.kept.reserve(n);
  for (std::size_t j = 0; j < n; ++j)
    if (!(mean_distance[j] > threshold)) r.kept.push_back(input[j]);
  r.scalar = std::move(mean_distance);
  r.scalar_name = "mean_distance_mm";
  r.model = {
      {"mean_distance_mm", mean}, {"stddev_mm", std::sqrt(std::max(variance, 0.0))}, {"threshold_mm", threshold}};
  r.diagnostics = {{"removed", n - r.kept.size()},
                   {"method", "fast"},
                   {"grid_cell_mm", grid.cellSize()},  // how the neighbour search went, for tuning
                   {"widened_queries", grid.widenedQueries()}};
  return r;
}

}  // namespace wb
