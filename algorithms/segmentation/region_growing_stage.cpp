#include "algorithms/segmentation/region_growing_stage.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "algorithms/features/grid_neighbours.h"
#include "algorithms/features/normals_stage.h"
#include "algorithms/filters/stage_support.h"
#include "algorithms/segmentation/cluster_labels.h"

namespace wb {

const StageDecl& RegionGrowingStage::decl() const {
  static const StageDecl d{
      "region_growing",
      QT_TRANSLATE_NOOP("wb::Params", "Region growing"),
      QT_TRANSLATE_NOOP("wb::Params", "Splits the points into smooth surfaces (e.g. the plates of a joint)."),
      {
          Param::integer("neighbours")
              .label(QT_TRANSLATE_NOOP("wb::Params", "Neighbours"))
              .range(3, 1000)
              .byDefault(30)
              .help(QT_TRANSLATE_NOOP("wb::Params",
                                      "Neighbours each point is compared with (and normals are fitted to).")),
          Param::real("smoothness_deg")
              .label(QT_TRANSLATE_NOOP("wb::Params", "Smoothness"))
              .unit("deg")
              .range(0, 180, Bound::Exclusive)
              .step(0.1)
              .byDefault(3.0)
              .help(QT_TRANSLATE_NOOP("wb::Params", "Largest angle between neighbouring normals within one region.")),
          Param::real("curvature")
              .label(QT_TRANSLATE_NOOP("wb::Params", "Curvature"))
              .range(0, 1e6)
              .step(0.01)
              .byDefault(1.0)
              .help(QT_TRANSLATE_NOOP(
                  "wb::Params",
                  "Points of higher curvature join a region but do not grow it further (PCL's curvature, "
                  "at most 1/3; tested only when normals are estimated here).")),
          Param::integer("min_size")
              .label(QT_TRANSLATE_NOOP("wb::Params", "Minimum size"))
              .range(1, 1e9)
              .step(10)
              .byDefault(50)
              .help(QT_TRANSLATE_NOOP("wb::Params", "Regions with fewer points are dropped.")),
          Param::integer("max_size")
              .label(QT_TRANSLATE_NOOP("wb::Params", "Maximum size"))
              .range(1, 1e9)
              .step(1000)
              .byDefault(1000000000)
              .help(QT_TRANSLATE_NOOP("wb::Params", "Regions with more points are dropped.")),
      },
      {{"min_size", "max_size"}}};
  return d;
}

std::vector<Indices> growRegions(const InputPoints& input, const std::vector<Eigen::Vector3f>& normals,
                                 const std::vector<float>& curvature, const RegionGrowingOptions& opt,
                                 Progress& progress, const std::vector<int>* neighbours) {
  const std::size_t n = input.size();
  const std::size_t k = std::size_t(std::min<long long>(opt.neighbours, (long long)n));
  if (n == 0) return {};
  // Every point's k nearest (itself among them), by input position.
  std::vector<int> searched;
  if (!neighbours) {
    searched.resize(n * k);
    const GridNeighbours grid(*input.cloud().points, input.indices(), int(k));
    grid.forEachPoint(
        progress,
        [&](const KnnAnswer& a, int) {
          int* out = &searched[a.point * k];
          for (int q = 0; q < a.found; ++q) out[q] = a.neighbour(q);
        },
        opt.threads, 0.0, 0.8);
  }
  const std::vector<int>& nbr = neighbours ? *neighbours : searched;

  // PCL's seed order: std::sort by curvature alone, of (curvature, cloud
  // index) pairs in input order, so that ties fall as they do in PCL.
  std::vector<std::pair<float, int>> order(n);
  for (std::size_t j = 0; j < n; ++j) order[j] = {curvature[j], int(j)};
  std::sort(order.begin(), order.end(),
            [](const std::pair<float, int>& a, const std::pair<float, int>& b) { return a.first < b.first; });

  // As PCL's validatePoint: the same float cosine and dot product.
  const float cosine = std::cos(float(opt.smoothness_deg * M_PI / 180.0));
  const float max_curvature = float(opt.curvature);
  std::vector<int> label(n, -1), stack;
  std::vector<std::size_t> sizes;
  stack.reserve(1024);
  for (const auto& seed : order) {
    if (label[std::size_t(seed.second)] != -1) continue;
    const int id = int(sizes.size());
    std::size_t size = 1;
    label[std::size_t(seed.second)] = id;
    stack.assign(1, seed.second);
    while (!stack.empty()) {
      const std::size_t u = std::size_t(stack.back());
      stack.pop_back();
      const Eigen::Vector3f nu = normals[u];
      const int* nb = &nbr[u * k];
      for (std::size_t q = 0; q < k; ++q) {
        const std::size_t v = std::size_t(nb[q]);
        if (label[v] != -1) continue;
        if (std::abs(normals[v].dot(nu)) < cosine) continue;
        label[v] = id;
        ++size;
        if (!(curvature[v] > max_curvature)) stack.push_back(int(v));
      }
    }
    sizes.push_back(size);
  }
  progress.checkCancelled();
  std::vector<std::size_t> slot(sizes.size(), std::size_t(-1));
  std::vector<Indices> regions;
  for (std::size_t id = 0; id < sizes.size(); ++id)
    if ((long long)sizes[id] >= opt.min_size && (long long)sizes[id] <= opt.max_size) {
      slot[id] = regions.size();
      regions.emplace_back();
      regions.back().reserve(sizes[id]);
    }
  for (std::size_t j = 0; j < n; ++j)
    if (slot[std::size_t(label[j])] != std::size_t(-1)) regions[slot[std::size_t(label[j])]].push_back(input[j]);
  return regions;
}

StageResult RegionGrowingStage::run(const InputPoints& input, const nlohmann::json& params, Progress& progress) const {
  using namespace stage_support;
  const Cloud& cloud = input.cloud();
  const int neighbours = params["neighbours"].get<int>();
  requirePoints(input, "region_growing", 3);
  if (input.size() < std::size_t(neighbours))
    throwInput(cloud.source, "region_growing: neighbours = " + std::to_string(neighbours) + " needs at least " +
                                 std::to_string(neighbours) + " points, the input has " + std::to_string(input.size()));
  const long long min_size = params["min_size"].get<long long>(), max_size = params["max_size"].get<long long>();

  RegionGrowingOptions opt;
  opt.neighbours = neighbours;
  opt.smoothness_deg = params["smoothness_deg"].get<double>();
  opt.curvature = params["curvature"].get<double>();
  opt.min_size = min_size;
  opt.max_size = max_size;
  const bool estimated = !cloud.hasNormals();
  NormalsResult nr;
  std::vector<int> knn;
  if (estimated) {
    progress.setStep("normals");
    SubProgress sub(progress, 0.0, 0.5);
    NormalsOptions no;
    no.k = neighbours;
    no.neighbours_out = &knn;  // the same k nearest serve the growing
    nr = estimateNormals(input, no, sub);
  } else {
    // The cloud's own normals carry no curvature: 0 passes every curvature test.
    nr.normals.resize(input.size());
    for (std::size_t k = 0; k < input.size(); ++k) nr.normals[k] = cloud.normals[std::size_t(input[k])];
    nr.curvature.assign(input.size(), 0.0f);
  }
  progress.checkCancelled();
  progress.setStep("region growing");
  progress.setProgress(0.5);
  SubProgress sub(progress, 0.5, 1.0);
  std::vector<Indices> clusters = growRegions(input, nr.normals, nr.curvature, opt, sub, knn.empty() ? nullptr : &knn);
  progress.checkCancelled();
  StageResult r;
  labelClusters(input, std::move(clusters), "regions", r);
  r.diagnostics["normals"] = estimated ? "estimated" : "from the cloud";
  return r;
}

}  // namespace wb
