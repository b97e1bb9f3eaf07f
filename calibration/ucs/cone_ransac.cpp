// The RANSAC start of the cone fit: hypotheses from three points with their
// PCA normals, scored (MSAC) on a fixed random subset with a normal check.
// PCL's kd-tree is used for the neighbourhoods only; the model maths is ours.
#include <pcl/kdtree/kdtree_flann.h>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "algorithms/core/math_constants.h"
#include "algorithms/geometry/ransac.h"
#include "calibration/ucs/cone_fit.h"

namespace wb::ucs {

namespace {

double toRad(double deg) { return deg * kPi / 180.0; }

// Our own uniform index (geometry::drawIndex) so that a seed means the same
// samples with any standard library (std::uniform_int_distribution is
// implementation-defined).
using geometry::drawIndex;

struct OrientedSample {
  Points3d p;  // relative to `origin`
  std::vector<Eigen::Vector3d> n;
};

// A random subset of the points with PCA normals from their k nearest
// neighbours among all points. Coordinates relative to the centroid so that
// the float kd-tree keeps its precision far from the scan's origin.
OrientedSample orientedSample(const Points3d& points, const Eigen::Vector3d& origin, const ConeFitOptions& o,
                              std::mt19937_64& rng) {
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
  cloud->reserve(points.size());
  for (const auto& p : points) {
    const Eigen::Vector3d q = p - origin;
    cloud->emplace_back(float(q.x()), float(q.y()), float(q.z()));
  }
  pcl::KdTreeFLANN<pcl::PointXYZ> tree(false);
  tree.setInputCloud(cloud);

  std::vector<std::size_t> pick;
  const std::size_t m = std::min<std::size_t>(points.size(), std::size_t(std::max(o.ransac_sample_points, 3)));
  if (m == points.size()) {
    pick.resize(m);
    for (std::size_t i = 0; i < m; ++i) pick[i] = i;
  } else {
    // Partial Fisher-Yates with our own index draw.
    std::vector<std::size_t> all(points.size());
    for (std::size_t i = 0; i < all.size(); ++i) all[i] = i;
    for (std::size_t i = 0; i < m; ++i) std::swap(all[i], all[i + drawIndex(rng, all.size() - i)]);
    pick.assign(all.begin(), all.begin() + m);
  }

  OrientedSample s;
  const int k = std::max(5, o.normal_neighbours);
  std::vector<int> nn;
  std::vector<float> d2;
  for (std::size_t i : pick) {
    if (tree.nearestKSearch((*cloud)[i], k, nn, d2) < 5) continue;
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (int j : nn) mean += points[j] - origin;
    mean /= double(nn.size());
    Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
    for (int j : nn) {
      const Eigen::Vector3d q = points[j] - origin - mean;
      cov += q * q.transpose();
    }
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(cov);
    s.p.push_back(points[i] - origin);
    s.n.push_back(es.eigenvectors().col(0));
  }
  return s;
}

// Leaves out the sample points of the dominant plane (a block's flat top
// face): a wide, flat cone fits a plane within the band, and the top face
// often has more points than the cone. Planes are hypothesised from single
// oriented points, the best refined by least squares on its inliers; only a
// plane holding over 15 % of the sample is removed, by distance alone (noisy
// normals must not leave half of it behind). Returns the plane's normal, or
// nullopt when there is no such plane.
std::optional<Eigen::Vector3d> removeDominantPlane(OrientedSample& s, double tau, const Eigen::Vector3d& hint,
                                                   double hint_cos, std::mt19937_64& rng) {
  const std::size_t m = s.p.size();
  if (m < 10) return std::nullopt;
  const double cos_tol = std::cos(toRad(20));
  // Planes from single oriented points, the one holding the most sample
  // points (by distance and normal) wins; 60 hypotheses, no early stop.
  struct OrientedPlane {
    Eigen::Vector3d p, n;
  };
  geometry::RansacOptions ro;
  ro.maxIterations = 60;
  ro.confidence = 0;
  ro.sampleSize = 1;
  const auto search = geometry::Ransac<OrientedPlane>(ro).search(
      rng, m,
      [&](std::mt19937_64& r, auto&& emit) {
        const std::size_t k = drawIndex(r, m);
        if (hint.squaredNorm() > 0 && std::abs(s.n[k].dot(hint)) < hint_cos) return;
        emit(OrientedPlane{s.p[k], s.n[k]});
      },
      [&](const OrientedPlane& pl, double) {
        std::size_t count = 0;
        for (std::size_t i = 0; i < m; ++i)
          if (std::abs(pl.n.dot(s.p[i] - pl.p)) < tau && std::abs(pl.n.dot(s.n[i])) > cos_tol) ++count;
        return geometry::RansacScore{double(count), count};
      });
  const std::size_t best_count = search.empty() ? 0 : search.best[0].score.inliers;
  Eigen::Vector3d best_p = search.empty() ? Eigen::Vector3d::Zero() : search.best[0].model.p;
  Eigen::Vector3d best_n = search.empty() ? Eigen::Vector3d::UnitZ() : search.best[0].model.n;
  if (best_count < m * 15 / 100) return std::nullopt;
  // Least-squares plane through the inliers by distance, twice.
  for (int refine = 0; refine < 2; ++refine) {
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    std::size_t n_in = 0;
    for (std::size_t i = 0; i < m; ++i)
      if (std::abs(best_n.dot(s.p[i] - best_p)) < tau) {
        mean += s.p[i];
        ++n_in;
      }
    if (n_in < 3) return std::nullopt;
    mean /= double(n_in);
    Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
    for (std::size_t i = 0; i < m; ++i)
      if (std::abs(best_n.dot(s.p[i] - best_p)) < tau) cov += (s.p[i] - mean) * (s.p[i] - mean).transpose();
    best_p = mean;
    best_n = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(cov).eigenvectors().col(0);
  }
  OrientedSample kept;
  for (std::size_t i = 0; i < m; ++i)
    if (std::abs(best_n.dot(s.p[i] - best_p)) >= tau) {
      kept.p.push_back(s.p[i]);
      kept.n.push_back(s.n[i]);
    }
  if (kept.p.size() < 3) return std::nullopt;
  s = std::move(kept);
  return best_n;
}

}  // namespace

std::optional<Cone> ransacCone(const Points3d& points, const ConeFitOptions& o, std::size_t* inliers_out,
                               int* iterations_out) {
  if (points.size() < 3) return std::nullopt;
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  for (const auto& p : points) origin += p;
  origin /= double(points.size());
  std::mt19937_64 rng(o.seed * 0x9E3779B97F4A7C15ull + 0xC0DE);
  OrientedSample s = orientedSample(points, origin, o, rng);
  // A block is a cylinder whose top face is cut by the cone: without the top
  // face, and without the side wall (normals across the top face's, seen
  // when the camera looks at an angle), what remains is mostly the cone.
  // Its axis is the top face's normal (machined), within a tolerance. With
  // an axis hint, the top face is the dominant plane normal to it (a strip
  // of the side wall facing the camera can hold more points than the top).
  const bool hinted = o.axis_hint.squaredNorm() > 0;
  const Eigen::Vector3d hint = hinted ? Eigen::Vector3d(o.axis_hint.normalized()) : Eigen::Vector3d::Zero();
  const double hint_cos = std::cos(toRad(o.axis_hint_tolerance_deg));
  std::optional<Eigen::Vector3d> top = removeDominantPlane(s, o.ransac_distance_mm, hint, hint_cos, rng);
  // Without a hint the plane may be a tangent strip of the cone itself (a
  // small cone near its apex): then it is only left out, not trusted as the
  // top face's normal.
  if (!hinted) top.reset();
  const double cos_axis = std::cos(toRad(15));
  if (top) {
    OrientedSample kept;
    for (std::size_t i = 0; i < s.p.size(); ++i)
      if (std::abs(s.n[i].dot(*top)) > std::sin(toRad(10))) {
        kept.p.push_back(s.p[i]);
        kept.n.push_back(s.n[i]);
      }
    if (kept.p.size() >= 3) s = std::move(kept);
  }
  const std::size_t m = s.p.size();
  if (m < 3) return std::nullopt;

  double extent = 0;
  for (const auto& p : s.p) extent = std::max(extent, p.norm());
  const double tau = o.ransac_distance_mm, tau2 = tau * tau;
  const double cos_normal = std::cos(toRad(o.normal_tolerance_deg));
  const bool fixed = o.fixed_half_angle_deg > 0;
  const double min_sep2 = std::pow(0.1 * extent, 2);

  // MSAC on the sample: a truncated quadratic cost, a point counting only
  // when its normal agrees with the cone's; a hypothesis' sum stops as soon
  // as it cannot beat the best. Adaptive stop at 99.9 % confidence of an
  // all-inlier triple, never before 200 hypotheses.
  geometry::RansacOptions ro;
  ro.maxIterations = std::max(1, o.ransac_iterations);
  ro.minIterations = 200;
  ro.confidence = 0.999;
  ro.minGoodProbability = 1e-9;
  ro.sampleSize = 3;
  const auto search = geometry::Ransac<Cone>(ro).search(
      rng, m,
      [&](std::mt19937_64& r, auto&& emit) {
        std::uint32_t idx[3];
        geometry::drawSample(r, m, 3, idx);
        const Eigen::Vector3d p3[3] = {s.p[idx[0]], s.p[idx[1]], s.p[idx[2]]};
        if ((p3[0] - p3[1]).squaredNorm() < min_sep2 || (p3[1] - p3[2]).squaredNorm() < min_sep2 ||
            (p3[2] - p3[0]).squaredNorm() < min_sep2)
          return;
        const Eigen::Vector3d n3[3] = {s.n[idx[0]], s.n[idx[1]], s.n[idx[2]]};
        Cone c;
        if (!coneFromOrientedTriple(p3, n3, c)) return;
        if (fixed) {
          if (std::abs(c.half_angle_deg - o.fixed_half_angle_deg) > 10) return;
          c.half_angle_deg = o.fixed_half_angle_deg;
        }
        if (c.half_angle_deg < o.min_half_angle_deg || c.half_angle_deg > o.max_half_angle_deg) return;
        if (top && std::abs(c.axis.dot(*top)) < cos_axis) return;
        if (hinted && std::abs(c.axis.dot(hint)) < hint_cos) return;
        // A block's apex lies among its points (the sample is centred on their
        // centroid); a flat patch or a cylinder (a block's side, seen from an
        // angle) puts it far away.
        if (c.apex.norm() > extent) return;
        emit(c);
      },
      [&](const Cone& c, double bound) {
        const double best_cost = -bound;
        const double t = toRad(c.half_angle_deg), ct = std::cos(t), st = std::sin(t);
        double cost = 0;
        std::size_t count = 0;
        for (std::size_t i = 0; i < m && cost < best_cost; ++i) {
          const Eigen::Vector3d w = s.p[i] - c.apex;
          const double h = w.dot(c.axis);
          const Eigen::Vector3d radial = w - h * c.axis;
          const double rho = radial.norm();
          const double d = rho * ct - h * st;
          const double slant = h * ct + rho * st;
          bool in = slant > 0 && d * d < tau2 && rho > 1e-9;
          if (in) {
            const Eigen::Vector3d nc = ct * radial / rho - st * c.axis;
            in = std::abs(nc.dot(s.n[i])) >= cos_normal;
          }
          if (in) {
            cost += d * d;
            ++count;
          } else {
            cost += tau2;
          }
        }
        return geometry::RansacScore{-cost, count};
      });
  if (iterations_out) *iterations_out = search.iterations;
  if (search.empty() || search.best[0].score.inliers < 3 || !std::isfinite(search.best[0].score.value))
    return std::nullopt;
  Cone best = search.best[0].model;
  best.apex += origin;
  if (inliers_out) {
    std::size_t count = 0;
    for (const auto& p : points)
      if (std::abs(coneCoordinates(best, p).distance_mm) < tau) ++count;
    *inliers_out = count;
  }
  return best;
}

}  // namespace wb::ucs
