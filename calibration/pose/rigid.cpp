#include "calibration/pose/rigid.h"
#include "algorithms/core/json_output.h"

#include <Eigen/SVD>
#include <cmath>

#include "algorithms/core/error.h"

namespace wb::calib {

Eigen::Vector3d logRotation(const Eigen::Matrix3d& R) {
  // AngleAxis is accurate near 0 and 180 degrees, unlike acos((trace-1)/2).
  const Eigen::AngleAxisd aa(Eigen::Quaterniond(R).normalized());
  double angle = aa.angle();
  Eigen::Vector3d axis = aa.axis();
  if (angle > kPi) {  // keep the shortest rotation
    angle = 2 * kPi - angle;
    axis = -axis;
  }
  return axis * angle;
}

Eigen::Matrix3d expRotation(const Eigen::Vector3d& w) {
  const double angle = w.norm();
  if (angle < 1e-300) return Eigen::Matrix3d::Identity();
  return Eigen::AngleAxisd(angle, w / angle).toRotationMatrix();
}

double rotationAngleDeg(const Eigen::Matrix3d& R) { return deg(logRotation(R).norm()); }

double rotationDistanceDeg(const Eigen::Matrix3d& A, const Eigen::Matrix3d& B) {
  return rotationAngleDeg(A.transpose() * B);
}

Pose makePose(const Eigen::Matrix3d& R, const Eigen::Vector3d& t) {
  Pose p = Pose::Identity();
  p.linear() = R;
  p.translation() = t;
  return p;
}

Eigen::Matrix3d orthonormalize(const Eigen::Matrix3d& M) {
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(M, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
  D(2, 2) = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0 ? -1 : 1;
  return svd.matrixU() * D * svd.matrixV().transpose();
}

Eigen::Matrix3d meanRotation(const std::vector<Eigen::Matrix3d>& rotations) {
  Eigen::Matrix3d sum = Eigen::Matrix3d::Zero();
  for (const auto& R : rotations) sum += R;
  return orthonormalize(sum);
}

nlohmann::json poseToJson(const Pose& p) { return matrix4Json(p.matrix()); }

std::string rigidProblem(const Eigen::Matrix4d& m, double tol) {
  if (!m.allFinite()) return "has a value that is not a finite number";
  if (std::abs(m(3, 0)) > tol || std::abs(m(3, 1)) > tol || std::abs(m(3, 2)) > tol || std::abs(m(3, 3) - 1) > tol)
    return "last row is not 0 0 0 1";
  const Eigen::Matrix3d R = m.topLeftCorner<3, 3>();
  const double orth = (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  if (orth > tol) return "rotation part is not orthonormal (R^T R differs from I by " + formatNumber(orth) + ")";
  if (R.determinant() < 0) return "rotation part is a reflection (determinant -1)";
  return "";
}

Pose poseFromJson(const nlohmann::json& j, const std::string& source) {
  if (!j.is_array() || j.size() != 4) throwInput(source, "expected a 4x4 row-major nested array");
  Eigen::Matrix4d m;
  for (int r = 0; r < 4; ++r) {
    if (!j[r].is_array() || j[r].size() != 4) throwInput(source, "row " + std::to_string(r + 1) + " is not 4 numbers");
    for (int c = 0; c < 4; ++c) {
      if (!j[r][c].is_number())
        throwInput(source, "row " + std::to_string(r + 1) + " has a value that is not a number");
      m(r, c) = j[r][c].get<double>();
    }
  }
  const std::string problem = rigidProblem(m);
  if (!problem.empty()) throwInput(source, "the 4x4 matrix " + problem);
  Pose p = Pose::Identity();
  p.linear() = orthonormalize(m.topLeftCorner<3, 3>());
  p.translation() = m.topRightCorner<3, 1>();
  return p;
}

}  // namespace wb::calib
