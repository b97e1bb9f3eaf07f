#include "algorithms/features/normals_stage.h"

#include <pcl/features/normal_3d.h>
#include <pcl/features/normal_3d_omp.h>
#include <pcl/kdtree/kdtree_flann.h>
#include <pcl/search/kdtree.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <atomic>
#include <cmath>

#ifdef __SSE2__
#include <emmintrin.h>
#endif

#include "algorithms/features/grid_neighbours.h"
#include "algorithms/filters/parallel_for.h"
#include "algorithms/filters/stage_support.h"

namespace wb {

const StageDecl& NormalsStage::decl() const {
  static const StageDecl d{
      "normals",
      QT_TRANSLATE_NOOP("wb::Params", "Normals"),
      QT_TRANSLATE_NOOP("wb::Params", "Estimates a surface normal at every point, oriented towards the viewpoint."),
      {
          Param::integer("k")
              .label(QT_TRANSLATE_NOOP("wb::Params", "Neighbours"))
              .range(3, 1000)
              .byDefault(30)
              .help(QT_TRANSLATE_NOOP("wb::Params",
                                      "How many nearest neighbours each normal is fitted to (when radius is 0).")),
          Param::real("radius_mm")
              .label(QT_TRANSLATE_NOOP("wb::Params", "Radius"))
              .unit("mm")
              .range(0, 1000)
              .step(0.1)
              .byDefault(0.0)
              .help(QT_TRANSLATE_NOOP("wb::Params",
                                      "When above 0, fit each normal to every neighbour within this distance.")),
          Param::vector3("viewpoint")
              .label(QT_TRANSLATE_NOOP("wb::Params", "Viewpoint"))
              .unit("mm")
              .range(-1e6, 1e6)
              .step(1)
              .byDefault({0.0, 0.0, 0.0})
              .help(QT_TRANSLATE_NOOP("wb::Params",
                                      "Normals are flipped to face this point (the camera; the origin of a scan).")),
          Param::choice("method", {"fast", "pcl"})
              .label(QT_TRANSLATE_NOOP("wb::Params", "Method"))
              .byDefault("fast")
              .help(QT_TRANSLATE_NOOP(
                  "wb::Params",
                  "fast: our parallel loop, cancellable; pcl: pcl::NormalEstimationOMP (for comparison).")),
      }};
  return d;
}

namespace {
// A double smallest root (a line-like or round neighbourhood): any vector of
// its plane is an answer; Eigen's solver picks one. Rare: kept out of line.
__attribute__((noinline)) bool doubleRootEigenpair(const Eigen::Matrix3d& A, double& value, Eigen::Vector3d& vector) {
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es;
  es.computeDirect(A);
  value = es.eigenvalues()(0);
  vector = es.eigenvectors().col(0);
  return vector.allFinite();
}
}  // namespace

bool smallestEigenpair(const Eigen::Matrix3d& A, double& value, Eigen::Vector3d& vector) {
  // Scalars, not Eigen expressions: a matrix just written entry by entry
  // and read back in packets stalls on store forwarding.
  const double scale = std::max({std::abs(A(0, 0)), std::abs(A(0, 1)), std::abs(A(0, 2)), std::abs(A(1, 1)),
                                 std::abs(A(1, 2)), std::abs(A(2, 2))});
  if (!(scale > 0) || !std::isfinite(scale)) return false;  // zero (all neighbours alike) or not finite
  const double inv = 1 / scale;                             // one division, not six
  const double a00 = A(0, 0) * inv, a01 = A(0, 1) * inv, a02 = A(0, 2) * inv;
  const double a11 = A(1, 1) * inv, a12 = A(1, 2) * inv, a22 = A(2, 2) * inv;
  // The characteristic polynomial l^3 - c2 l^2 + c1 l - c0. Left of its
  // smallest root it increases and is concave, so Newton's iterates from 0
  // (the matrix is positive semi-definite) approach that root from the left
  // without passing it (after one step back when rounding put it below 0).
  const double c2 = a00 + a11 + a22;
  const double c1 = a00 * a11 - a01 * a01 + a00 * a22 - a02 * a02 + a11 * a22 - a12 * a12;
  const double c0 = a00 * (a11 * a22 - a12 * a12) - a01 * (a01 * a22 - a12 * a02) + a02 * (a01 * a12 - a11 * a02);
  // c1 >= l1 l2 >= l1 c2 / 3: two roots at 0 (a line), where Newton creeps.
  if (!(c1 > 1e-14 * c2 * c2)) return doubleRootEigenpair(A, value, vector);
  double l = 0;
  bool converged = false;
  for (int it = 0; it < 100 && !converged; ++it) {
    const double q = ((l - c2) * l + c1) * l - c0;
    const double dq = (3 * l - 2 * c2) * l + c1;
    if (!(dq > 0)) break;
    const double step = q / dq;
    l -= step;
    // Quadratic convergence: the error left is about step^2 / (the gap to the
    // next root), far below 1e-16 of l even for two nearly equal roots.
    converged = std::abs(step) <= 1e-10 * l || std::abs(step) <= 1e-15;
  }
  // The eigenvector: the longest cross product of two rows of M - l I, as
  // pcl::eigen33 takes it (rows (b00 a01 a02), (a01 b11 a12), (a02 a12 b22)).
  const double b00 = a00 - l, b11 = a11 - l, b22 = a22 - l;
  const double c[3][3] = {{a01 * a12 - a02 * b11, a02 * a01 - b00 * a12, b00 * b11 - a01 * a01},
                          {a01 * b22 - a02 * a12, a02 * a02 - b00 * b22, b00 * a12 - a01 * a02},
                          {b11 * b22 - a12 * a12, a12 * a02 - a01 * b22, a01 * a12 - b11 * a02}};
  double length2[3];
  for (int i = 0; i < 3; ++i) length2[i] = c[i][0] * c[i][0] + c[i][1] * c[i][1] + c[i][2] * c[i][2];
  int best = 0;
  for (int i = 1; i < 3; ++i) best = length2[i] > length2[best] ? i : best;
  if (!converged || !(length2[best] > 1e-20) || !std::isfinite(l)) return doubleRootEigenpair(A, value, vector);
  value = l * scale;
  const double norm = 1 / std::sqrt(length2[best]);
  vector = Eigen::Vector3d(c[best][0] * norm, c[best][1] * norm, c[best][2] * norm);
  return true;
}

NormalsResult estimateNormals(const InputPoints& input, const NormalsOptions& opt, Progress& progress) {
  using namespace stage_support;
  const Cloud& cloud = input.cloud();
  const std::size_t n = input.size();
  NormalsResult res;
  res.normals.assign(n, Eigen::Vector3f::Zero());
  res.curvature.assign(n, 0.0f);
  if (n == 0) return res;
  const auto& pts = *cloud.points;
  const Eigen::Vector3f vp = opt.viewpoint;

  if (opt.use_pcl) {
    progress.checkCancelled();
    pcl::NormalEstimationOMP<pcl::PointXYZ, pcl::Normal> ne(opt.threads > 0 ? unsigned(opt.threads) : 0u);
    ne.setInputCloud(cloud.points);
    if (auto idx = borrowIndices(input)) ne.setIndices(idx);
    ne.setSearchMethod(pcl::search::KdTree<pcl::PointXYZ>::Ptr(new pcl::search::KdTree<pcl::PointXYZ>(false)));
    if (opt.radius_mm > 0)
      ne.setRadiusSearch(opt.radius_mm);
    else
      ne.setKSearch(opt.k);
    ne.setViewPoint(vp.x(), vp.y(), vp.z());
    pcl::PointCloud<pcl::Normal> out;
    ne.compute(out);
    for (std::size_t j = 0; j < n && j < out.size(); ++j) {
      const auto& q = out[j];
      if (std::isfinite(q.normal_x) && std::isfinite(q.normal_y) && std::isfinite(q.normal_z)) {
        res.normals[j] = Eigen::Vector3f(q.normal_x, q.normal_y, q.normal_z);
        res.curvature[j] = std::isfinite(q.curvature) ? q.curvature : 0.0f;
      } else {
        ++res.invalid;
      }
    }
    progress.checkCancelled();
    return res;
  }

  // Same maths as NormalEstimationOMP (the covariance of the neighbours, its
  // smallest eigenvector as pcl::solvePlaneParameters takes it, flipped
  // towards the viewpoint), but cancellable, in double, without PCL's output
  // cloud, and with the k nearest from the grid (grid_neighbours.h) instead
  // of one kd-tree query per point. A radius neighbourhood still asks the
  // kd-tree.
  std::atomic<std::size_t> invalid{0};
  // p: the point's coordinates.
  auto finish = [&](std::size_t j, const Eigen::Vector3f& p, const Eigen::Matrix3d& cov, int found) {
    double lambda = 0;
    Eigen::Vector3d normal;
    if (found < 3 || !smallestEigenpair(cov, lambda, normal)) {
      invalid.fetch_add(1, std::memory_order_relaxed);
      return;
    }
    Eigen::Vector3f nrm = normal.cast<float>();
    if (nrm.dot(vp - p) < 0) nrm = -nrm;
    res.normals[j] = nrm;
    const double trace = cov(0, 0) + cov(1, 1) + cov(2, 2);  // PCL's curvature: lambda0 / (lambda0 + lambda1 + lambda2)
    res.curvature[j] = trace != 0 ? float(std::abs(lambda / trace)) : 0.0f;
  };
  if (opt.radius_mm <= 0) {
    const GridNeighbours grid(pts, input.indices(), opt.k);
    progress.setProgress(0.05);
    const std::size_t k = std::size_t(std::min<std::size_t>(std::size_t(opt.k), n));
    if (opt.neighbours_out) opt.neighbours_out->assign(n * k, 0);
    grid.forEachPoint(
        progress,
        [&](const KnnAnswer& a, int) {
          if (opt.neighbours_out)
            for (int q = 0; q < a.found; ++q) (*opt.neighbours_out)[a.point * k + std::size_t(q)] = a.neighbour(q);
          // Centred on the query point (no cancellation on scans far from the
          // origin): the neighbours lie within a millimetre or so, where float
          // sums of 30 products lose nothing that moves a normal by 1e-4 deg
          // (PCL sums in float too). Four at a time; the answer is padded
          // with the query itself, which adds nothing.
          const pcl::PointXYZ p(a.qx, a.qy, a.qz);
          double m[9];  // sums of dx, dy, dz, dx dx, dx dy, dx dz, dy dy, dy dz, dz dz
#ifdef __SSE2__
          // Named accumulators, not an array: they stay in registers.
          const __m128 px = _mm_set1_ps(p.x), py = _mm_set1_ps(p.y), pz = _mm_set1_ps(p.z);
          __m128 sx = _mm_setzero_ps(), sy = sx, sz = sx, sxx = sx, sxy = sx, sxz = sx, syy = sx, syz = sx, szz = sx;
          for (int q = 0; q < a.found; q += 4) {
            const __m128 dx = _mm_sub_ps(_mm_loadu_ps(a.x_ + q), px);
            const __m128 dy = _mm_sub_ps(_mm_loadu_ps(a.y_ + q), py);
            const __m128 dz = _mm_sub_ps(_mm_loadu_ps(a.z_ + q), pz);
            sx = _mm_add_ps(sx, dx), sy = _mm_add_ps(sy, dy), sz = _mm_add_ps(sz, dz);
            sxx = _mm_add_ps(sxx, _mm_mul_ps(dx, dx)), sxy = _mm_add_ps(sxy, _mm_mul_ps(dx, dy));
            sxz = _mm_add_ps(sxz, _mm_mul_ps(dx, dz)), syy = _mm_add_ps(syy, _mm_mul_ps(dy, dy));
            syz = _mm_add_ps(syz, _mm_mul_ps(dy, dz)), szz = _mm_add_ps(szz, _mm_mul_ps(dz, dz));
          }
          const __m128 sums[9] = {sx, sy, sz, sxx, sxy, sxz, syy, syz, szz};
          for (int i = 0; i < 9; ++i) {
            alignas(16) float lanes[4];
            _mm_store_ps(lanes, sums[i]);
            m[i] = (double(lanes[0]) + double(lanes[1])) + (double(lanes[2]) + double(lanes[3]));
          }
#else
          for (double& v : m) v = 0;
          for (int q = 0; q < a.found; ++q) {
            const float dx = a.x(q) - p.x, dy = a.y(q) - p.y, dz = a.z(q) - p.z;
            m[0] += dx, m[1] += dy, m[2] += dz, m[3] += dx * dx, m[4] += dx * dy, m[5] += dx * dz;
            m[6] += dy * dy, m[7] += dy * dz, m[8] += dz * dz;
          }
#endif
          // The covariance entry by entry (Eigen's packet loads of a matrix
          // just stored element-wise stall on store forwarding).
          const double inv = 1.0 / a.found, mx = m[0] * inv, my = m[1] * inv, mz = m[2] * inv;
          Eigen::Matrix3d cov;
          cov(0, 0) = m[3] * inv - mx * mx, cov(0, 1) = m[4] * inv - mx * my, cov(0, 2) = m[5] * inv - mx * mz;
          cov(1, 1) = m[6] * inv - my * my, cov(1, 2) = m[7] * inv - my * mz, cov(2, 2) = m[8] * inv - mz * mz;
          cov(1, 0) = cov(0, 1), cov(2, 0) = cov(0, 2), cov(2, 1) = cov(1, 2);
          finish(a.point, p.getVector3fMap(), cov, a.found);
        },
        opt.threads, 0.05, 1.0, opt.neighbours_out ? kKnnAll : kKnnCoordinates);
  } else {
    pcl::KdTreeFLANN<pcl::PointXYZ> tree(false);
    tree.setInputCloud(cloud.points, borrowIndices(input));
    progress.setProgress(0.05);
    const int workers = workerCount(opt.threads);
    std::vector<Indices> nn_idx(workers);
    std::vector<std::vector<float>> nn_d2(workers);
    parallelFor(
        n, progress,
        [&](std::size_t j, int w) {
          const int found = tree.radiusSearch(pts[input[j]], opt.radius_mm, nn_idx[w], nn_d2[w]);
          Eigen::Vector4f centroid;
          Eigen::Matrix3f cov;
          if (found < 3 || pcl::computeMeanAndCovarianceMatrix(pts, nn_idx[w], cov, centroid) == 0) {
            invalid.fetch_add(1, std::memory_order_relaxed);
            return;
          }
          finish(j, pts[input[j]].getVector3fMap(), cov.cast<double>(), found);
        },
        opt.threads, 0.05, 1.0);
  }
  res.invalid = invalid.load();
  return res;
}

StageResult NormalsStage::run(const InputPoints& input, const nlohmann::json& params, Progress& progress) const {
  using namespace stage_support;
  const Cloud& cloud = input.cloud();
  NormalsOptions opt;
  opt.k = params["k"].get<int>();
  opt.radius_mm = params["radius_mm"].get<double>();
  opt.viewpoint = vec3(params["viewpoint"]).cast<float>();
  opt.use_pcl = params["method"] == "pcl";
  requirePoints(input, "normals", 3);
  if (opt.radius_mm == 0 && input.size() < std::size_t(opt.k))
    throwInput(cloud.source, "normals: k = " + std::to_string(opt.k) + " needs at least " + std::to_string(opt.k) +
                                 " points, the input has " + std::to_string(input.size()));
  NormalsResult nr = estimateNormals(input, opt, progress);
  StageResult r;
  r.produced = input.indices() ? cloud.subset(*input.indices()) : std::make_shared<Cloud>(cloud);
  r.produced->normals = std::move(nr.normals);
  r.scalar = std::move(nr.curvature);
  r.scalar_name = "curvature";
  r.diagnostics = {{"invalid", nr.invalid}, {"method", opt.use_pcl ? "pcl" : "fast"}};
  return r;
}

}  // namespace wb
