#pragma once
// Internal to calibration/handeye: what the pose, reprojection and 3-D point
// refinements share — the two unknown transforms X and Z as Ceres parameter
// blocks (quaternion manifold + translation), the solver settings, and the
// joint covariance in radians and mm.
#include <ceres/ceres.h>

#include <Eigen/Core>

#include "calibration/pose/rigid.h"

namespace wb::calib {

struct HandEyeParameters {
  double qx[4], tx[3], qz[4], tz[3];  // quaternions as (x, y, z, w), Eigen's storage order

  HandEyeParameters(const Pose& X0, const Pose& Z0);
  Pose X() const;
  Pose Z() const;
  // Puts the quaternion blocks on the unit sphere (call after adding the residuals).
  void setManifolds(ceres::Problem& problem);
};

// Keeps Ceres (glog) off stderr; every solve here calls it, the UCS cone fit too.
void silenceSolverLog();

// Dense QR, one thread, silent, tolerances tight enough that noise-free data
// comes out exact to ~1e-10.
ceres::Solver::Summary solveHandEyeProblem(ceres::Problem& problem, double tolerance = 1e-16);

// The 12x12 covariance of (rotation X, translation X, rotation Z, translation
// Z), rotations in radians; false when Ceres finds it rank-deficient.
bool handEyeCovariance(ceres::Problem& problem, HandEyeParameters& p, Eigen::Matrix<double, 12, 12>& out);

}  // namespace wb::calib
