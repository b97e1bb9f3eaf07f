#include "algorithms/planning/torch_frame.h"

#include <algorithm>
#include <cmath>

namespace wb {

using Eigen::Vector3d;

bool seamCorner(const Vector3d& t, const Vector3d& n_first, const Vector3d& n_second, SeamCorner& out) {
  Vector3d u1 = t.cross(n_first), u2 = t.cross(n_second);
  if (u1.norm() < 1e-6 || u2.norm() < 1e-6) return false;
  u1.normalize();
  u2.normalize();
  if (u1.dot(n_second) < 0) u1 = -u1;
  if (u2.dot(n_first) < 0) u2 = -u2;
  const double c = std::clamp(u1.dot(u2), -1.0, 1.0);
  if (std::abs(c) > std::cos(1e-3)) return false;
  out.u_first = u1;
  out.u_second = u2;
  out.opening_rad = std::acos(c);
  return true;
}

bool workAngle(const SeamCorner& corner, double work_rad, double& w) {
  w = work_rad == 0 ? 0.5 * corner.opening_rad : work_rad;
  return w > 0 && w < corner.opening_rad;
}

Vector3d torchAxis(const SeamCorner& corner, const Vector3d& t, double work_rad, double travel_rad) {
  const Vector3d& u1 = corner.u_first;
  const Vector3d v = (corner.u_second - corner.u_second.dot(u1) * u1).normalized();
  return (std::cos(travel_rad) * (std::cos(work_rad) * u1 + std::sin(work_rad) * v) - std::sin(travel_rad) * t)
      .normalized();
}

Eigen::Quaterniond toolOrientation(const Vector3d& axis, const Vector3d& t) {
  const Vector3d z = -axis.normalized();
  const Vector3d x = (t - t.dot(z) * z).normalized();
  Eigen::Matrix3d R;
  R.col(0) = x;
  R.col(1) = z.cross(x);
  R.col(2) = z;
  return Eigen::Quaterniond(R).normalized();
}

}  // namespace wb
