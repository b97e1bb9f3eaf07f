#include "algorithms/features/fpfh.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include "algorithms/filters/parallel_for.h"

namespace wb {

using stage_support::parallelFor;

namespace {

constexpr int kBins = 11;

// atan2 to about 1e-5 rad (a minimax polynomial of atan on [0, 1]); only
// used where the bin it gives is not within kEdge of a bin edge.
inline float fastAtan2(float y, float x) {
  const float ax = std::abs(x), ay = std::abs(y);
  const float hi = std::max(ax, ay), lo = std::min(ax, ay);
  const float a = hi > 0 ? lo / hi : 0.0f;
  const float s = a * a;
  float r = a * (0.99997726f +
                 s * (-0.33262347f + s * (0.19354346f + s * (-0.11643287f + s * (0.05265332f + s * -0.01172120f)))));
  if (ay > ax) r = 1.57079637f - r;
  if (x < 0) r = 3.14159274f - r;
  return std::signbit(y) ? -r : r;
}

// PCL's binning: the same double expressions (fpfh.hpp).
inline int clampBin(double t) {
  // int() truncates, but below 0 both it and floor clamp to bin 0 (and SSE2 has no fast floor).
  const int b = int(t);
  return b < 0 ? 0 : (b >= kBins ? kBins - 1 : b);
}
const float kInvTwoPi = 1.0f / (2.0f * float(M_PI));  // PCL's d_pi_
inline double thetaT(float f1) { return kBins * ((double(f1) + M_PI) * double(kInvTwoPi)); }
inline int cosineBin(float f) { return clampBin(kBins * ((double(f) + 1.0) * 0.5)); }

// Bins of f1, f2, f3 of one pair, as pcl::computePairFeatures (pfh.cpp)
// followed by FPFHEstimation::computePointSPFHSignature, in the same Eigen
// Vector4f expressions so that the rounding is PCL's (a bin can hinge on the
// sign of a product near 0). A degenerate pair (coincident points, or the
// offset along the normal) counts with f = 0, as in PCL.
//
// PCL's source choice makes the features of (p, q) and (q, p) the same (the
// same products, negated exactly), unless neither order swaps: `symmetric`
// is false then, and (q, p) must be computed on its own.
inline bool swapsSource(float abs1, float abs2) {
  return std::abs(abs1 - abs2) < 1e-6f ? std::acos(abs1) > std::acos(abs2) : abs1 < abs2;
}
inline void pairBins(const Eigen::Vector4f& p1, const Eigen::Vector4f& n1, const Eigen::Vector4f& p2,
                     const Eigen::Vector4f& n2, int& b1, int& b2, int& b3, bool& symmetric) {
  symmetric = true;
  Eigen::Vector4f dp2p1 = p2 - p1;
  dp2p1[3] = 0.0f;
  const float f4 = dp2p1.norm();
  float f1 = 0, f2 = 0, f3 = 0;
  b1 = -1;
  if (f4 != 0.0f) {
    Eigen::Vector4f n1_copy = n1, n2_copy = n2;
    n1_copy[3] = n2_copy[3] = 0.0f;
    const float angle1 = n1_copy.dot(dp2p1) / f4;
    const float angle2 = n2_copy.dot(dp2p1) / f4;
    // PCL swaps when acos|a1| > acos|a2|, i.e. |a1| < |a2| as acos decreases
    // with a slope of at least 1; acos itself only where its rounding (1 ulp
    // of at most pi/2, 1.2e-7) could make the two equal.
    const float abs1 = std::abs(angle1), abs2 = std::abs(angle2);
    const bool swap = swapsSource(abs1, abs2);
    symmetric = swap != swapsSource(abs2, abs1);
    if (swap) {
      n1_copy = n2;
      n2_copy = n1;
      n1_copy[3] = n2_copy[3] = 0.0f;
      dp2p1 *= (-1);
      f3 = -angle2;
    } else {
      f3 = angle1;
    }
    Eigen::Vector4f v = dp2p1.cross3(n1_copy);
    v[3] = 0.0f;
    const float v_norm = v.norm();
    if (v_norm != 0.0f) {
      v /= v_norm;
      Eigen::Vector4f w = n1_copy.cross3(v);
      v[3] = 0.0f;
      f2 = v.dot(n2_copy);
      w[3] = 0.0f;
      const float y = w.dot(n2_copy), x = n1_copy.dot(n2_copy);
      const double t = thetaT(fastAtan2(y, x));
      const double frac = t - double(int(t));
      constexpr double kEdge = 1e-3;  // bins, about 6e-4 rad: far above the polynomial's error
      b1 = (frac < kEdge || frac > 1 - kEdge) ? clampBin(thetaT(std::atan2(y, x))) : clampBin(t);
    } else {
      f3 = 0;
    }
  }
  if (b1 < 0) b1 = clampBin(thetaT(f1));
  b2 = cosineBin(f2);
  b3 = cosineBin(f3);
}

// Cells of radius / kReach: a point's neighbours lie within kReach cells, and
// the (2 kReach + 1)^3 block holds fewer far candidates than 3^3 cells of the radius.
constexpr int kReach = 2;
constexpr int kColumns = (2 * kReach + 1) * (2 * kReach + 1);
using Runs = std::pair<std::size_t, std::size_t>;

// The points sorted by grid cell (x-major, then y, then z), so that a cell's
// block is one run of consecutive points per (x, y) column.
struct Grid {
  std::vector<float> x, y, z, nx, ny, nz;
  std::vector<int> input_pos;            // sorted slot -> input position
  std::vector<std::uint64_t> cell_keys;  // occupied cells, ascending
  std::vector<std::size_t> cell_start;   // first slot of each occupied cell (+ end)
  std::int64_t dim_x = 0, dim_y = 0, dim_z = 0;
  std::vector<std::int64_t> ix, iy, iz;  // per occupied cell
  // First occupied cell of each (x, y) column (+ end), when there are not too
  // many columns: a block's 25 column look-ups then search a column's few
  // cells instead of all of them (at a small radius the searches dominated).
  std::vector<std::uint32_t> column_start;

  std::uint64_t key(std::int64_t cx, std::int64_t cy, std::int64_t cz) const {
    return std::uint64_t((cx * dim_y + cy) * dim_z + cz);
  }
  // The (non-empty) runs of slots of the cells within kReach of cell c.
  int block(std::size_t c, Runs* runs) const {
    int nr = 0;
    for (int dx = -kReach; dx <= kReach; ++dx)
      for (int dy = -kReach; dy <= kReach; ++dy) {
        const Runs r = run(ix[c] + dx, iy[c] + dy, iz[c] - kReach, iz[c] + kReach);
        if (r.first != r.second) runs[nr++] = r;
      }
    return nr;
  }
  // Slots [begin, end) of cells (cx, cy, cz0..cz1).
  std::pair<std::size_t, std::size_t> run(std::int64_t cx, std::int64_t cy, std::int64_t cz0, std::int64_t cz1) const {
    auto first = cell_keys.begin(), last = cell_keys.end();
    if (!column_start.empty()) {
      const std::size_t col = std::size_t(cx * dim_y + cy);
      first = cell_keys.begin() + column_start[col];
      last = cell_keys.begin() + column_start[col + 1];
      if (first == last) return {0, 0};
    }
    const auto lo = std::lower_bound(first, last, key(cx, cy, cz0));
    const auto hi = std::upper_bound(lo, last, key(cx, cy, cz1));
    return {cell_start[std::size_t(lo - cell_keys.begin())], cell_start[std::size_t(hi - cell_keys.begin())]};
  }
};

Grid buildGrid(const InputPoints& input, const std::vector<Eigen::Vector3f>& normals, float cell) {
  const auto& pts = *input.cloud().points;
  const std::size_t n = input.size();
  Grid g;
  Eigen::Vector3f lo = pts[std::size_t(input[0])].getVector3fMap(), hi = lo;
  for (std::size_t k = 1; k < n; ++k) {
    const Eigen::Vector3f p = pts[std::size_t(input[k])].getVector3fMap();
    lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  }
  // kReach guard cells on each side, so that neighbour columns never wrap.
  const auto dim = [&](int a) { return std::int64_t(std::floor((hi[a] - lo[a]) / cell)) + 2 * kReach + 1; };
  g.dim_x = dim(0), g.dim_y = dim(1), g.dim_z = dim(2);
  std::vector<std::pair<std::uint64_t, std::uint32_t>> order(n);
  for (std::size_t k = 0; k < n; ++k) {
    const Eigen::Vector3f p = pts[std::size_t(input[k])].getVector3fMap();
    const auto c = [&](int a) { return std::int64_t(std::floor((p[a] - lo[a]) / cell)) + kReach; };
    order[k] = {g.key(c(0), c(1), c(2)), std::uint32_t(k)};
  }
  std::sort(order.begin(), order.end());
  for (auto* v : {&g.x, &g.y, &g.z, &g.nx, &g.ny, &g.nz}) v->resize(n);
  g.input_pos.resize(n);
  for (std::size_t s = 0; s < n; ++s) {
    const std::size_t k = order[s].second;
    const auto& p = pts[std::size_t(input[k])];
    g.x[s] = p.x, g.y[s] = p.y, g.z[s] = p.z;
    g.nx[s] = normals[k].x(), g.ny[s] = normals[k].y(), g.nz[s] = normals[k].z();
    g.input_pos[s] = int(k);
    if (s == 0 || order[s].first != order[s - 1].first) {
      const std::uint64_t key = order[s].first;
      g.cell_keys.push_back(key);
      g.cell_start.push_back(s);
      g.iz.push_back(std::int64_t(key % std::uint64_t(g.dim_z)));
      g.iy.push_back(std::int64_t((key / std::uint64_t(g.dim_z)) % std::uint64_t(g.dim_y)));
      g.ix.push_back(std::int64_t(key / std::uint64_t(g.dim_z * g.dim_y)));
    }
  }
  g.cell_start.push_back(n);
  // The column table costs 4 bytes a column: only when that is of the order of the points' own arrays.
  const double columns = double(g.dim_x) * double(g.dim_y);
  if (columns <= 8.0 * double(n) + double(1 << 20) && g.cell_keys.size() < std::numeric_limits<std::uint32_t>::max()) {
    g.column_start.assign(std::size_t(columns) + 1, 0);
    for (const std::uint64_t key : g.cell_keys) ++g.column_start[std::size_t(key / std::uint64_t(g.dim_z)) + 1];
    for (std::size_t c = 1; c < g.column_start.size(); ++c) g.column_start[c] += g.column_start[c - 1];
  }
  return g;
}

}  // namespace

FpfhResult computeFpfh(const InputPoints& input, const std::vector<Eigen::Vector3f>& normals,
                       const FpfhOptions& options, Progress& progress) {
  const std::size_t n = input.size();
  FpfhResult res;
  res.histograms.assign(n, {});
  if (n == 0) return res;
  const float radius = float(options.radius_mm);
  // FLANN's radius search keeps squared distances below radius^2 (as float).
  const float r2 = float(options.radius_mm * options.radius_mm);
  const Grid g = buildGrid(input, normals, radius / float(kReach));
  const std::size_t cells = g.cell_keys.size();
  progress.setProgress(0.05);

  // Pass 1: each point's SPFH, by sorted slot, from every pair once (the
  // features are symmetric, see pairBins): bin counts, then PCL's increment
  // of 100 / (neighbours - 1) per pair (as a product: PCL's repeated float sum
  // differs in the last bits). Sequential, as each pair adds to two points.
  // The counts are kept as floats in the SPFH array itself (exact below 2^24
  // neighbours): a second 33-bin array and its conversion took a third of the
  // time at r = 1.7 mm on the voxelised scan, mostly in page faults.
  std::vector<float> spfh(n * 33, 0.0f);
  std::vector<int> count(n, 1);  // the point itself
  const auto vec = [&](std::size_t s, bool normal) {
    return normal ? Eigen::Vector4f(g.nx[s], g.ny[s], g.nz[s], 0.0f) : Eigen::Vector4f(g.x[s], g.y[s], g.z[s], 1.0f);
  };
  for (std::size_t c = 0; c < cells; ++c) {
    Runs runs[kColumns];
    const int nr = g.block(c, runs);
    for (std::size_t p = g.cell_start[c]; p < g.cell_start[c + 1]; ++p) {
      const float px = g.x[p], py = g.y[p], pz = g.z[p];
      const Eigen::Vector4f pp = vec(p, false), pn = vec(p, true);
      for (int r = 0; r < nr; ++r)
        for (std::size_t q = std::max(runs[r].first, p + 1); q < runs[r].second; ++q) {
          const float ex = g.x[q] - px, ey = g.y[q] - py, ez = g.z[q] - pz;
          if (!(ex * ex + ey * ey + ez * ez < r2)) continue;
          ++count[p], ++count[q];
          int b1, b2, b3;
          bool symmetric;
          const Eigen::Vector4f qp = vec(q, false), qn = vec(q, true);
          pairBins(pp, pn, qp, qn, b1, b2, b3, symmetric);
          float* h = &spfh[p * 33];
          ++h[b1], ++h[kBins + b2], ++h[2 * kBins + b3];
          if (!symmetric) pairBins(qp, qn, pp, pn, b1, b2, b3, symmetric);
          h = &spfh[q * 33];
          ++h[b1], ++h[kBins + b2], ++h[2 * kBins + b3];
        }
    }
    if ((c & 255) == 0) {
      progress.checkCancelled();
      progress.setProgress(0.05 + 0.55 * double(c) / double(cells));
    }
  }
  for (std::size_t p = 0; p < n; ++p) {
    const float incr = count[p] > 1 ? 100.0f / float(count[p] - 1) : 0.0f;  // alone: no pair, zeros
    for (int b = 0; b < 33; ++b) spfh[p * 33 + std::size_t(b)] *= incr;
  }

  // Pass 2: the neighbours' SPFHs weighted by 1 / d^2, each third scaled to 100.
  parallelFor(
      cells, progress,
      [&](std::size_t c, int) {
        Runs runs[kColumns];
        const int nr = g.block(c, runs);
        for (std::size_t p = g.cell_start[c]; p < g.cell_start[c + 1]; ++p) {
          float acc[33] = {};
          const float px = g.x[p], py = g.y[p], pz = g.z[p];
          for (int r = 0; r < nr; ++r)
            for (std::size_t q = runs[r].first; q < runs[r].second; ++q) {
              const float ex = g.x[q] - px, ey = g.y[q] - py, ez = g.z[q] - pz;
              const float d2 = ex * ex + ey * ey + ez * ez;
              if (!(d2 < r2) || d2 == 0) continue;
              const float w = 1.0f / d2;
              const float* h = &spfh[q * 33];
              for (int b = 0; b < 33; ++b) acc[b] += h[b] * w;
            }
          auto& out = res.histograms[std::size_t(g.input_pos[p])];
          for (int third = 0; third < 3; ++third) {
            double sum = 0;
            for (int b = 0; b < kBins; ++b) sum += acc[third * kBins + b];
            const double scale = sum != 0 ? 100.0 / sum : 0.0;
            for (int b = 0; b < kBins; ++b) out[std::size_t(third * kBins + b)] = float(acc[third * kBins + b] * scale);
          }
        }
      },
      options.threads, 0.6, 1.0);
  return res;
}

}  // namespace wb
