#include "algorithms/filters/voxel_grid_stage.h"

#include <pcl/filters/voxel_grid.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#ifdef __SSE2__
#include <emmintrin.h>
#endif

#include "algorithms/filters/stage_support.h"

namespace wb {

const StageDecl& VoxelGridStage::decl() const {
  static const StageDecl d{
      "voxel_grid",
      QT_TRANSLATE_NOOP("wb::Params", "Voxel grid"),
      QT_TRANSLATE_NOOP("wb::Params", "Replaces the points in each cubic voxel by their centroid."),
      {
          Param::real("leaf_mm")
              .label(QT_TRANSLATE_NOOP("wb::Params", "Voxel size"))
              .unit("mm")
              .range(0, 1000, Bound::Exclusive)
              .step(0.1)
              .byDefault(1.0)
              .help(QT_TRANSLATE_NOOP("wb::Params", "Edge length of the cubic voxels.")),
          Param::integer("min_points")
              .label(QT_TRANSLATE_NOOP("wb::Params", "Minimum points per voxel"))
              .range(1, 1e6)
              .byDefault(1)
              .help(QT_TRANSLATE_NOOP("wb::Params", "Voxels holding fewer points are dropped.")),
          Param::choice("method", {"fast", "pcl"})
              .label(QT_TRANSLATE_NOOP("wb::Params", "Method"))
              .byDefault("fast")
              .help(QT_TRANSLATE_NOOP(
                  "wb::Params", "fast: a hash of occupied voxels; pcl: pcl::VoxelGrid (for comparison). Same voxels.")),
      }};
  return d;
}

namespace {

// Voxel coordinates are packed into 21 bits each, z highest, so that sorting
// the packed keys gives PCL's order (x fastest, then y, then z).
constexpr std::int64_t kHalfRange = 1 << 20;

// Averages the optional attributes of the points of each output point.
// `slot_of` maps input position k to an output point (or -1).
template <typename SlotOf>
void averageAttributes(const InputPoints& input, std::size_t m, SlotOf slot_of, Cloud& out) {
  const Cloud& cloud = input.cloud();
  if (!cloud.hasIntensity() && !cloud.hasRgb() && !cloud.hasNormals()) return;
  const std::size_t n = input.size();
  std::vector<std::uint32_t> count(m, 0);
  std::vector<double> inten(cloud.hasIntensity() ? m : 0, 0.0);
  std::vector<Eigen::Vector3d> col(cloud.hasRgb() ? m : 0, Eigen::Vector3d::Zero());
  std::vector<Eigen::Vector3d> nor(cloud.hasNormals() ? m : 0, Eigen::Vector3d::Zero());
  for (std::size_t k = 0; k < n; ++k) {
    const int s = slot_of(k);
    if (s < 0) continue;
    const int i = input[k];
    ++count[s];
    if (!inten.empty()) inten[s] += cloud.intensity[i];
    if (!col.empty()) {
      const std::uint32_t c = cloud.rgb[i];
      col[s] += Eigen::Vector3d((c >> 16) & 0xff, (c >> 8) & 0xff, c & 0xff);
    }
    if (!nor.empty()) nor[s] += cloud.normals[i].cast<double>();
  }
  if (!inten.empty()) {
    out.intensity.resize(m);
    for (std::size_t s = 0; s < m; ++s) out.intensity[s] = float(inten[s] / std::max<std::uint32_t>(count[s], 1));
  }
  if (!col.empty()) {
    out.rgb.resize(m);
    for (std::size_t s = 0; s < m; ++s) {
      const Eigen::Vector3d c = col[s] / std::max<std::uint32_t>(count[s], 1);
      auto ch = [](double v) { return std::uint32_t(std::clamp(std::lround(v), 0L, 255L)); };
      out.rgb[s] = (ch(c.x()) << 16) | (ch(c.y()) << 8) | ch(c.z());
    }
  }
  if (!nor.empty()) {
    out.normals.resize(m);
    for (std::size_t s = 0; s < m; ++s) {
      const double len = nor[s].norm();
      // Opposing normals can cancel; a zero normal then means "no normal".
      out.normals[s] = len > 1e-12 ? Eigen::Vector3f((nor[s] / len).cast<float>()) : Eigen::Vector3f::Zero();
    }
  }
}

std::shared_ptr<Cloud> newCloudLike(const Cloud& in, std::size_t m) {
  auto out = std::make_shared<Cloud>();
  out->source = in.source;
  out->points->resize(m);
  out->points->width = static_cast<std::uint32_t>(m);
  out->points->height = 1;
  out->points->is_dense = true;
  return out;
}

[[noreturn]] void throwLeafTooSmall(const Cloud& cloud, double leaf_mm, double coordinate) {
  throwInput(cloud.source, "voxel_grid: leaf_mm " + formatNumber(leaf_mm) + " is too small for a coordinate of " +
                               formatNumber(coordinate) + " mm (at most " + formatNumber(double(kHalfRange - 1)) +
                               " voxels from the origin per axis)");
}

// floor() as an integer for |v| < 2^31, cheaper than std::floor without SSE4.1.
std::int32_t floorInt(float v) {
  const std::int32_t i = static_cast<std::int32_t>(v);
  return i - std::int32_t(v < float(i));
}

// A voxel's key: its indices offset by kHalfRange, 21 bits an axis.
std::uint64_t voxelKey(std::int32_t fx, std::int32_t fy, std::int32_t fz) {
  return (std::uint64_t(fz + kHalfRange) << 42) | (std::uint64_t(fy + kHalfRange) << 21) |
         std::uint64_t(fx + kHalfRange);
}

// Fibonacci hashing: the top bits of key * 2^64/phi spread neighbouring voxels.
std::size_t voxelHash(std::uint64_t key, int bits) { return std::size_t((key * 0x9E3779B97F4A7C15ull) >> (64 - bits)); }

// A direct-mapped cache of recently seen voxels and their slots in a hash
// table (32 KB): in this scan only half the points share the previous
// point's voxel, but the neighbouring scan lines cross the same voxels, so
// >90 % of the lookups stay here instead of missing in the table.
class RecentVoxels {
 public:
  struct Entry {
    std::uint64_t key;
    std::size_t slot;
  };
  explicit RecentVoxels(std::uint64_t empty) : empty_(empty), entries_(std::size_t(1) << kBits, Entry{empty, 0}) {}
  Entry& of(std::uint64_t key) { return entries_[voxelHash(key, kBits)]; }
  void clear() { std::fill(entries_.begin(), entries_.end(), Entry{empty_, 0}); }  // the table grew: slots moved

 private:
  static constexpr int kBits = 11;
  std::uint64_t empty_;
  std::vector<Entry> entries_;
};

}  // namespace

// One pass: each point's voxel is looked up in an open-addressing hash of the
// occupied voxels whose entries hold the voxel's running sums, so a new voxel
// costs one cache miss; the last voxel and a small cache of recent ones are
// checked first (scans are spatially coherent). Sums are in voxel units relative to the voxel's corner, so float
// keeps them exact enough. Memory is proportional to the voxels, not the
// points, which matters more here than arithmetic (fresh pages are slow).
std::shared_ptr<Cloud> voxelGridFast(const InputPoints& input, double leaf_mm, int min_points, Progress& progress) {
  using namespace stage_support;
  const Cloud& cloud = input.cloud();
  const auto& pts = *cloud.points;
  const std::size_t n = input.size();
  const float inv = 1.0f / static_cast<float>(leaf_mm);  // as pcl::VoxelGrid computes it
  constexpr float kLimit = float(kHalfRange - 1);

  constexpr std::uint64_t kEmpty = ~std::uint64_t(0);
  struct Entry {
    std::uint64_t key = kEmpty;
    float sx = 0, sy = 0, sz = 0;  // sums of (p / leaf - corner)
    std::uint32_t count = 0;
  };
  int cap_bits = 12;
  std::vector<Entry> table(std::size_t(1) << cap_bits);
  std::size_t used = 0;
  auto find = [&](std::uint64_t key) {
    const std::size_t mask = table.size() - 1;
    std::size_t h = voxelHash(key, cap_bits);
    while (table[h].key != kEmpty && table[h].key != key) h = (h + 1) & mask;
    return h;
  };
  auto grow = [&] {
    std::vector<Entry> old(std::size_t(1) << (++cap_bits));
    old.swap(table);
    for (const Entry& e : old)
      if (e.key != kEmpty) table[find(e.key)] = e;
  };
  auto keyOf = [&](const pcl::PointXYZ& p, float& ux, float& uy, float& uz) {
    const float vx = p.x * inv, vy = p.y * inv, vz = p.z * inv;
    if (!(std::fabs(vx) < kLimit && std::fabs(vy) < kLimit && std::fabs(vz) < kLimit))
      throwLeafTooSmall(cloud, leaf_mm, std::max({std::fabs(p.x), std::fabs(p.y), std::fabs(p.z)}));
    const std::int32_t fx = floorInt(vx), fy = floorInt(vy), fz = floorInt(vz);
    ux = vx - float(fx), uy = vy - float(fy), uz = vz - float(fz);
    return voxelKey(fx, fy, fz);
  };

  RecentVoxels recent(kEmpty);
  // Blocks of points: first their keys, then the sums.
  constexpr std::size_t kBlock = 32;
  std::uint64_t keys[kBlock];
  float us[kBlock][3];
  std::uint64_t last_key = kEmpty;
  Entry* last = nullptr;
  for (std::size_t b = 0; b < n; b += kBlock) {
    if ((b % kCheckEvery) == 0) {
      progress.checkCancelled();
      progress.setProgress(0.9 * double(b) / double(n));
    }
    const std::size_t m = std::min(kBlock, n - b);
    for (std::size_t q = 0; q < m; ++q) keys[q] = keyOf(pts[input[b + q]], us[q][0], us[q][1], us[q][2]);
    for (std::size_t q = 0; q < m; ++q) {
      const std::uint64_t key = keys[q];
      if (key != last_key) {
        RecentVoxels::Entry& r = recent.of(key);
        if (r.key != key) {
          std::size_t h = find(key);
          if (table[h].key == kEmpty) {
            if (2 * (used + 1) > table.size()) {
              grow();
              recent.clear();
              h = find(key);
            }
            table[h].key = key;
            ++used;
          }
          r.key = key;
          r.slot = h;
        }
        last = &table[r.slot];
        last_key = key;
      }
      last->sx += us[q][0];
      last->sy += us[q][1];
      last->sz += us[q][2];
      ++last->count;
    }
  }

  // Output in PCL's order: ascending packed key.
  std::vector<std::pair<std::uint64_t, std::uint32_t>> sorted;  // key, table position
  sorted.reserve(used);
  for (std::size_t h = 0; h < table.size(); ++h)
    if (table[h].key != kEmpty && table[h].count >= std::uint32_t(min_points))
      sorted.emplace_back(table[h].key, std::uint32_t(h));
  std::sort(sorted.begin(), sorted.end());
  auto out = newCloudLike(cloud, sorted.size());
  const double leaf = 1.0 / double(inv);  // the leaf the keys were made with
  const bool attributes = cloud.hasIntensity() || cloud.hasRgb() || cloud.hasNormals();
  std::vector<int> out_of_entry(attributes ? table.size() : 0, -1);
  for (std::size_t j = 0; j < sorted.size(); ++j) {
    const std::uint64_t key = sorted[j].first;
    const Entry& e = table[sorted[j].second];
    const double cx = double(std::int64_t(key & 0x1fffff) - kHalfRange);
    const double cy = double(std::int64_t((key >> 21) & 0x1fffff) - kHalfRange);
    const double cz = double(std::int64_t(key >> 42) - kHalfRange);
    (*out->points)[j] =
        pcl::PointXYZ(float((cx + double(e.sx) / e.count) * leaf), float((cy + double(e.sy) / e.count) * leaf),
                      float((cz + double(e.sz) / e.count) * leaf));
    if (attributes) out_of_entry[sorted[j].second] = int(j);
  }
  if (attributes) {
    // A second pass finds each point's entry again (positions moved while the table grew).
    averageAttributes(
        input, sorted.size(),
        [&](std::size_t k) {
          float ux, uy, uz;
          return out_of_entry[find(keyOf(pts[input[k]], ux, uy, uz))];
        },
        *out);
  }
  return out;
}

// The preview needs only which voxels are occupied, so this keeps no sums.
// Each point's voxel is computed in one SSE2 register (x, y, z lanes), then
// looked up in a small direct-mapped cache of recently seen voxels (32 KB;
// consecutive points and the neighbouring scan lines cross the same voxels,
// >90 % hits, a predictable branch, where "same voxel as the previous point"
// holds for only half the points of this scan) and only on a miss in an
// open-addressing set of 8-byte keys (2 MB for 100 k voxels, a quarter of
// voxelGridFast's table; fresh pages cost ~2 ms/MB here). Counts are kept
// only when min_points > 1. No sort: representatives come in input order.
Indices voxelGridRepresentatives(const InputPoints& input, double leaf_mm, int min_points, Progress& progress) {
  using namespace stage_support;
  const Cloud& cloud = input.cloud();
  const pcl::PointXYZ* pts = cloud.points->data();
  const int* idx = input.indices() ? input.indices()->data() : nullptr;
  const std::size_t n = input.size();
  const float inv = 1.0f / static_cast<float>(leaf_mm);  // as voxelGridFast and pcl::VoxelGrid
  constexpr float kLimit = float(kHalfRange - 1);
  const std::uint32_t need = std::uint32_t(std::max(min_points, 1));

  // Key 0 would be voxel -2^20 on every axis, outside kLimit: it marks an empty slot.
  constexpr std::uint64_t kFree = 0;
  int cap_bits = 14;
  std::vector<std::uint64_t> keys(std::size_t(1) << cap_bits, kFree);
  std::vector<std::uint32_t> counts(need > 1 ? keys.size() : 0, 0);
  std::size_t used = 0;
  auto slotOf = [&](std::uint64_t key) {
    const std::size_t mask = keys.size() - 1;
    std::size_t h = voxelHash(key, cap_bits);
    while (keys[h] != kFree && keys[h] != key) h = (h + 1) & mask;
    return h;
  };
  RecentVoxels recent(kFree);  // slots in keys/counts
  auto grow = [&] {
    std::vector<std::uint64_t> old_keys(std::size_t(1) << (++cap_bits), kFree);
    std::vector<std::uint32_t> old_counts(counts.empty() ? 0 : old_keys.size(), 0);
    old_keys.swap(keys);
    old_counts.swap(counts);
    for (std::size_t h = 0; h < old_keys.size(); ++h) {
      if (old_keys[h] == kFree) continue;
      const std::size_t s = slotOf(old_keys[h]);
      keys[s] = old_keys[h];
      if (!counts.empty()) counts[s] = old_counts[h];
    }
    recent.clear();
  };
  Indices kept;
  kept.reserve(std::min<std::size_t>(n, 1u << 14));
  // Input position k lies in voxel `key`.
  auto add = [&](std::uint64_t key, std::size_t k) {
    RecentVoxels::Entry& r = recent.of(key);
    if (r.key != key) {
      std::size_t h = slotOf(key);
      if (keys[h] == kFree) {
        if (2 * (used + 1) > keys.size()) {
          grow();
          h = slotOf(key);
        }
        keys[h] = key;
        ++used;
        if (need == 1) kept.push_back(idx ? idx[k] : int(k));
      }
      r.key = key;
      r.slot = h;
    }
    // The point that brings its voxel to min_points represents it.
    if (need > 1 && ++counts[r.slot] == need) kept.push_back(idx ? idx[k] : int(k));
  };
  [[maybe_unused]] auto scalarCell = [&](float c, std::int32_t& out) {
    const float v = c * inv;
    out = floorInt(std::min(std::max(v, -kLimit), kLimit));  // clamped: keeps the conversion defined
    return std::fabs(v) < kLimit;
  };

#ifdef __SSE2__
  const __m128 inv4 = _mm_set1_ps(inv), limit4 = _mm_set1_ps(kLimit), neg_limit4 = _mm_set1_ps(-kLimit);
  const __m128 abs_mask = _mm_castsi128_ps(_mm_set1_epi32(0x7fffffff));
#endif
  for (std::size_t b = 0; b < n; b += kCheckEvery) {
    progress.checkCancelled();
    progress.setProgress(double(b) / double(n));
    const std::size_t e = std::min(n, b + kCheckEvery);
    int in_range = 1;
    for (std::size_t k = b; k < e; ++k) {
      const pcl::PointXYZ& p = pts[idx ? idx[k] : k];
#ifdef __SSE2__
      const __m128 v = _mm_mul_ps(_mm_loadu_ps(p.data), inv4);  // the fourth lane (padding) is ignored
      in_range &= int((_mm_movemask_ps(_mm_cmplt_ps(_mm_and_ps(v, abs_mask), limit4)) & 7) == 7);
      const __m128 w = _mm_min_ps(_mm_max_ps(v, neg_limit4), limit4);  // keeps the conversion defined
      const __m128i t = _mm_cvttps_epi32(w);
      // floor: the truncation minus one where it rounded up (the compare gives -1 there).
      const __m128i cell = _mm_add_epi32(t, _mm_castps_si128(_mm_cmplt_ps(w, _mm_cvtepi32_ps(t))));
      add(voxelKey(_mm_cvtsi128_si32(cell), _mm_cvtsi128_si32(_mm_shuffle_epi32(cell, 1)),
                   _mm_cvtsi128_si32(_mm_shuffle_epi32(cell, 2))),
          k);
#else
      std::int32_t fx, fy, fz;
      in_range &= int(scalarCell(p.x, fx) & scalarCell(p.y, fy) & scalarCell(p.z, fz));
      add(voxelKey(fx, fy, fz), k);
#endif
    }
    if (!in_range) {
      // Refused after the block (the keys of the clamped points are not used).
      for (std::size_t k = b; k < e; ++k) {
        const pcl::PointXYZ& p = pts[idx ? idx[k] : k];
        const float a = std::max({std::fabs(p.x), std::fabs(p.y), std::fabs(p.z)});
        if (!(a * inv < kLimit)) throwLeafTooSmall(cloud, leaf_mm, a);
      }
    }
  }
  progress.setProgress(1.0);
  return kept;
}

StageResult VoxelGridStage::preview(const InputPoints& input, const nlohmann::json& params, Progress& progress) const {
  stage_support::requirePoints(input, "voxel_grid", 1);
  if (params["method"] == "pcl") return run(input, params, progress);  // the comparison method stays PCL's
  StageResult r;
  r.kept = voxelGridRepresentatives(input, params["leaf_mm"].get<double>(), params["min_points"].get<int>(), progress);
  r.preview_only = true;
  r.diagnostics = {{"voxels", r.kept.size()}, {"points_in", input.size()}};
  return r;
}

std::shared_ptr<Cloud> voxelGridPcl(const InputPoints& input, double leaf_mm, int min_points, Progress& progress) {
  using namespace stage_support;
  const Cloud& cloud = input.cloud();
  progress.checkCancelled();
  pcl::VoxelGrid<pcl::PointXYZ> vg;
  vg.setInputCloud(cloud.points);
  if (auto idx = borrowIndices(input)) vg.setIndices(idx);
  const float leaf = static_cast<float>(leaf_mm);
  vg.setLeafSize(leaf, leaf, leaf);
  vg.setMinimumPointsNumberPerVoxel(static_cast<unsigned>(min_points));
  const bool attributes = cloud.hasIntensity() || cloud.hasRgb() || cloud.hasNormals();
  vg.setSaveLeafLayout(attributes);
  pcl::PointCloud<pcl::PointXYZ> centroids;
  vg.filter(centroids);
  if (centroids.size() == input.size() && input.size() > 1 && leaf_mm > 0) {
    // PCL gives the input back unchanged when its 32-bit voxel index would overflow.
    const Bounds b = computeBounds(cloud, input.indices());
    const Eigen::Vector3d cells = ((b.max - b.min).cast<double>() / leaf_mm).array() + 1;
    if (cells.prod() > double(std::numeric_limits<std::int32_t>::max()))
      throwInput(cloud.source, "voxel_grid: method pcl: leaf_mm " + formatNumber(leaf_mm) +
                                   " is too small for the cloud's extent (pcl::VoxelGrid's index overflows)");
  }
  auto out = newCloudLike(cloud, centroids.size());
  std::copy(centroids.begin(), centroids.end(), out->points->begin());
  if (attributes)
    averageAttributes(
        input, centroids.size(), [&](std::size_t k) { return vg.getCentroidIndex((*cloud.points)[input[k]]); }, *out);
  return out;
}

StageResult VoxelGridStage::run(const InputPoints& input, const nlohmann::json& params, Progress& progress) const {
  stage_support::requirePoints(input, "voxel_grid", 1);
  const double leaf = params["leaf_mm"].get<double>();
  const int min_points = params["min_points"].get<int>();
  StageResult r;
  r.produced = params["method"] == "pcl" ? voxelGridPcl(input, leaf, min_points, progress)
                                         : voxelGridFast(input, leaf, min_points, progress);
  r.diagnostics = {{"voxels", r.produced->size()}, {"points_in", input.size()}};
  return r;
}

}  // namespace wb
