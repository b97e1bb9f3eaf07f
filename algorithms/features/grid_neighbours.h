#pragma once
// Exact k nearest neighbours of every point of a scan, for the stages that
// ask it of each point (statistical and radius outlier removal, normals).
//
// Why not a kd-tree: PCL answers one kd-tree query per point, about 9 µs at
// k = 50 here, so statistical outlier removal on a 2.6 M-point scan takes
// 24 s. Here the points are binned in a uniform grid whose cells are about
// 1.8 k-th neighbour distances, and the queries go cell by cell: the
// candidates of a cell's 3x3x3 block are gathered once (found by column) and
// shared by all of the cell's points. Each query computes only the cells
// whose bounding box lies within its threshold (the previous query's k-th
// distance, a little more), eight distances at a time where the machine has
// AVX2 (chosen at run time; the build stays plain x86-64), and narrows the
// threshold until exactly k remain, without sorting. The answer is exact: a
// query whose k-th neighbour could lie outside the block (edges, sparse
// regions) widens its block, and a far outlier walks a kd-tree of the grid's
// cells (true boxes, best first; FLANN's tree over the cells' centres took
// 1.7-1.9x as long). Coincident points beyond k copies of one position are
// answered with a kept copy's answer, so duplicates cost no more than
// distinct points (m copies in one cell would cost m² distances). tests/unit/stages compares with pcl::KdTreeFLANN;
// tests/bench/bench_stages measures the stages against PCL's.
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <cstdint>
#include <memory>
#include <type_traits>
#include <vector>

#include "algorithms/core/cloud.h"
#include "algorithms/core/progress.h"

namespace wb {

// What a visitor reads of an answer; the distances are always there, the
// rest is copied out only when asked for (SOR needs no coordinates).
enum KnnNeeds : unsigned {
  kKnnDistances = 0,
  kKnnCoordinates = 1,
  kKnnIds = 2,
  kKnnAll = kKnnCoordinates | kKnnIds,
};

// One query's answer, valid during the visitor's call: neighbour q in
// [0, found) in no particular order.
struct KnnAnswer {
  std::size_t point = 0;  // the query: its position in the input (0 .. size() - 1)
  int found = 0;          // min(k, size()); the query itself is among them (distance 0), as with PCL
  // The query's coordinates: read them here, not from the cloud (the queries
  // come in cell order, and the cloud's point would miss the cache).
  float qx = 0, qy = 0, qz = 0;

  float d2(int q) const { return d2_[q]; }       // squared distance
  int neighbour(int q) const { return id_[q]; }  // its position in the input (kKnnIds)
  float x(int q) const { return x_[q]; }         // its coordinates (kKnnCoordinates)
  float y(int q) const { return y_[q]; }
  float z(int q) const { return z_[q]; }

  // Contiguous arrays of `found` entries, padded up to a multiple of 8 with
  // entries that add nothing to a sum (squared distance 0, the query's own
  // coordinates), so that SIMD loops over them need no tail. Coordinates and
  // ids are null unless asked for.
  const float* d2_ = nullptr;
  const float *x_ = nullptr, *y_ = nullptr, *z_ = nullptr;
  const int* id_ = nullptr;
};

class GridNeighbours {
 public:
  // Indexes the listed points of `cloud` (all when `subset` is null) for
  // queries of the `k` nearest. The cloud must outlive this object.
  GridNeighbours(const pcl::PointCloud<pcl::PointXYZ>& cloud, const Indices* subset, int k);
  ~GridNeighbours();

  std::size_t size() const;
  float cellSize() const;
  // Queries that needed more than their cell's 3x3x3 block (after a run).
  std::size_t widenedQueries() const;
  // Coincident copies beyond k of one position, answered with a kept copy's answer.
  std::size_t coincidentCopies() const;

  // Calls visit(const KnnAnswer&, int worker) once for every input point, on
  // up to `threads` OpenMP workers (0 = all; worker in [0, that count)).
  // visit must not throw. Cancellable: throws Cancelled after the loop.
  // Progress covers [begin, end] of the caller's stage; `needs` (KnnNeeds)
  // says what the answers must hold besides the distances.
  template <class Visit>
  void forEachPoint(Progress& progress, Visit&& visit, int threads = 0, double begin = 0, double end = 1,
                    unsigned needs = kKnnAll) const {
    using V = std::remove_reference_t<Visit>;
    run(
        progress, [](void* ctx, const KnnAnswer& a, int w) { (*static_cast<V*>(ctx))(a, w); },
        const_cast<void*>(static_cast<const void*>(&visit)), threads, begin, end, needs);
  }

 private:
  using Callback = void (*)(void* ctx, const KnnAnswer& answer, int worker);
  void run(Progress& progress, Callback callback, void* ctx, int threads, double begin, double end,
           unsigned needs) const;

  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace wb
