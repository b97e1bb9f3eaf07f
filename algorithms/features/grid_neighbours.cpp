#include "algorithms/features/grid_neighbours.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <mutex>

#ifdef __SSE2__
#include <emmintrin.h>
#endif
#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>  // the AVX2 clone below; its intrinsics are usable inside target("avx2") functions
#endif

#include "algorithms/filters/parallel_for.h"

namespace wb {

using stage_support::parallelFor;
using stage_support::workerCount;

namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
// The cell edge in k-th neighbour distances. A query computes only the cells
// its ball can reach, so cells larger than the ball's diameter cost little in
// distances and share one gathering among more queries (measured on the
// 2.6 M-point scan: 1.4, 1.8, 2.4; 1.8 was fastest for k = 13, 31 and 51).
constexpr double kCellPerKth = 1.8;

std::uint32_t floatBits(float f) {
  std::uint32_t u;
  std::memcpy(&u, &f, sizeof u);
  return u;  // non-negative floats order like their bits
}
float bitsFloat(std::uint32_t u) {
  float f;
  std::memcpy(&f, &u, sizeof f);
  return f;
}

// LSD radix sort of (key, value) pairs on the low `bits` bits of the keys.
template <class Key>
void radixSort(std::vector<Key>& keys, std::vector<std::uint32_t>& values, int bits) {
  constexpr int kDigit = 11;
  const std::size_t n = keys.size();
  std::vector<Key> k2(n);
  std::vector<std::uint32_t> v2(n);
  for (int shift = 0; shift < bits; shift += kDigit) {
    std::vector<std::size_t> count((1u << kDigit) + 1, 0);
    for (std::size_t i = 0; i < n; ++i) ++count[((keys[i] >> shift) & ((1u << kDigit) - 1)) + 1];
    for (std::size_t d = 1; d < count.size(); ++d) count[d] += count[d - 1];
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t at = count[(keys[i] >> shift) & ((1u << kDigit) - 1)]++;
      k2[at] = keys[i];
      v2[at] = values[i];
    }
    keys.swap(k2);
    values.swap(v2);
  }
}

// Candidates gathered from a block of cells, cell by cell: each cell is a
// segment starting at a multiple of 4 and padded to one with NaN coordinates
// (their distance is NaN, which passes no threshold), with the bounding box of
// its points so that a query can skip the cells that cannot hold a neighbour.
struct Candidates {
  std::vector<float> x, y, z, d2;
  std::vector<int> id;
  std::vector<std::uint32_t> begin, end;      // per segment: [begin, end) in the arrays above
  std::vector<float> lx, ly, lz, hx, hy, hz;  // per segment: the box of its points
  std::size_t points = 0;                     // real candidates (without the padding)
  void clear() {
    x.clear(), y.clear(), z.clear(), id.clear(), begin.clear(), end.clear();
    lx.clear(), ly.clear(), lz.clear(), hx.clear(), hy.clear(), hz.clear();
    points = 0;
  }
  std::size_t size() const { return x.size(); }
  std::size_t segments() const { return begin.size(); }
  // Pads the segment list to a multiple of 4 with empty segments whose box is
  // infinitely far, for the four-wide box distances.
  void seal() {
    while (begin.size() % 4 != 0) {
      begin.push_back(0), end.push_back(0);
      lx.push_back(kInf), ly.push_back(kInf), lz.push_back(kInf);
      hx.push_back(kInf), hy.push_back(kInf), hz.push_back(kInf);
    }
    // Slack for the eight-wide loop's last step over a segment padded to four.
    for (int i = 0; i < 4; ++i) x.push_back(kNaN), y.push_back(kNaN), z.push_back(kNaN), id.push_back(-1);
    d2.resize(x.size());
  }
};

struct Scratch {
  Candidates block, wide;
  std::vector<float> boxD2;            // per segment: squared distance from the query to its box
  std::vector<std::uint8_t> done;      // per segment: distances computed
  std::vector<std::uint32_t> list;     // segments to compute now
  std::vector<float> pd, pd2;          // squared distances of the candidates that passed (two buffers)
  std::vector<std::uint32_t> ps, ps2;  // and their slots
  std::vector<std::uint64_t> packed;   // for the rare full selection
  std::vector<float> ox, oy, oz;       // the answer's coordinates
  std::vector<int> oid;                // and ids
  std::vector<std::uint64_t> farHeap;  // a far query's k nearest so far: (squared distance bits, point)
  std::vector<std::pair<float, std::uint32_t>> farQueue;  // and the far-tree nodes it has still to walk
  // The four selection buffers hold n entries and 8 of slack, together.
  void reserveSelection(std::size_t n) {
    if (pd.size() >= n + 8) return;
    for (auto* v : {&pd, &pd2}) v->resize(n + 8);
    for (auto* v : {&ps, &ps2}) v->resize(n + 8);
  }
  float* answerD2 = nullptr;  // the last selection: into pd/pd2 and ps/ps2
  std::uint32_t* answerSlot = nullptr;
  long wideCell = -1;  // the cell whose 5x5x5 block `wide` holds
  float T = 0;         // the threshold the computed segments were last gathered with
};

// Squared distances from q to the boxes of the segments (four at a time:
// there are a few dozen). The same float operations as the point distances,
// in the same order: a point's distance is never below its box's.
void boxDistances(const float* q, const Candidates& c, float* out) {
  const std::size_t n = c.segments();
  std::size_t i = 0;
#ifdef __SSE2__
  const __m128 qx = _mm_set1_ps(q[0]), qy = _mm_set1_ps(q[1]), qz = _mm_set1_ps(q[2]), zero = _mm_setzero_ps();
  for (; i + 4 <= n; i += 4) {
    const __m128 gx =
        _mm_max_ps(_mm_max_ps(_mm_sub_ps(_mm_loadu_ps(&c.lx[i]), qx), _mm_sub_ps(qx, _mm_loadu_ps(&c.hx[i]))), zero);
    const __m128 gy =
        _mm_max_ps(_mm_max_ps(_mm_sub_ps(_mm_loadu_ps(&c.ly[i]), qy), _mm_sub_ps(qy, _mm_loadu_ps(&c.hy[i]))), zero);
    const __m128 gz =
        _mm_max_ps(_mm_max_ps(_mm_sub_ps(_mm_loadu_ps(&c.lz[i]), qz), _mm_sub_ps(qz, _mm_loadu_ps(&c.hz[i]))), zero);
    _mm_storeu_ps(out + i, _mm_add_ps(_mm_add_ps(_mm_mul_ps(gx, gx), _mm_mul_ps(gy, gy)), _mm_mul_ps(gz, gz)));
  }
#endif
  for (; i < n; ++i) {
    const float gx = std::max(std::max(c.lx[i] - q[0], q[0] - c.hx[i]), 0.0f);
    const float gy = std::max(std::max(c.ly[i] - q[1], q[1] - c.hy[i]), 0.0f);
    const float gz = std::max(std::max(c.lz[i] - q[2], q[2] - c.hz[i]), 0.0f);
    out[i] = gx * gx + gy * gy + gz * gz;
  }
}

// Squared distances from q to the candidates of the listed segments (into
// c.d2); those within T are appended to (pd, ps). Returns how many. Plain
// multiplies and adds, never fused: the distances must be the same on every
// machine and the same as the kd-tree's (FLANN sums the squares in order).
std::size_t distancesBelowSse(const float* q, Candidates& c, const std::uint32_t* list, std::size_t count, float T,
                              float* pd, std::uint32_t* ps) {
  const float* __restrict xs = c.x.data();
  const float* __restrict ys = c.y.data();
  const float* __restrict zs = c.z.data();
  float* __restrict d2 = c.d2.data();
  std::size_t passed = 0;
  for (std::size_t l = 0; l < count; ++l) {
    const std::size_t end = c.end[list[l]];
    std::size_t i = c.begin[list[l]];
#ifdef __SSE2__
    const __m128 qx = _mm_set1_ps(q[0]), qy = _mm_set1_ps(q[1]), qz = _mm_set1_ps(q[2]), t = _mm_set1_ps(T);
    for (; i < end; i += 4) {
      const __m128 dx = _mm_sub_ps(_mm_loadu_ps(xs + i), qx);
      const __m128 dy = _mm_sub_ps(_mm_loadu_ps(ys + i), qy);
      const __m128 dz = _mm_sub_ps(_mm_loadu_ps(zs + i), qz);
      const __m128 d = _mm_add_ps(_mm_add_ps(_mm_mul_ps(dx, dx), _mm_mul_ps(dy, dy)), _mm_mul_ps(dz, dz));
      _mm_storeu_ps(d2 + i, d);
      for (int mask = _mm_movemask_ps(_mm_cmple_ps(d, t)); mask != 0; mask &= mask - 1) {
        const std::size_t j = i + std::size_t(__builtin_ctz(unsigned(mask)));
        pd[passed] = d2[j];
        ps[passed++] = std::uint32_t(j);
      }
    }
#else
    for (; i < end; ++i) {
      const float dx = xs[i] - q[0], dy = ys[i] - q[1], dz = zs[i] - q[2];
      d2[i] = dx * dx + dy * dy + dz * dz;
      if (d2[i] <= T) pd[passed] = d2[i], ps[passed++] = std::uint32_t(i);
    }
#endif
  }
  return passed;
}

// The entries of (pd, ps)[0, n) within t, compacted into (outD, outS); returns how many.
std::size_t keepBelowScalar(const float* pd, const std::uint32_t* ps, std::size_t n, float t, float* outD,
                            std::uint32_t* outS) {
  std::size_t kept = 0;
  for (std::size_t j = 0; j < n; ++j) {
    outD[kept] = pd[j], outS[kept] = ps[j];
    kept += pd[j] <= t;
  }
  return kept;
}

float maxValueScalar(const float* pd, std::size_t n) {
  float m = pd[0];
  for (std::size_t j = 1; j < n; ++j) m = std::max(m, pd[j]);
  return m;
}

// The position of the largest of pd[0, n).
std::size_t largestScalar(const float* pd, std::size_t n) {
  std::size_t largest = 0;
  for (std::size_t j = 1; j < n; ++j) largest = pd[j] > pd[largest] ? j : largest;
  return largest;
}

#if defined(__x86_64__) && defined(__GNUC__)
// The same eight at a time, for the machines that have AVX2 (chosen at run
// time: the build itself stays plain x86-64). No "fma" in the target, so that
// the compiler cannot fuse the multiplies and adds.

// For each 8-bit mask, the lanes whose bit is set, one per byte, first to last:
// the permutation that packs them to the front.
struct CompressTable {
  std::uint64_t lanes[256];
  CompressTable() {
    for (unsigned m = 0; m < 256; ++m) {
      std::uint64_t v = 0;
      int at = 0;
      for (unsigned l = 0; l < 8; ++l)
        if (m & (1u << l)) v |= std::uint64_t(l) << (8 * at++);
      lanes[m] = v;
    }
  }
};
const CompressTable kCompress;

// Stores the lanes of (d, slots) selected by mask at pd, ps (writing up to 8
// entries); returns how many were selected.
__attribute__((target("avx2"))) inline std::size_t compressStore(__m256 d, __m256i slots, unsigned mask, float* pd,
                                                                 std::uint32_t* ps) {
  const __m256i perm = _mm256_cvtepu8_epi32(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(&kCompress.lanes[mask])));
  _mm256_storeu_ps(pd, _mm256_permutevar8x32_ps(d, perm));
  _mm256_storeu_si256(reinterpret_cast<__m256i*>(ps), _mm256_permutevar8x32_epi32(slots, perm));
  return std::size_t(__builtin_popcount(mask));
}

__attribute__((target("avx2"))) std::size_t distancesBelowAvx2(const float* q, Candidates& c, const std::uint32_t* list,
                                                               std::size_t count, float T, float* pd,
                                                               std::uint32_t* ps) {
  const float* __restrict xs = c.x.data();
  const float* __restrict ys = c.y.data();
  const float* __restrict zs = c.z.data();
  float* __restrict d2 = c.d2.data();
  std::size_t passed = 0;
  const __m256 qx = _mm256_set1_ps(q[0]), qy = _mm256_set1_ps(q[1]), qz = _mm256_set1_ps(q[2]), t = _mm256_set1_ps(T);
  const __m256i lane = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
  for (std::size_t l = 0; l < count; ++l) {
    const std::size_t end = c.end[list[l]];
    for (std::size_t i = c.begin[list[l]]; i < end; i += 8) {
      // Segments are padded to 4: the last step may cover the next segment's
      // first four, which are then computed (same values) but neither stored nor packed.
      const __m256 dx = _mm256_sub_ps(_mm256_loadu_ps(xs + i), qx);
      const __m256 dy = _mm256_sub_ps(_mm256_loadu_ps(ys + i), qy);
      const __m256 dz = _mm256_sub_ps(_mm256_loadu_ps(zs + i), qz);
      const __m256 d =
          _mm256_add_ps(_mm256_add_ps(_mm256_mul_ps(dx, dx), _mm256_mul_ps(dy, dy)), _mm256_mul_ps(dz, dz));
      unsigned mask = unsigned(_mm256_movemask_ps(_mm256_cmp_ps(d, t, _CMP_LE_OQ)));
      if (i + 8 > end) {
        mask &= 0x0fu;
        _mm_storeu_ps(d2 + i, _mm256_castps256_ps128(d));
      } else {
        _mm256_storeu_ps(d2 + i, d);
      }
      passed += compressStore(d, _mm256_add_epi32(_mm256_set1_epi32(int(i)), lane), mask, pd + passed, ps + passed);
    }
  }
  return passed;
}

// keepBelowScalar eight at a time; reads (not uses) up to 7 entries past n.
__attribute__((target("avx2"))) std::size_t keepBelowAvx2(const float* pd, const std::uint32_t* ps, std::size_t n,
                                                          float t, float* outD, std::uint32_t* outS) {
  const __m256 tv = _mm256_set1_ps(t);
  std::size_t kept = 0;
  for (std::size_t j = 0; j < n; j += 8) {
    const __m256 d = _mm256_loadu_ps(pd + j);
    unsigned mask = unsigned(_mm256_movemask_ps(_mm256_cmp_ps(d, tv, _CMP_LE_OQ)));
    if (j + 8 > n) mask &= (1u << (n - j)) - 1;
    kept +=
        compressStore(d, _mm256_loadu_si256(reinterpret_cast<const __m256i*>(ps + j)), mask, outD + kept, outS + kept);
  }
  return kept;
}

// regather eight at a time, without a branch per candidate: segments are
// padded to 4 with NaN distances (which pass no test), and a step that would
// cross into the next segment keeps its first four lanes only.
__attribute__((target("avx2"))) std::size_t regatherAvx2(const Candidates& c, const std::uint32_t* list,
                                                         std::size_t count, float lo, float hi, float* pd,
                                                         std::uint32_t* ps) {
  const float* __restrict d2 = c.d2.data();
  const __m256 lov = _mm256_set1_ps(lo), hiv = _mm256_set1_ps(hi);
  const __m256i lane = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
  std::size_t passed = 0;
  for (std::size_t l = 0; l < count; ++l) {
    const std::size_t end = c.end[list[l]];
    for (std::size_t i = c.begin[list[l]]; i < end; i += 8) {
      const __m256 d = _mm256_loadu_ps(d2 + i);
      unsigned mask = unsigned(
          _mm256_movemask_ps(_mm256_and_ps(_mm256_cmp_ps(d, lov, _CMP_GT_OQ), _mm256_cmp_ps(d, hiv, _CMP_LE_OQ))));
      if (i + 8 > end) mask &= 0x0fu;
      passed += compressStore(d, _mm256_add_epi32(_mm256_set1_epi32(int(i)), lane), mask, pd + passed, ps + passed);
    }
  }
  return passed;
}

// The largest of pd[0, n) (n >= 1), eight at a time; reads (not uses) up to 7 entries past n.
__attribute__((target("avx2"))) float maxValueAvx2(const float* pd, std::size_t n) {
  const __m256i lane = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
  const __m256 none = _mm256_set1_ps(-kInf);
  __m256 best = none;
  for (std::size_t j = 0; j < n; j += 8) {
    const __m256 valid = _mm256_castsi256_ps(_mm256_cmpgt_epi32(_mm256_set1_epi32(int(n - j)), lane));
    best = _mm256_max_ps(best, _mm256_blendv_ps(none, _mm256_loadu_ps(pd + j), valid));
  }
  __m256 m = _mm256_max_ps(best, _mm256_permute2f128_ps(best, best, 1));
  m = _mm256_max_ps(m, _mm256_shuffle_ps(m, m, _MM_SHUFFLE(1, 0, 3, 2)));
  m = _mm256_max_ps(m, _mm256_shuffle_ps(m, m, _MM_SHUFFLE(2, 3, 0, 1)));
  return _mm256_cvtss_f32(m);
}

// largestScalar eight at a time; reads (not uses) up to 7 entries past n.
__attribute__((target("avx2"))) std::size_t largestAvx2(const float* pd, std::size_t n) {
  const __m256 m = _mm256_set1_ps(maxValueAvx2(pd, n));
  for (std::size_t j = 0; j < n; j += 8) {
    unsigned mask = unsigned(_mm256_movemask_ps(_mm256_cmp_ps(_mm256_loadu_ps(pd + j), m, _CMP_EQ_OQ)));
    if (j + 8 > n) mask &= (1u << (n - j)) - 1;
    if (mask) return j + std::size_t(__builtin_ctz(mask));
  }
  return 0;
}
#endif

// The candidates of the listed (already computed) segments whose distance is
// in (lo, hi], appended to (pd, ps).
std::size_t regatherScalar(const Candidates& c, const std::uint32_t* list, std::size_t count, float lo, float hi,
                           float* pd, std::uint32_t* ps) {
  std::size_t passed = 0;
  for (std::size_t l = 0; l < count; ++l)
    for (std::size_t i = c.begin[list[l]]; i < c.end[list[l]]; ++i) {
      const float d = c.d2[i];
      if (d > lo && d <= hi) pd[passed] = d, ps[passed++] = std::uint32_t(i);
    }
  return passed;
}

// The kernels of the selection, the AVX2 ones when the machine has it.
struct Kernels {
  std::size_t (*distancesBelow)(const float*, Candidates&, const std::uint32_t*, std::size_t, float, float*,
                                std::uint32_t*) = distancesBelowSse;
  std::size_t (*keepBelow)(const float*, const std::uint32_t*, std::size_t, float, float*,
                           std::uint32_t*) = keepBelowScalar;
  std::size_t (*largest)(const float*, std::size_t) = largestScalar;
  float (*maxValue)(const float*, std::size_t) = maxValueScalar;
  std::size_t (*regather)(const Candidates&, const std::uint32_t*, std::size_t, float, float, float*,
                          std::uint32_t*) = regatherScalar;
  Kernels() {
#if defined(__x86_64__) && defined(__GNUC__)
    __builtin_cpu_init();  // this runs from a static initialiser, perhaps before libgcc's
    // WB_NO_AVX2=1 keeps the SSE2 kernels, so that the tests can check them on an AVX2 machine.
    if (__builtin_cpu_supports("avx2") && !std::getenv("WB_NO_AVX2"))
      distancesBelow = distancesBelowAvx2, keepBelow = keepBelowAvx2, largest = largestAvx2, regather = regatherAvx2,
      maxValue = maxValueAvx2;
#endif
  }
};
const Kernels kKernels;

}  // namespace

struct GridNeighbours::Impl {
  std::size_t n = 0;
  int k = 0;  // min(k, n)
  float cell = 1;
  double ox = 0, oy = 0, oz = 0;  // the grid's origin
  int nx = 1, ny = 1, nz = 1;
  std::vector<float> sx, sy, sz;         // the points in cell order
  std::vector<int> sidx;                 // their positions in the input
  std::vector<std::uint32_t> cellStart;  // cells + 1 entries
  std::vector<std::int32_t> cix, ciy, ciz;
  // Per cell: the box of its points, together (a far query reads a cell's
  // box at a random place: one cache line, not six).
  struct CellBox {
    float lo[3], hi[3];
    void include(const CellBox& o) {
      for (int d = 0; d < 3; ++d) lo[d] = std::min(lo[d], o.lo[d]), hi[d] = std::max(hi[d], o.hi[d]);
    }
  };
  std::vector<CellBox> box;
  // The cells of a block are found by column (ix, iy): the cells are sorted by
  // (ix, iy, iz), so each column's are contiguous and colStart (nx * ny + 1
  // entries) gives their range; a grid with too many columns for that uses a
  // hash table of the cells instead.
  bool dense = false;
  std::vector<std::uint32_t> colStart;
  std::vector<std::uint64_t> hashKey;
  std::vector<std::uint32_t> hashCell;
  std::uint64_t hashMask = 0;
  // For far outliers, built on first need (buildFarIndex): the cells in the
  // order of the far tree's leaves, and its nodes.
  mutable std::once_flag farOnce;
  mutable std::vector<std::uint32_t> farCells;
  mutable std::vector<CellBox> farBoxes;  // their boxes, in the same order (a leaf's are together)
  struct FarNode;
  mutable std::vector<FarNode> farNodes;
  mutable std::atomic<std::size_t> widened{0};
  // Coincident copies beyond k of one position (collapseCoincident): the
  // input positions answered with the answer of kept slot p are
  // aliasIds[aliasStart[p], aliasStart[p + 1]). Empty when there are none.
  std::vector<std::uint32_t> aliasStart;
  std::vector<int> aliasIds;

  std::uint64_t key(std::int64_t ix, std::int64_t iy, std::int64_t iz) const {
    return (std::uint64_t(ix) * std::uint64_t(ny) + std::uint64_t(iy)) * std::uint64_t(nz) + std::uint64_t(iz);
  }
  static std::uint64_t hash(std::uint64_t key) { return (key * 0x9E3779B97F4A7C15ull) >> 17; }

  long find(std::int64_t ix, std::int64_t iy, std::int64_t iz) const {
    if (ix < 0 || iy < 0 || iz < 0 || ix >= nx || iy >= ny || iz >= nz) return -1;
    const std::uint64_t kk = key(ix, iy, iz);
    for (std::uint64_t h = hash(kk) & hashMask;; h = (h + 1) & hashMask) {
      if (hashKey[h] == kk) return long(hashCell[h]);
      if (hashKey[h] == ~0ull) return -1;
    }
  }

  void appendCell(long c, Candidates& out) const {
    const std::size_t at = out.x.size(), first = cellStart[c], count = cellStart[c + 1] - first;
    const std::size_t padded = (count + 3) & ~std::size_t(3);
    out.begin.push_back(std::uint32_t(at));
    // Appended, then padded: no fill of what is copied over at once.
    out.x.insert(out.x.end(), &sx[first], &sx[first] + count);
    out.y.insert(out.y.end(), &sy[first], &sy[first] + count);
    out.z.insert(out.z.end(), &sz[first], &sz[first] + count);
    out.id.insert(out.id.end(), &sidx[first], &sidx[first] + count);
    for (std::size_t j = count; j < padded; ++j) out.x.push_back(kNaN), out.y.push_back(kNaN), out.z.push_back(kNaN);
    out.id.resize(at + padded, -1);
    out.points += count;
    out.end.push_back(std::uint32_t(at + padded));
    const CellBox& b = box[std::size_t(c)];
    out.lx.push_back(b.lo[0]), out.ly.push_back(b.lo[1]), out.lz.push_back(b.lo[2]);
    out.hx.push_back(b.hi[0]), out.hy.push_back(b.hi[1]), out.hz.push_back(b.hi[2]);
  }

  void gatherBlock(std::int64_t ix, std::int64_t iy, std::int64_t iz, int rho, Candidates& out) const {
    out.clear();
    if (dense) {
      for (std::int64_t a = std::max<std::int64_t>(0, ix - rho); a <= std::min<std::int64_t>(nx - 1, ix + rho); ++a)
        for (std::int64_t b = std::max<std::int64_t>(0, iy - rho); b <= std::min<std::int64_t>(ny - 1, iy + rho); ++b) {
          const std::size_t column = std::size_t(a) * std::size_t(ny) + std::size_t(b);
          const std::uint32_t first = colStart[column], last = colStart[column + 1];
          std::uint32_t c = first;
          const std::int32_t zlo = std::int32_t(iz - rho), zhi = std::int32_t(iz + rho);
          if (last - first > 8)
            c = std::uint32_t(std::lower_bound(ciz.begin() + first, ciz.begin() + last, zlo) - ciz.begin());
          else
            while (c < last && ciz[c] < zlo) ++c;
          for (; c < last && ciz[c] <= zhi; ++c) appendCell(long(c), out);
        }
      out.seal();
      return;
    }
    for (std::int64_t a = ix - rho; a <= ix + rho; ++a)
      for (std::int64_t b = iy - rho; b <= iy + rho; ++b)
        for (std::int64_t c = iz - rho; c <= iz + rho; ++c) {
          const long id = find(a, b, c);
          if (id >= 0) appendCell(id, out);
        }
    out.seal();
  }

  // Squared distance from q to the nearest face of the block of cells within
  // rho of (ix, iy, iz); infinite when the block holds the whole grid.
  float blockBound(const float* q, std::int64_t ix, std::int64_t iy, std::int64_t iz, int rho) const {
    double bound = std::numeric_limits<double>::infinity();
    const std::int64_t idx[3] = {ix, iy, iz};
    const int dims[3] = {nx, ny, nz};
    const double origin[3] = {ox, oy, oz};
    for (int a = 0; a < 3; ++a) {
      if (idx[a] - rho > 0) bound = std::min(bound, q[a] - (origin[a] + double(idx[a] - rho) * cell));
      if (idx[a] + rho + 1 < dims[a]) bound = std::min(bound, origin[a] + double(idx[a] + rho + 1) * cell - q[a]);
    }
    if (!std::isfinite(bound)) return kInf;
    // A point binned by rounding just across a face must not be missed.
    bound -= 1e-4 * cell;
    return bound > 0 ? float(bound * bound) : 0.0f;
  }

  // The k nearest of the candidates to q, left in s.pd / s.ps [0, k); returns
  // the k-th squared distance (infinite when there are fewer than k
  // candidates). T: the first threshold, the previous query's k-th distance
  // a little enlarged when `adaptive` (neighbouring queries have similar
  // ones), else a known upper bound of the k-th distance (infinite when none
  // is known). Only the segments whose box lies within the threshold are
  // computed; the threshold grows (by the count: on a surface the count grows
  // like the squared distance) until k pass, then shrinks by interpolation
  // until exactly k remain, so that nothing is sorted.
  float selectK(const float* q, Candidates& c, Scratch& s, float T, bool adaptive) const {
    const std::size_t want = std::size_t(k);
    if (c.points < want) return kInf;
    const std::size_t segs = c.segments();
    // One slot of slack in `list`: the loop below writes each segment's entry
    // before it knows whether it is fresh, one past the end once all are done.
    if (s.boxD2.size() < segs) s.boxD2.resize(segs), s.list.resize(segs + 1);
    s.reserveSelection(c.size());
    boxDistances(q, c, s.boxD2.data());
    float* pd = s.pd.data();
    std::uint32_t* ps = s.ps.data();
    std::uint32_t* list = s.list.data();
    std::size_t passed = 0, doneCount = 0;
    if (adaptive) T = std::max(T, 1e-12f);
    for (int attempt = 0;; ++attempt) {
      // The segments computed before: those that now pass. Then the segments newly in reach.
      if (attempt > 0) passed += kKernels.regather(c, list, doneCount, s.T, T, pd + passed, ps + passed);
      // (Those within the previous threshold were computed then.)
      const float before = attempt > 0 ? s.T : -1.0f;
      std::size_t fresh = 0;
      for (std::size_t g = 0; g < segs; ++g) {
        list[doneCount + fresh] = std::uint32_t(g);
        fresh += s.boxD2[g] > before && s.boxD2[g] <= T;
      }
      passed += kKernels.distancesBelow(q, c, list + doneCount, fresh, T, pd + passed, ps + passed);
      doneCount += fresh;
      s.T = T;  // what regather starts from
      if (passed >= want || T == kInf) break;
      T = attempt >= 8 ? kInf : T * (passed == 0 ? 4.0f : std::min(4.0f, (float(want) + 1.5f) / float(passed)));
    }
    if (passed < want) return kInf;
    // Narrow [lo, hi] (fewer than k within lo, at least k within hi) to k,
    // interpolating the count linearly in the squared distance.
    float hi = T, lo = 0;
    std::size_t below = 0;
    if (!(hi < kInf)) hi = *std::max_element(pd, pd + passed);
    for (int step = 0; passed > want + 3 && step < 6; ++step) {
      const float t = lo + (hi - lo) * (float(want - below) + 0.5f) / float(passed - below);
      float* pd2 = pd == s.pd.data() ? s.pd2.data() : s.pd.data();
      std::uint32_t* ps2 = ps == s.ps.data() ? s.ps2.data() : s.ps.data();
      const std::size_t kept = kKernels.keepBelow(pd, ps, passed, t, pd2, ps2);
      if (kept >= want)
        pd = pd2, ps = ps2, passed = kept, hi = t;
      else
        lo = t, below = kept;
    }
    if (passed > want + 3) {  // ties, or a lopsided distribution: a full selection
      if (s.packed.size() < passed) s.packed.resize(passed);
      for (std::size_t j = 0; j < passed; ++j) s.packed[j] = (std::uint64_t(floatBits(pd[j])) << 32) | ps[j];
      std::nth_element(s.packed.begin(), s.packed.begin() + std::ptrdiff_t(want - 1),
                       s.packed.begin() + std::ptrdiff_t(passed));
      for (std::size_t j = 0; j < want; ++j)
        pd[j] = c.d2[s.packed[j] & 0xffffffffu], ps[j] = std::uint32_t(s.packed[j]);
      passed = want;
    }
    for (; passed > want; --passed) {  // drop the largest few
      const std::size_t largest = kKernels.largest(pd, passed);
      pd[largest] = pd[passed - 1], ps[largest] = ps[passed - 1];
    }
    const float kth = kKernels.maxValue(pd, want);
    s.answerD2 = pd, s.answerSlot = ps;
    return kth;
  }

  // The answer of the last selectK, with what the visitor needs copied out.
  KnnAnswer answer(std::size_t point, const float* q, const Candidates& c, Scratch& s, unsigned needs) const {
    const std::size_t padded = (std::size_t(k) + 7) & ~std::size_t(7);
    float* d2 = s.answerD2;
    for (std::size_t j = std::size_t(k); j < padded; ++j) d2[j] = 0;  // the buffers hold size() + 8
    KnnAnswer a;
    a.point = point;
    a.qx = q[0], a.qy = q[1], a.qz = q[2];
    a.found = k;
    a.d2_ = d2;
    if (needs & kKnnCoordinates) {
      if (s.ox.size() < padded) s.ox.resize(padded), s.oy.resize(padded), s.oz.resize(padded);
      for (std::size_t j = 0; j < std::size_t(k); ++j) {
        const std::uint32_t slot = s.answerSlot[j];
        s.ox[j] = c.x[slot], s.oy[j] = c.y[slot], s.oz[j] = c.z[slot];
      }
      for (std::size_t j = std::size_t(k); j < padded; ++j) s.ox[j] = q[0], s.oy[j] = q[1], s.oz[j] = q[2];
      a.x_ = s.ox.data(), a.y_ = s.oy.data(), a.z_ = s.oz.data();
    }
    if (needs & kKnnIds) {
      if (s.oid.size() < padded) s.oid.resize(padded);
      for (std::size_t j = 0; j < std::size_t(k); ++j) s.oid[j] = c.id[s.answerSlot[j]];
      for (std::size_t j = std::size_t(k); j < padded; ++j) s.oid[j] = int(point);
      a.id_ = s.oid.data();
    }
    return a;
  }

  // Bins the points in cells of `cell` mm over the box [lo, hi].
  void build(const pcl::PointCloud<pcl::PointXYZ>& cloud, const Indices* subset, double cell_mm,
             const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
    auto pointAt = [&](std::size_t j) -> const pcl::PointXYZ& { return cloud[subset ? std::size_t((*subset)[j]) : j]; };
    const double cell = cell_mm;
    Impl& g = *this;
    g.cellStart.clear(), g.cix.clear(), g.ciy.clear(), g.ciz.clear();
    g.cell = float(cell);
    g.ox = lo.x(), g.oy = lo.y(), g.oz = lo.z();
    g.nx = int((hi.x() - lo.x()) / cell) + 1;
    g.ny = int((hi.y() - lo.y()) / cell) + 1;
    g.nz = int((hi.z() - lo.z()) / cell) + 1;

    // Points sorted by cell key, in 32-bit keys when the grid allows (half
    // the memory to fill and sort).
    const std::uint64_t cellsTotal = std::uint64_t(g.nx) * std::uint64_t(g.ny) * std::uint64_t(g.nz);
    int bits = 1;
    while (bits < 64 && (std::uint64_t(1) << bits) < cellsTotal) ++bits;
    // A coordinate's cell index along one axis (origin o, `count` cells).
    auto axisIndex = [cell](float v, double o, int count) {
      return std::max<std::int64_t>(0, std::min<std::int64_t>(count - 1, std::int64_t((v - o) / cell)));
    };
    auto cellKey = [&](const pcl::PointXYZ& p) {
      return g.key(axisIndex(p.x, g.ox, g.nx), axisIndex(p.y, g.oy, g.ny), axisIndex(p.z, g.oz, g.nz));
    };
    auto addCell = [&](std::uint32_t first, std::uint64_t kk) {
      g.cellStart.push_back(first);
      g.ciz.push_back(std::int32_t(kk % std::uint64_t(g.nz)));
      g.ciy.push_back(std::int32_t((kk / std::uint64_t(g.nz)) % std::uint64_t(g.ny)));
      g.cix.push_back(std::int32_t(kk / std::uint64_t(g.nz) / std::uint64_t(g.ny)));
    };
    g.sx.resize(g.n), g.sy.resize(g.n), g.sz.resize(g.n), g.sidx.resize(g.n);
    // With no more columns (ix, iy) than four per point: the points counted
    // into columns, then each column sorted by iz. Only the output arrays
    // and one array of counts are new memory, where the radix sort below
    // needs four more arrays as long as the cloud: with the default
    // allocator each new 4 KiB page costs about 11 µs here, and those four
    // took 110 ms of the 2.6 M-point scan's 200 ms build. The order within a
    // cell is the input's, as with the stable radix sort.
    const std::uint64_t columnsTotal = std::uint64_t(g.nx) * std::uint64_t(g.ny);
    if (columnsTotal <= 4 * std::uint64_t(g.n) + 65536) {
      auto column = [&](const pcl::PointXYZ& p) {
        return std::size_t(axisIndex(p.x, g.ox, g.nx)) * std::size_t(g.ny) + std::size_t(axisIndex(p.y, g.oy, g.ny));
      };
      std::vector<std::uint32_t> start(std::size_t(columnsTotal) + 1, 0);
      for (std::size_t j = 0; j < g.n; ++j) ++start[column(pointAt(j)) + 1];
      for (std::size_t c = 1; c <= std::size_t(columnsTotal); ++c) start[c] += start[c - 1];
      std::vector<std::uint32_t> next(start.begin(), start.end() - 1);
      for (std::size_t j = 0; j < g.n; ++j) {
        const auto& p = pointAt(j);
        const std::uint32_t at = next[column(p)]++;
        g.sx[at] = p.x, g.sy[at] = p.y, g.sz[at] = p.z;
        g.sidx[at] = int(j);
      }
      std::vector<std::uint64_t> order;  // one column's (iz, position) pairs
      std::vector<float> tx, ty, tz;
      std::vector<int> tid;
      for (std::size_t c = 0; c < std::size_t(columnsTotal); ++c) {
        const std::uint32_t first = start[c], last = start[c + 1];
        if (first == last) continue;
        order.clear();
        bool sorted = true;
        for (std::uint32_t at = first; at < last; ++at) {
          order.push_back((std::uint64_t(axisIndex(g.sz[at], g.oz, g.nz)) << 32) | (at - first));
          sorted = sorted && (at == first || order[at - first] >= order[at - first - 1]);
        }
        if (!sorted) {
          std::sort(order.begin(), order.end());  // by iz, then by position: stable
          const std::size_t m = last - first;
          tx.assign(&g.sx[first], &g.sx[first] + m), ty.assign(&g.sy[first], &g.sy[first] + m);
          tz.assign(&g.sz[first], &g.sz[first] + m), tid.assign(&g.sidx[first], &g.sidx[first] + m);
          for (std::size_t i = 0; i < m; ++i) {
            const std::uint32_t from = std::uint32_t(order[i]);
            g.sx[first + i] = tx[from], g.sy[first + i] = ty[from], g.sz[first + i] = tz[from];
            g.sidx[first + i] = tid[from];
          }
        }
        for (std::uint32_t i = 0; i < last - first; ++i)
          if (i == 0 || (order[i] >> 32) != (order[i - 1] >> 32))
            addCell(first + i, std::uint64_t(c) * std::uint64_t(g.nz) + (order[i] >> 32));
      }
      g.cellStart.push_back(std::uint32_t(g.n));
      return finishCells();
    }
    auto binAndSort = [&](auto zero) {
      using Key = decltype(zero);
      std::vector<Key> keys(g.n);
      std::vector<std::uint32_t> order(g.n);
      for (std::size_t j = 0; j < g.n; ++j) {
        keys[j] = Key(cellKey(pointAt(j)));
        order[j] = std::uint32_t(j);
      }
      radixSort(keys, order, bits);

      for (std::size_t s = 0; s < g.n; ++s) {
        const auto& p = pointAt(order[s]);
        g.sx[s] = p.x, g.sy[s] = p.y, g.sz[s] = p.z;
        g.sidx[s] = int(order[s]);
        if (s == 0 || keys[s] != keys[s - 1]) addCell(std::uint32_t(s), keys[s]);
      }
    };
    if (bits <= 32)
      binAndSort(std::uint32_t(0));
    else
      binAndSort(std::uint64_t(0));
    g.cellStart.push_back(std::uint32_t(g.n));
    finishCells();
  }

  // After the binning: each cell's box, and the way to find the cells of a column.
  void finishCells() {
    Impl& g = *this;
    // The box of each cell's points: a query skips the cells whose box is
    // farther than its current bound on the k-th distance.
    const std::size_t cellCount = g.cix.size();
    g.box.assign(cellCount, CellBox{{kInf, kInf, kInf}, {-kInf, -kInf, -kInf}});
    for (std::size_t c = 0; c < cellCount; ++c)
      for (std::uint32_t p = g.cellStart[c]; p < g.cellStart[c + 1]; ++p) {
        CellBox& b = g.box[c];
        b.lo[0] = std::min(b.lo[0], g.sx[p]), b.hi[0] = std::max(b.hi[0], g.sx[p]);
        b.lo[1] = std::min(b.lo[1], g.sy[p]), b.hi[1] = std::max(b.hi[1], g.sy[p]);
        b.lo[2] = std::min(b.lo[2], g.sz[p]), b.hi[2] = std::max(b.hi[2], g.sz[p]);
      }
    const std::size_t cells = g.cix.size();
    const std::uint64_t columns = std::uint64_t(g.nx) * std::uint64_t(g.ny);
    g.dense = columns <= 8 * std::uint64_t(g.n) + 65536;
    g.colStart.clear(), g.hashKey.clear(), g.hashCell.clear();
    if (g.dense) {
      g.colStart.assign(std::size_t(columns) + 1, 0);
      for (std::size_t c = 0; c < cells; ++c)
        ++g.colStart[std::size_t(g.cix[c]) * std::size_t(g.ny) + std::size_t(g.ciy[c]) + 1];
      for (std::size_t col = 1; col <= columns; ++col) g.colStart[col] += g.colStart[col - 1];
      return;
    }
    std::size_t table = 1;
    while (table < 2 * cells) table <<= 1;
    g.hashMask = table - 1;
    g.hashKey.assign(table, ~0ull);
    g.hashCell.assign(table, 0);
    for (std::size_t c = 0; c < cells; ++c) {
      const std::uint64_t kk = g.key(g.cix[c], g.ciy[c], g.ciz[c]);
      std::uint64_t h = Impl::hash(kk) & g.hashMask;
      while (g.hashKey[h] != ~0ull) h = (h + 1) & g.hashMask;
      g.hashKey[h] = kk;
      g.hashCell[h] = std::uint32_t(c);
    }
  }

  // Coincident points (a camera's invalid pixels written as (0, 0, 0), a scan
  // saved twice into one file): m copies in one cell cost m² distances, 25 s
  // for 10⁵. No query's k nearest can need more than k copies of a position
  // (any further copy lies at the same distance), so a cell keeps k copies of
  // each position and every other copy is answered with the answer of a kept
  // one: exact distances, as fast as distinct points. Only cells far fuller
  // than a surface's (about 3k points) are looked at.
  void collapseCoincident() {
    const std::size_t cells = cix.size(), big = std::max<std::size_t>(16 * std::size_t(k), 256);
    std::vector<std::uint8_t> drop;      // per slot, when any cell drops
    std::vector<std::uint32_t> aliasOf;  // per dropped slot: the kept slot it copies
    std::vector<std::uint32_t> order;
    for (std::size_t c = 0; c < cells; ++c) {
      const std::uint32_t first = cellStart[c], last = cellStart[c + 1];
      if (last - first < big) continue;
      order.resize(last - first);
      for (std::uint32_t i = 0; i < last - first; ++i) order[i] = first + i;
      // By position, then by input position (the kept copies are the first ones).
      std::sort(order.begin(), order.end(), [this](std::uint32_t a, std::uint32_t b) {
        if (sx[a] != sx[b]) return sx[a] < sx[b];
        if (sy[a] != sy[b]) return sy[a] < sy[b];
        if (sz[a] != sz[b]) return sz[a] < sz[b];
        return sidx[a] < sidx[b];
      });
      for (std::size_t i = 0; i < order.size();) {
        std::size_t j = i + 1;
        const std::uint32_t a = order[i];
        while (j < order.size() && sx[order[j]] == sx[a] && sy[order[j]] == sy[a] && sz[order[j]] == sz[a]) ++j;
        if (j - i > std::size_t(k)) {
          if (drop.empty()) drop.assign(sx.size(), 0), aliasOf.assign(sx.size(), 0);
          for (std::size_t t = i + std::size_t(k); t < j; ++t) drop[order[t]] = 1, aliasOf[order[t]] = a;
        }
        i = j;
      }
    }
    if (drop.empty()) return;
    // Compact the slots; each dropped copy is listed under its kept slot.
    std::vector<std::uint32_t> newSlot(sx.size());
    std::uint32_t kept = 0;
    for (std::size_t p = 0; p < sx.size(); ++p) newSlot[p] = drop[p] ? 0 : kept++;
    aliasStart.assign(std::size_t(kept) + 1, 0);
    for (std::size_t p = 0; p < sx.size(); ++p)
      if (drop[p]) ++aliasStart[newSlot[aliasOf[p]] + 1];
    for (std::size_t p = 1; p <= kept; ++p) aliasStart[p] += aliasStart[p - 1];
    aliasIds.resize(aliasStart[kept]);
    std::vector<std::uint32_t> next(aliasStart.begin(), aliasStart.end() - 1);
    for (std::size_t p = 0; p < sx.size(); ++p)
      if (drop[p]) aliasIds[next[newSlot[aliasOf[p]]]++] = sidx[p];
    std::vector<std::uint32_t> newStart(cells + 1, 0);
    for (std::size_t c = 0; c < cells; ++c) {
      std::uint32_t count = 0;
      for (std::uint32_t p = cellStart[c]; p < cellStart[c + 1]; ++p) count += !drop[p];
      newStart[c + 1] = newStart[c] + count;
    }
    for (std::size_t p = 0; p < sx.size(); ++p)
      if (!drop[p]) {
        const std::uint32_t to = newSlot[p];
        sx[to] = sx[p], sy[to] = sy[p], sz[to] = sz[p], sidx[to] = sidx[p];
      }
    sx.resize(kept), sy.resize(kept), sz.resize(kept), sidx.resize(kept);
    cellStart = std::move(newStart);
  }

  // The first cell size comes from a density guess; the k-th distances of a
  // sample of points, measured exactly on that grid, tell whether it was
  // right. Off by more than 25 %: binned again once.
  void calibrate(const pcl::PointCloud<pcl::PointXYZ>& cloud, const Indices* subset, const Eigen::Vector3d& lo,
                 const Eigen::Vector3d& hi) {
    if (cix.empty() || n < 1000) return;
    Scratch s;
    std::vector<float> kth;
    const std::size_t step = std::max<std::size_t>(1, n / 257);
    for (std::size_t p = step / 2; p < n; p += step) {
      const auto at = std::upper_bound(cellStart.begin(), cellStart.end(), std::uint32_t(p)) - cellStart.begin() - 1;
      const float q[3] = {sx[p], sy[p], sz[p]};
      gatherBlock(cix[at], ciy[at], ciz[at], 2, s.wide);
      const float d2 = selectK(q, s.wide, s, kInf, false);
      if (d2 <= blockBound(q, cix[at], ciy[at], ciz[at], 2)) kth.push_back(std::sqrt(d2));
    }
    if (kth.size() < 16) return;
    std::nth_element(kth.begin(), kth.begin() + kth.size() / 2, kth.end());
    const double ideal = std::max(kCellPerKth * kth[kth.size() / 2], (hi - lo).norm() * std::ldexp(1.0, -20));
    if (ideal > 0 && std::abs(ideal / cell - 1) > 0.25) build(cloud, subset, ideal, lo, hi);
  }

  // The far-outlier index: a kd-tree whose leaves are runs of up to
  // kFarLeaf cells and whose nodes carry the box of their cells' points. A far
  // query's neighbours lie many cells away (a median of 8 on the simulated
  // scans); FLANN's tree over the cells' centres bounds its branches by the
  // split planes only and took 14-23 µs per such query (1.7-1.9x this one's
  // time on the 2.6 M-point scan); this one prunes by true boxes and walks
  // the points in place.
  static constexpr std::uint32_t kFarLeaf = 16;
  static constexpr std::uint32_t kInner = ~std::uint32_t(0);
  struct FarNode {  // 32 bytes
    CellBox box;
    // A leaf: farCells[first, last). An inner node (last == kInner): its
    // children are the next node and node `first`.
    std::uint32_t first, last;
    bool leaf() const { return last != kInner; }
  };
  void buildFarIndex() const {
    farCells.resize(cix.size());
    for (std::size_t c = 0; c < farCells.size(); ++c) farCells[c] = std::uint32_t(c);
    farBoxes.resize(farCells.size());
    farNodes.clear();
    farNodes.reserve(2 * (farCells.size() / kFarLeaf + 1) + 1);
    buildFarNode(0, std::uint32_t(farCells.size()));
  }
  std::uint32_t buildFarNode(std::uint32_t first, std::uint32_t last) const {
    const std::uint32_t at = std::uint32_t(farNodes.size());
    farNodes.push_back(FarNode{});
    const std::int32_t* axes[3] = {cix.data(), ciy.data(), ciz.data()};
    if (last - first <= kFarLeaf) {
      FarNode& node = farNodes[at];
      node.first = first, node.last = last;
      node.box = CellBox{{kInf, kInf, kInf}, {-kInf, -kInf, -kInf}};
      for (std::uint32_t i = first; i < last; ++i) {
        farBoxes[i] = box[farCells[i]];
        node.box.include(farBoxes[i]);
      }
      return at;
    }
    // Split the widest extent of the cells' grid positions at the median.
    int axis = 0;
    std::int32_t widest = -1;
    for (int d = 0; d < 3; ++d) {
      std::int32_t lo = std::numeric_limits<std::int32_t>::max(), hi = std::numeric_limits<std::int32_t>::min();
      for (std::uint32_t i = first; i < last; ++i)
        lo = std::min(lo, axes[d][farCells[i]]), hi = std::max(hi, axes[d][farCells[i]]);
      if (hi - lo > widest) widest = hi - lo, axis = d;
    }
    const std::uint32_t mid = first + (last - first) / 2;
    const std::int32_t* key = axes[axis];
    std::nth_element(farCells.begin() + first, farCells.begin() + mid, farCells.begin() + last,
                     [key](std::uint32_t a, std::uint32_t b) { return key[a] < key[b]; });
    const std::uint32_t left = buildFarNode(first, mid), right = buildFarNode(mid, last);
    FarNode& node = farNodes[at];  // after the children: the vector may have moved
    node.first = right, node.last = kInner;
    node.box = farNodes[left].box;
    node.box.include(farNodes[right].box);
    return at;
  }
  // Squared distance from q to a box: the same float operations as
  // boxDistances, so that no point inside is nearer.
  static float nodeBoxD2(const float* q, const CellBox& b) {
    const float gx = std::max(std::max(b.lo[0] - q[0], q[0] - b.hi[0]), 0.0f);
    const float gy = std::max(std::max(b.lo[1] - q[1], q[1] - b.hi[1]), 0.0f);
    const float gz = std::max(std::max(b.lo[2] - q[2], q[2] - b.hi[2]), 0.0f);
    return gx * gx + gy * gy + gz * gz;
  }

  // Exact answer for a query far from its cell's neighbours: a best-first
  // walk of the far tree, keeping the k nearest points in a heap and pruning
  // every node and cell whose box is beyond the k-th of them (or beyond
  // `bound`, a known upper bound of it). The answer is left as after
  // selectK, with `wide` holding just the k points.
  float farQuery(const float* q, Scratch& s, float bound) const {
    std::call_once(farOnce, [this] { buildFarIndex(); });
    const std::size_t want = std::size_t(k);
    // (squared distance bits, point): the k nearest so far, a max-heap.
    std::vector<std::uint64_t>& heap = s.farHeap;
    heap.clear();
    float limit = bound;
    // Nodes by their box distance, nearest first: the heap fills with the
    // nearest cells' points, so its k-th bound is soon tight.
    auto& queue = s.farQueue;  // (box distance, node): a min-heap
    const auto nearer = [](const std::pair<float, std::uint32_t>& x, const std::pair<float, std::uint32_t>& y) {
      return x.first > y.first;
    };
    queue.clear();
    queue.emplace_back(0.0f, 0u);
    while (!queue.empty()) {
      std::pop_heap(queue.begin(), queue.end(), nearer);
      const auto [d2Node, at] = queue.back();
      queue.pop_back();
      if (d2Node > limit) break;  // and so are all the others
      const FarNode& node = farNodes[at];
      if (!node.leaf()) {
        for (const std::uint32_t child : {at + 1, node.first}) {
          const float d2 = nodeBoxD2(q, farNodes[child].box);
          if (d2 > limit) continue;
          queue.emplace_back(d2, child);
          std::push_heap(queue.begin(), queue.end(), nearer);
        }
        continue;
      }
      for (std::uint32_t i = node.first; i < node.last; ++i) {
        if (nodeBoxD2(q, farBoxes[i]) > limit) continue;
        const std::uint32_t c = farCells[i];
        for (std::uint32_t p = cellStart[c]; p < cellStart[c + 1]; ++p) {
          // The same float operations as distancesBelow.
          const float dx = sx[p] - q[0], dy = sy[p] - q[1], dz = sz[p] - q[2];
          const float d2 = dx * dx + dy * dy + dz * dz;
          const std::uint64_t entry = (std::uint64_t(floatBits(d2)) << 32) | p;
          if (heap.size() < want) {
            heap.push_back(entry);
            std::push_heap(heap.begin(), heap.end());
          } else if (entry < heap.front()) {
            replaceLargest(heap, entry);
          }
        }
        if (heap.size() == want) limit = std::min(limit, bitsFloat(std::uint32_t(heap.front() >> 32)));
      }
    }
    if (heap.size() < want) return kInf;  // not reached: the index holds every point, and n >= k
    // The answer: the k points as one segment of `wide`, in slots 0 .. k - 1.
    Candidates& c = s.wide;
    c.clear();
    const std::size_t padded = (want + 7) & ~std::size_t(7);
    s.reserveSelection(padded);
    for (std::size_t j = 0; j < want; ++j) {
      const std::uint32_t p = std::uint32_t(heap[j]);
      c.x.push_back(sx[p]), c.y.push_back(sy[p]), c.z.push_back(sz[p]), c.id.push_back(sidx[p]);
      s.pd[j] = bitsFloat(std::uint32_t(heap[j] >> 32));
      s.ps[j] = std::uint32_t(j);
    }
    s.answerD2 = s.pd.data(), s.answerSlot = s.ps.data();
    return bitsFloat(std::uint32_t(heap.front() >> 32));
  }

  // Replaces the largest entry of a max-heap by a smaller one (one sift down,
  // where pop_heap and push_heap would take two).
  static void replaceLargest(std::vector<std::uint64_t>& heap, std::uint64_t entry) {
    const std::size_t n = heap.size();
    std::size_t at = 0;
    for (;;) {
      std::size_t child = 2 * at + 1;
      if (child >= n) break;
      if (child + 1 < n && heap[child + 1] > heap[child]) ++child;
      if (heap[child] <= entry) break;
      heap[at] = heap[child];
      at = child;
    }
    heap[at] = entry;
  }
};

GridNeighbours::GridNeighbours(const pcl::PointCloud<pcl::PointXYZ>& cloud, const Indices* subset, int k)
    : impl_(std::make_unique<Impl>()) {
  Impl& g = *impl_;
  g.n = subset ? subset->size() : cloud.size();
  g.k = int(std::min<std::size_t>(std::size_t(std::max(k, 1)), g.n));
  if (g.n == 0) return;
  auto pointAt = [&](std::size_t j) -> const pcl::PointXYZ& { return cloud[subset ? std::size_t((*subset)[j]) : j]; };

  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (std::size_t j = 0; j < g.n; ++j) {
    const Eigen::Vector3d p = pointAt(j).getVector3fMap().cast<double>();
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const double diag = (hi - lo).norm();

  // The cell: about the k-th neighbour distance on a surface. The density
  // comes from a sample binned in a coarse grid over the sample's 1st-99th
  // percentile box (far outliers would make it coarse): the occupancy of the
  // cell a typical point lies in (the count-weighted median), each cell cut
  // by the surface over about 1.2 cell faces. A poor guess (a volume, not a
  // surface) costs speed, never exactness.
  double cell = 1.0;
  if (diag > 0) {
    const std::size_t stride = std::max<std::size_t>(1, g.n / 65536);
    std::vector<Eigen::Vector3d> sample;
    for (std::size_t j = 0; j < g.n; j += stride) sample.push_back(pointAt(j).getVector3fMap().cast<double>());
    Eigen::Vector3d rlo, rhi;
    for (int a = 0; a < 3; ++a) {
      std::vector<double> v(sample.size());
      for (std::size_t i = 0; i < sample.size(); ++i) v[i] = sample[i][a];
      const std::size_t l = v.size() / 100, h = v.size() - 1 - v.size() / 100;
      std::nth_element(v.begin(), v.begin() + l, v.end());
      rlo[a] = v[l];
      std::nth_element(v.begin(), v.begin() + h, v.end());
      rhi[a] = v[h];
    }
    const double c0 = std::max((rhi - rlo).norm() / 128, diag * 1e-6);
    std::vector<std::uint64_t> coarse;
    for (const auto& p : sample) {
      const Eigen::Vector3d q = (p - rlo) / c0;
      if (q.minCoeff() < 0 || q.maxCoeff() >= 255) continue;
      coarse.push_back((std::uint64_t(q.x()) * 256 + std::uint64_t(q.y())) * 256 + std::uint64_t(q.z()));
    }
    std::sort(coarse.begin(), coarse.end());
    std::vector<std::size_t> counts;
    for (std::size_t i = 0; i < coarse.size();) {
      std::size_t j = i;
      while (j < coarse.size() && coarse[j] == coarse[i]) ++j;
      counts.push_back(j - i);
      i = j;
    }
    std::sort(counts.begin(), counts.end());
    std::size_t seen = 0, typical = 1;
    for (std::size_t c : counts) {
      seen += c;
      typical = c;
      if (2 * seen >= coarse.size()) break;
    }
    const double density = double(typical) * double(stride) / (1.2 * c0 * c0);  // points per mm² of surface
    // kCellPerKth k-th distances: few queries then need more than their 3x3x3 block.
    cell = kCellPerKth * std::sqrt(double(g.k) / (3.14159265358979 * density));
    cell = std::clamp(cell, diag * std::ldexp(1.0, -20), diag);
  }
  g.build(cloud, subset, cell, lo, hi);
  g.calibrate(cloud, subset, lo, hi);
  g.collapseCoincident();
}

GridNeighbours::~GridNeighbours() = default;

std::size_t GridNeighbours::size() const { return impl_->n; }
float GridNeighbours::cellSize() const { return impl_->cell; }
std::size_t GridNeighbours::widenedQueries() const { return impl_->widened.load(); }
std::size_t GridNeighbours::coincidentCopies() const { return impl_->aliasIds.size(); }

void GridNeighbours::run(Progress& progress, Callback callback, void* ctx, int threads, double begin, double end,
                         unsigned needs) const {
  const Impl& g = *impl_;
  if (g.n == 0) return;
  g.widened = 0;
  std::vector<Scratch> scratch(std::size_t(workerCount(threads)));
  std::vector<float> lastKth(scratch.size(), 0.75f * g.cell * g.cell);
  parallelFor(
      g.cix.size(), progress,
      [&](std::size_t c, int w) {
        Scratch& s = scratch[std::size_t(w)];
        float& guess = lastKth[std::size_t(w)];
        const std::int64_t ix = g.cix[c], iy = g.ciy[c], iz = g.ciz[c];
        g.gatherBlock(ix, iy, iz, 1, s.block);
        s.wideCell = -1;
        // A kept slot's answer serves its coincident copies too (collapseCoincident).
        auto emit = [&](std::uint32_t p, KnnAnswer a) {
          callback(ctx, a, w);
          if (g.aliasStart.empty()) return;
          for (std::uint32_t i = g.aliasStart[p]; i < g.aliasStart[p + 1]; ++i) {
            a.point = std::size_t(g.aliasIds[i]);
            callback(ctx, a, w);
          }
        };
        for (std::uint32_t p = g.cellStart[c]; p < g.cellStart[c + 1]; ++p) {
          const float q[3] = {g.sx[p], g.sy[p], g.sz[p]};
          const float kth = g.selectK(q, s.block, s, guess, true);
          if (std::isfinite(kth)) guess = std::max(kth * 1.06f, 1e-12f);
          if (kth <= g.blockBound(q, ix, iy, iz, 1)) {
            emit(p, g.answer(std::size_t(g.sidx[p]), q, s.block, s, needs));
            continue;
          }
          // The k-th neighbour may lie outside the block: the cell's 5x5x5
          // block (gathered once for all such queries of the cell), else the
          // far-outlier search.
          g.widened.fetch_add(1, std::memory_order_relaxed);
          if (s.wideCell != long(c)) {
            g.gatherBlock(ix, iy, iz, 2, s.wide);
            s.wideCell = long(c);
          }
          const float wideKth = g.selectK(q, s.wide, s, kth, false);
          if (wideKth <= g.blockBound(q, ix, iy, iz, 2)) {
            emit(p, g.answer(std::size_t(g.sidx[p]), q, s.wide, s, needs));
            continue;
          }
          s.wideCell = -1;  // farQuery reuses `wide`
          g.farQuery(q, s, std::min(kth, wideKth));
          emit(p, g.answer(std::size_t(g.sidx[p]), q, s.wide, s, needs));
        }
      },
      threads, begin, end);
}

}  // namespace wb
