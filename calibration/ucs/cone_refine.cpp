// The Ceres refinement of the cone fit: apex (R^3), axis (unit sphere),
// half-angle; residual = exact orthogonal distance to the surface in the
// half-plane through the axis, rho cos(theta) - h sin(theta). Robust (Huber)
// at a multiple of the noise; repeated with a reselected band and trimmed tip
// and rim until the selection stops changing.
#include <ceres/ceres.h>
#include <ceres/sphere_manifold.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>

#include "algorithms/core/error.h"
#include "algorithms/core/math_constants.h"
#include "algorithms/core/robust_stats.h"
#include "calibration/handeye/handeye_ceres.h"  // silenceSolverLog
#include "calibration/ucs/cone_fit.h"

namespace wb::ucs {

namespace {

double toRad(double deg) { return deg * kPi / 180.0; }
double toDeg(double rad) { return rad * 180.0 / kPi; }

// r = rho cos(t) - h sin(t), w = p - apex, h = w.u, rho = |w - h u|; the
// derivatives by hand (the axis' ambient gradient; the sphere manifold
// projects it onto the tangent plane).
class ConeResidual final : public ceres::SizedCostFunction<1, 3, 3, 1> {
 public:
  explicit ConeResidual(const Eigen::Vector3d& p) : p_(p) {}
  bool Evaluate(double const* const* x, double* residual, double** jacobians) const override {
    const Eigen::Map<const Eigen::Vector3d> apex(x[0]), axis(x[1]);
    // Every residual is evaluated at the same angle: sin and cos once.
    thread_local double last_t = std::numeric_limits<double>::quiet_NaN(), last_c = 1, last_s = 0;
    const double t = x[2][0];
    if (t != last_t) {
      last_t = t;
      last_c = std::cos(t);
      last_s = std::sin(t);
    }
    const double ct = last_c, st = last_s;
    const Eigen::Vector3d w = p_ - apex;
    const double h = w.dot(axis);
    // The tiny offset keeps the derivative finite for a point on the axis
    // (trimmed away anyway): 1e-12 mm^2 is far below any scanner's noise.
    const double rho = std::sqrt(std::max(0.0, w.squaredNorm() - h * h) + 1e-12);
    residual[0] = rho * ct - h * st;
    if (jacobians) {
      const Eigen::Vector3d radial = (w - h * axis) / rho;  // d rho / d p
      if (jacobians[0]) {
        Eigen::Map<Eigen::RowVector3d> d_apex(jacobians[0]);
        d_apex = (-ct * radial + st * axis).transpose();
      }
      if (jacobians[1]) {
        Eigen::Map<Eigen::RowVector3d> d_axis(jacobians[1]);
        d_axis = (-ct * h / rho - st) * w.transpose();
      }
      if (jacobians[2]) jacobians[2][0] = -rho * st - h * ct;
    }
    return true;
  }

 private:
  Eigen::Vector3d p_;
};

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  const std::size_t k = std::min(v.size() - 1, static_cast<std::size_t>(q * double(v.size() - 1)));
  std::nth_element(v.begin(), v.begin() + k, v.end());
  return v[k];
}

// 1.4826 x median absolute deviation about zero: the residuals of a good
// fit are centred on zero, and outliers do not move the median.
double robustSigma(const std::vector<double>& d) {
  std::vector<double> a(d.size());
  for (std::size_t i = 0; i < d.size(); ++i) a[i] = std::abs(d[i]);
  return 1.4826 * upperMedian(std::move(a));
}

}  // namespace

namespace {

struct Solved {
  int iterations = 0;
};

// One Ceres solve of the cone on the listed points, about their centroid
// (for conditioning). With `fit` set, also the covariance of the solution.
Solved solveCone(const Points3d& points, const std::vector<int>& use, double loss_scale_mm, bool fixed,
                 const ConeFitOptions& o, Cone& c, ConeFit* fit) {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  for (int i : use) origin += points[std::size_t(i)];
  origin /= double(use.size());
  double apex[3], axis[3], angle = toRad(c.half_angle_deg);
  for (int k = 0; k < 3; ++k) {
    apex[k] = c.apex(k) - origin(k);
    axis[k] = c.axis(k);
  }
  ceres::Problem::Options po;
  po.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  ceres::Problem problem(po);
  ceres::HuberLoss loss(std::max(loss_scale_mm, 1e-4));
  for (int i : use)
    problem.AddResidualBlock(new ConeResidual(points[std::size_t(i)] - origin), &loss, apex, axis, &angle);
  problem.SetManifold(axis, new ceres::SphereManifold<3>());
  if (fixed) {
    problem.SetParameterBlockConstant(&angle);
  } else {
    problem.SetParameterLowerBound(&angle, 0, toRad(o.min_half_angle_deg));
    problem.SetParameterUpperBound(&angle, 0, toRad(o.max_half_angle_deg));
  }
  ceres::Solver::Options so;
  so.linear_solver_type = ceres::DENSE_QR;
  so.max_num_iterations = 100;
  so.function_tolerance = 1e-14;
  so.gradient_tolerance = 1e-14;
  so.parameter_tolerance = 1e-12;
  so.num_threads = 1;
  so.logging_type = ceres::SILENT;
  so.minimizer_progress_to_stdout = false;
  calib::silenceSolverLog();
  ceres::Solver::Summary summary;
  ceres::Solve(so, &problem, &summary);
  c.apex = Eigen::Vector3d(apex[0], apex[1], apex[2]) + origin;
  c.axis = Eigen::Vector3d(axis[0], axis[1], axis[2]).normalized();
  c.half_angle_deg = toDeg(angle);
  Solved out;
  out.iterations = int(summary.iterations.size());
  if (!fit) return out;

  // Ceres' covariance assumes unit-variance residuals: scale by the
  // residual variance of the fit.
  double ss = 0;
  for (int i : use) {
    const double d = coneCoordinates(c, points[std::size_t(i)]).distance_mm;
    ss += d * d;
  }
  const int dof = fixed ? 5 : 6;
  const double s2 = ss / double(std::max<std::size_t>(1, use.size() - std::size_t(dof)));
  ceres::Covariance::Options co;
  co.algorithm_type = ceres::DENSE_SVD;
  // A pseudo-inverse rather than a failure (and a line on stderr) when the
  // fit is degenerate; a degenerate fit is refused by fitCone anyway.
  co.null_space_rank = -1;
  co.num_threads = 1;
  ceres::Covariance cov(co);
  std::vector<std::pair<const double*, const double*>> blocks = {{apex, apex}, {axis, axis}};
  if (!fixed) blocks.push_back({&angle, &angle});
  fit->apex_covariance.setZero();
  fit->axis_std_deg = fit->half_angle_std_deg = 0;
  if (cov.Compute(blocks, &problem)) {
    Eigen::Matrix<double, 3, 3, Eigen::RowMajor> ca;
    cov.GetCovarianceBlock(apex, apex, ca.data());
    fit->apex_covariance = s2 * ca;
    Eigen::Matrix<double, 2, 2, Eigen::RowMajor> cu;
    cov.GetCovarianceBlockInTangentSpace(axis, axis, cu.data());
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(s2 * Eigen::Matrix2d(cu));
    fit->axis_std_deg = toDeg(std::sqrt(std::max(0.0, es.eigenvalues()(1))));
    if (!fixed) {
      double ct = 0;
      cov.GetCovarianceBlock(&angle, &angle, &ct);
      fit->half_angle_std_deg = toDeg(std::sqrt(std::max(0.0, s2 * ct)));
    }
  }
  for (int k = 0; k < 3; ++k) fit->apex_std_mm(k) = std::sqrt(std::max(0.0, fit->apex_covariance(k, k)));
  return out;
}

// Every k-th of the list so that at most `cap` remain (spread over the whole
// cone, since the points are in scan order).
std::vector<int> thinned(const std::vector<int>& v, std::size_t cap) {
  if (v.size() <= cap) return v;
  std::vector<int> out;
  const double step = double(v.size()) / double(cap);
  for (std::size_t k = 0; k < cap; ++k) out.push_back(v[std::size_t(double(k) * step)]);
  return out;
}

}  // namespace

ConeFit refineCone(const Points3d& points, const Cone& start, const ConeFitOptions& o) {
  const bool fixed = o.fixed_half_angle_deg > 0;
  Cone c = start;
  c.axis.normalize();
  if (fixed) c.half_angle_deg = o.fixed_half_angle_deg;

  // Noise: given, or the MAD of the residuals inside the RANSAC band.
  double sigma = o.noise_mm;
  if (sigma <= 0) {
    std::vector<double> d;
    for (const auto& p : points) {
      const auto cc = coneCoordinates(c, p);
      if (cc.slant_mm > 0 && std::abs(cc.distance_mm) < o.ransac_distance_mm) d.push_back(cc.distance_mm);
    }
    sigma = robustSigma(d);
  }
  // Floors: float coordinates carry about 1e-5 mm of rounding, and a band
  // narrower than the model error of the start would starve the first round.
  // The band never grows beyond the RANSAC band: a start a millimetre off
  // inflates the first noise estimate, and a wide band would then take in
  // the block's top face and run off with it.
  auto band = [&](int round) {
    const double b = std::clamp(o.inlier_sigmas * sigma, 0.01, o.ransac_distance_mm);
    return round == 0 ? o.ransac_distance_mm : b;
  };

  ConeFit fit;
  std::vector<double> slant(points.size()), dist(points.size());
  // Selects the points inside the band, on the positive nappe, with the tip
  // and the rim trimmed.
  auto select = [&](int round) {
    const double b = band(round);
    std::vector<double> candidate_slants;
    for (std::size_t i = 0; i < points.size(); ++i) {
      const auto cc = coneCoordinates(c, points[i]);
      slant[i] = cc.slant_mm;
      dist[i] = cc.distance_mm;
      if (cc.slant_mm > 0 && std::abs(cc.distance_mm) < b) candidate_slants.push_back(cc.slant_mm);
    }
    // The rim: where the surface ends, robust to a few stray points beyond it.
    const double rim = quantile(candidate_slants, 0.995);
    fit.rim_slant_mm = rim;
    std::vector<int> out;
    for (std::size_t i = 0; i < points.size(); ++i)
      if (slant[i] >= o.trim_tip_mm && slant[i] <= rim - o.trim_rim_mm && std::abs(dist[i]) < b) out.push_back(int(i));
    if (int(out.size()) < o.min_points)
      throwInput(o.source, "cone fit: only " + std::to_string(out.size()) +
                               " points lie on the cone after trimming the tip (" + formatNumber(o.trim_tip_mm) +
                               " mm) and the rim (" + formatNumber(o.trim_rim_mm) + " mm), at least " +
                               std::to_string(o.min_points) + " are needed (the cone is too small or too sparse)");
    return out;
  };
  auto updateSigma = [&](const std::vector<int>& use) {
    if (o.noise_mm > 0) return;
    std::vector<double> d;
    d.reserve(use.size());
    for (int i : use) d.push_back(coneCoordinates(c, points[std::size_t(i)]).distance_mm);
    sigma = robustSigma(d);
  };

  // Rounds of select-and-solve on at most 4000 of the selected points until
  // the selection settles (the start may be a few tenths of a millimetre off),
  // then one solve on all of them from there.
  constexpr std::size_t kRoundPoints = 4000;
  std::vector<int> selected, previous;
  const int rounds = std::max(1, o.max_rounds);
  for (int round = 0; round < rounds; ++round) {
    selected = select(round);
    if (round > 0 && selected == previous) break;
    previous = selected;
    fit.ceres_iterations +=
        solveCone(points, thinned(selected, kRoundPoints), o.loss_scale * sigma, fixed, o, c, nullptr).iterations;
    fit.rounds = round + 1;
    updateSigma(thinned(selected, kRoundPoints));
  }
  selected = select(rounds);
  fit.ceres_iterations += solveCone(points, selected, o.loss_scale * sigma, fixed, o, c, &fit).iterations;
  updateSigma(selected);

  double ss = 0, smin = 1e300, smax = -1e300;
  for (int i : selected) {
    const auto cc = coneCoordinates(c, points[std::size_t(i)]);
    ss += cc.distance_mm * cc.distance_mm;
    smin = std::min(smin, cc.slant_mm);
    smax = std::max(smax, cc.slant_mm);
  }
  fit.rms_mm = std::sqrt(ss / double(selected.size()));
  fit.slant_min_mm = smin;
  fit.slant_max_mm = smax;
  fit.cone = c;
  fit.points = selected.size();
  fit.noise_mm = sigma;
  fit.inliers = selected;
  return fit;
}

ConeFit fitCone(const Points3d& points, const ConeFitOptions& o) {
  if (int(points.size()) < o.min_points)
    throwInput(o.source, "cone fit: " + std::to_string(points.size()) + " points, at least " +
                             std::to_string(o.min_points) + " are needed");
  std::size_t inliers = 0;
  int iterations = 0;
  const auto start = ransacCone(points, o, &inliers, &iterations);
  if (!start)
    throwInput(o.source,
               "cone fit: no cone found among " + std::to_string(points.size()) +
                   " points (no three points with their normals define a cone with a half-angle in [" +
                   formatNumber(o.min_half_angle_deg) + ", " + formatNumber(o.max_half_angle_deg) + "] deg" +
                   (o.fixed_half_angle_deg > 0 ? " near the fixed " + formatNumber(o.fixed_half_angle_deg) + " deg"
                                               : std::string()) +
                   ")");
  ConeFit fit = refineCone(points, *start, o);
  // A start on the wrong surface can run off (a flat cone sliding away along
  // a plane): the apex of a block's cone lies among its points.
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (const auto& p : points) centroid += p;
  centroid /= double(points.size());
  double reach = 0;
  for (const auto& p : points) reach = std::max(reach, (p - centroid).norm());
  const double off = (fit.cone.apex - centroid).norm();
  if (off > reach)
    throwInput(o.source, "cone fit: no cone found (the best fit puts the apex " + formatNumber(std::round(off)) +
                             " mm from the points' centre, beyond their extent of " + formatNumber(std::round(reach)) +
                             " mm)");
  if (o.axis_hint.squaredNorm() > 0) {
    const double tilt = toDeg(std::acos(std::min(1.0, std::abs(fit.cone.axis.dot(o.axis_hint.normalized())))));
    if (tilt > o.axis_hint_tolerance_deg)
      throwInput(o.source, "cone fit: no cone found (the best fit's axis is " + formatNumber(std::round(tilt)) +
                               " deg from the table's normal, more than " + formatNumber(o.axis_hint_tolerance_deg) +
                               " deg)");
  }
  fit.ransac_inliers = inliers;
  fit.ransac_iterations = iterations;
  return fit;
}

}  // namespace wb::ucs
