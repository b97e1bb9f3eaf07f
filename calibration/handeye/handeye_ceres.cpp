#include "calibration/handeye/handeye_ceres.h"

#include <glog/logging.h>

namespace wb::calib {
namespace {

Pose unpack(const double* q, const double* t) {
  return makePose(Eigen::Quaterniond(q[3], q[0], q[1], q[2]).normalized().toRotationMatrix(),
                  Eigen::Vector3d(t[0], t[1], t[2]));
}

void pack(const Pose& P, double* q, double* t) {
  const Eigen::Quaterniond r = Eigen::Quaterniond(P.linear()).normalized();
  q[0] = r.x(), q[1] = r.y(), q[2] = r.z(), q[3] = r.w();
  for (int k = 0; k < 3; ++k) t[k] = P.translation()[k];
}

}  // namespace

HandEyeParameters::HandEyeParameters(const Pose& X0, const Pose& Z0) {
  pack(X0, qx, tx);
  pack(Z0, qz, tz);
}

Pose HandEyeParameters::X() const { return unpack(qx, tx); }
Pose HandEyeParameters::Z() const { return unpack(qz, tz); }

void HandEyeParameters::setManifolds(ceres::Problem& problem) {
  problem.SetManifold(qx, new ceres::EigenQuaternionManifold);
  problem.SetManifold(qz, new ceres::EigenQuaternionManifold);
}

void silenceSolverLog() {
  // logging_type = SILENT stops the progress report only; Ceres' warnings go
  // through glog, which writes to stderr before InitGoogleLogging (188 lines on
  // a pose 1e200 mm away, where the CLI promises one line).
  FLAGS_minloglevel = google::GLOG_FATAL;
}

ceres::Solver::Summary solveHandEyeProblem(ceres::Problem& problem, double tolerance) {
  silenceSolverLog();
  ceres::Solver::Options opts;
  opts.linear_solver_type = ceres::DENSE_QR;
  opts.max_num_iterations = 200;
  opts.function_tolerance = tolerance;
  opts.gradient_tolerance = tolerance;
  opts.parameter_tolerance = 1e-14;
  opts.logging_type = ceres::SILENT;
  opts.minimizer_progress_to_stdout = false;
  opts.num_threads = 1;
  ceres::Solver::Summary summary;
  ceres::Solve(opts, &problem, &summary);
  return summary;
}

bool handEyeCovariance(ceres::Problem& problem, HandEyeParameters& p, Eigen::Matrix<double, 12, 12>& out) {
  silenceSolverLog();
  ceres::Covariance::Options copts;
  copts.algorithm_type = ceres::DENSE_SVD;
  copts.null_space_rank = 0;
  copts.min_reciprocal_condition_number = 1e-14;
  ceres::Covariance cov(copts);
  const std::vector<const double*> blocks = {p.qx, p.tx, p.qz, p.tz};
  if (!cov.Compute(blocks, &problem)) return false;
  Eigen::Matrix<double, 12, 12, Eigen::RowMajor> C;
  if (!cov.GetCovarianceMatrixInTangentSpace(blocks, C.data())) return false;
  // Ceres' quaternion tangent is half the rotation vector: scale to radians.
  Eigen::Matrix<double, 12, 1> s = Eigen::Matrix<double, 12, 1>::Ones();
  s.segment<3>(0).setConstant(2);
  s.segment<3>(6).setConstant(2);
  out = s.asDiagonal() * C * s.asDiagonal();
  return out.allFinite();
}

}  // namespace wb::calib
