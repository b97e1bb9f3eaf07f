#include "algorithms/segmentation/euclidean_clusters_stage.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>

#include "algorithms/filters/stage_support.h"
#include "algorithms/segmentation/cluster_labels.h"

namespace wb {

const StageDecl& EuclideanClustersStage::decl() const {
  static const StageDecl d{
      "euclidean_clusters",
      QT_TRANSLATE_NOOP("wb::Params", "Euclidean clusters"),
      QT_TRANSLATE_NOOP("wb::Params",
                        "Splits the points into clusters separated by gaps and keeps the clusters "
                        "of the given sizes."),
      {
          Param::real("tolerance_mm")
              .label(QT_TRANSLATE_NOOP("wb::Params", "Gap"))
              .unit("mm")
              .range(0, 1000, Bound::Exclusive)
              .step(0.1)
              .byDefault(2.0)
              .help(QT_TRANSLATE_NOOP("wb::Params", "Points closer than this belong to the same cluster.")),
          Param::integer("min_size")
              .label(QT_TRANSLATE_NOOP("wb::Params", "Minimum size"))
              .range(1, 1e9)
              .step(10)
              .byDefault(100)
              .help(QT_TRANSLATE_NOOP("wb::Params", "Clusters with fewer points are dropped.")),
          Param::integer("max_size")
              .label(QT_TRANSLATE_NOOP("wb::Params", "Maximum size"))
              .range(1, 1e9)
              .step(1000)
              .byDefault(1000000000)
              .help(QT_TRANSLATE_NOOP("wb::Params", "Clusters with more points are dropped.")),
      },
      {{"min_size", "max_size"}}};
  return d;
}

namespace {

int findRoot(std::vector<int>& parent, int i) {
  while (parent[std::size_t(i)] != i) {
    parent[std::size_t(i)] = parent[std::size_t(parent[std::size_t(i)])];  // path halving
    i = parent[std::size_t(i)];
  }
  return i;
}

}  // namespace

std::vector<Indices> euclideanClusters(const InputPoints& input, double tolerance_mm, long long min_size,
                                       long long max_size, Progress& progress) {
  const std::size_t n = input.size();
  if (n == 0) return {};
  const auto& pts = *input.cloud().points;
  const float r2 = float(tolerance_mm * tolerance_mm);
  // Non-finite points (PCL's kd-tree leaves them out) stay alone, in a last
  // cell of their own that is never searched.
  constexpr std::uint64_t kNotFinite = ~std::uint64_t(0);
  Eigen::Vector3f lo = Eigen::Vector3f::Zero(), hi = lo;
  bool any = false;
  for (std::size_t k = 0; k < n; ++k) {
    const Eigen::Vector3f p = pts[std::size_t(input[k])].getVector3fMap();
    if (!p.allFinite()) continue;
    lo = any ? lo.cwiseMin(p) : p, hi = any ? hi.cwiseMax(p) : p;
    any = true;
  }
  // Cells of the tolerance (one guard cell each side, so columns never wrap);
  // when that many cells would overflow 64-bit keys, larger cells (more pairs
  // tested, still exact).
  double cell = std::max(tolerance_mm, 1e-9);
  const auto dims = [&](double c) {
    double d = 1;
    for (int a = 0; a < 3; ++a) d *= std::floor(double(hi[a] - lo[a]) / c) + 3;
    return d;
  };
  while (dims(cell) > 1e18) cell *= 2;
  const auto dim = [&](int a) { return std::int64_t(std::floor(double(hi[a] - lo[a]) / cell)) + 3; };
  const std::int64_t dim_y = dim(1), dim_z = dim(2);
  const auto key = [&](std::int64_t cx, std::int64_t cy, std::int64_t cz) {
    return std::uint64_t((cx * dim_y + cy) * dim_z + cz);
  };
  std::vector<std::pair<std::uint64_t, std::uint32_t>> order(n);
  for (std::size_t k = 0; k < n; ++k) {
    const Eigen::Vector3f p = pts[std::size_t(input[k])].getVector3fMap();
    const auto c = [&](int a) { return std::int64_t(std::floor(double(p[a] - lo[a]) / cell)) + 1; };
    order[k] = {p.allFinite() ? key(c(0), c(1), c(2)) : kNotFinite, std::uint32_t(k)};
  }
  std::sort(order.begin(), order.end());
  std::vector<float> x(n), y(n), z(n);
  std::vector<std::uint64_t> cell_keys;
  std::vector<std::size_t> cell_start;
  for (std::size_t s = 0; s < n; ++s) {
    const auto& p = pts[std::size_t(input[order[s].second])];
    x[s] = p.x, y[s] = p.y, z[s] = p.z;
    if (s == 0 || order[s].first != order[s - 1].first) {
      cell_keys.push_back(order[s].first);
      cell_start.push_back(s);
    }
  }
  cell_start.push_back(n);
  progress.setProgress(0.2);
  progress.checkCancelled();

  // Union-find over sorted slots; each pair (p, q > p) of a block is tested once.
  std::vector<int> parent(n);
  for (std::size_t s = 0; s < n; ++s) parent[s] = int(s);
  // Coincident points (invalid pixels at the origin, a scan saved twice) make
  // a cell's pairs quadratic: 10^5 copies of one point took 20 s. In a cell
  // far fuller than the tolerance allows for a surface, copies of one
  // position are joined at once and only the first takes part in the pair
  // tests (`copy` marks the others).
  std::vector<std::uint8_t> copy;
  {
    std::vector<std::uint32_t> byPosition;
    for (std::size_t c = 0; c + 1 < cell_start.size(); ++c) {
      const std::size_t first = cell_start[c], last = cell_start[c + 1];
      if (last - first < 4096 || cell_keys[c] == kNotFinite) continue;
      byPosition.resize(last - first);
      for (std::size_t i = first; i < last; ++i) byPosition[i - first] = std::uint32_t(i);
      std::sort(byPosition.begin(), byPosition.end(), [&](std::uint32_t a, std::uint32_t b) {
        return x[a] != x[b] ? x[a] < x[b] : y[a] != y[b] ? y[a] < y[b] : z[a] != z[b] ? z[a] < z[b] : a < b;
      });
      for (std::size_t i = 1; i < byPosition.size(); ++i) {
        const std::uint32_t a = byPosition[i - 1], b = byPosition[i];
        if (x[a] != x[b] || y[a] != y[b] || z[a] != z[b]) continue;
        if (copy.empty()) copy.assign(n, 0);
        copy[b] = 1;
        const int ra = findRoot(parent, int(a)), rb = findRoot(parent, int(b));
        if (ra != rb) parent[std::size_t(std::max(ra, rb))] = std::min(ra, rb);
      }
    }
  }
  const auto isCopy = [&copy](std::size_t s) { return !copy.empty() && copy[s]; };
  for (std::size_t c = 0; c < cell_keys.size(); ++c) {
    const std::uint64_t kc = cell_keys[c];
    if (kc == kNotFinite) break;  // the last cell
    const std::int64_t cz = std::int64_t(kc % std::uint64_t(dim_z));
    const std::int64_t cy = std::int64_t((kc / std::uint64_t(dim_z)) % std::uint64_t(dim_y));
    const std::int64_t cx = std::int64_t(kc / std::uint64_t(dim_z * dim_y));
    std::pair<std::size_t, std::size_t> runs[9];
    int nr = 0;
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy) {
        const auto b = std::lower_bound(cell_keys.begin(), cell_keys.end(), key(cx + dx, cy + dy, cz - 1));
        const auto e = std::upper_bound(b, cell_keys.end(), key(cx + dx, cy + dy, cz + 1));
        if (b != e)
          runs[nr++] = {cell_start[std::size_t(b - cell_keys.begin())], cell_start[std::size_t(e - cell_keys.begin())]};
      }
    for (std::size_t p = cell_start[c]; p < cell_start[c + 1]; ++p) {
      if (isCopy(p)) continue;
      const float px = x[p], py = y[p], pz = z[p];
      for (int r = 0; r < nr; ++r)
        for (std::size_t q = std::max(runs[r].first, p + 1); q < runs[r].second; ++q) {
          if (isCopy(q)) continue;
          const float ex = x[q] - px, ey = y[q] - py, ez = z[q] - pz;
          if (!(ex * ex + ey * ey + ez * ez < r2)) continue;
          const int a = findRoot(parent, int(p)), b = findRoot(parent, int(q));
          if (a != b) parent[std::size_t(std::max(a, b))] = std::min(a, b);
        }
    }
    if ((c & 1023) == 0) progress.checkCancelled();
  }
  progress.setProgress(0.8);

  // Path halving leaves parents that are not roots: take every root once.
  std::vector<int> root(n);
  std::vector<std::size_t> size(n, 0);
  for (std::size_t s = 0; s < n; ++s) ++size[std::size_t(root[s] = findRoot(parent, int(s)))];
  std::vector<std::size_t> slot(n, std::size_t(-1));
  std::vector<Indices> clusters;
  for (std::size_t s = 0; s < n; ++s)
    if (size[s] > 0 && (long long)size[s] >= min_size && (long long)size[s] <= max_size) {
      slot[s] = clusters.size();
      clusters.emplace_back();
      clusters.back().reserve(size[s]);
    }
  for (std::size_t s = 0; s < n; ++s) {
    const std::size_t at = slot[std::size_t(root[s])];
    if (at != std::size_t(-1)) clusters[at].push_back(input[order[s].second]);
  }
  return clusters;
}

StageResult EuclideanClustersStage::run(const InputPoints& input, const nlohmann::json& params,
                                        Progress& progress) const {
  using namespace stage_support;
  const Cloud& cloud = input.cloud();
  requirePoints(input, "euclidean_clusters", 1);
  const long long min_size = params["min_size"].get<long long>(), max_size = params["max_size"].get<long long>();
  progress.checkCancelled();
  progress.setStep("euclidean clusters");
  std::vector<Indices> clusters =
      euclideanClusters(input, params["tolerance_mm"].get<double>(), min_size, max_size, progress);
  progress.checkCancelled();
  StageResult r;
  labelClusters(input, std::move(clusters), "clusters", r);
  return r;
}

}  // namespace wb
