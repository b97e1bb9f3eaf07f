#include "algorithms/segmentation/cone_geometry.h"

#include <Eigen/LU>
#include <limits>

namespace wb {

namespace {
constexpr double kPi = 3.14159265358979323846;
}  // namespace

ConePointCoordinates coneCoordinates(const Cone& cone, const Eigen::Vector3d& p) {
  // Called for every point of a cluster with the same cone: sin and cos once.
  thread_local double last_deg = std::numeric_limits<double>::quiet_NaN(), c = 1, s = 0;
  if (cone.half_angle_deg != last_deg) {
    last_deg = cone.half_angle_deg;
    c = std::cos(last_deg * kPi / 180.0);
    s = std::sin(last_deg * kPi / 180.0);
  }
  ConePointCoordinates r;
  coneDistanceSlant<double>(p - cone.apex, cone.axis, c, s, r.distance_mm, r.slant_mm);
  return r;
}

bool coneFromOrientedTriple(const Eigen::Vector3d* p, const Eigen::Vector3d* n, Cone& cone) {
  Eigen::Matrix3d N;
  Eigen::Vector3d b;
  for (int i = 0; i < 3; ++i) {
    N.row(i) = n[i].transpose();
    b(i) = n[i].dot(p[i]);
  }
  // Nearly coplanar normals (a plane, a cylinder-like patch) leave the apex undefined.
  if (std::abs(N.determinant()) < 1e-3) return false;
  const Eigen::Vector3d apex = N.inverse() * b;
  Eigen::Vector3d e[3];
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector3d v = p[i] - apex;
    const double len = v.norm();
    if (len < 1e-6) return false;
    e[i] = v / len;
  }
  Eigen::Vector3d u = (e[1] - e[0]).cross(e[2] - e[0]);
  const double un = u.norm();
  if (un < 1e-9) return false;
  u /= un;
  if (u.dot(e[0]) < 0) u = -u;
  double a = 0;
  for (int i = 0; i < 3; ++i) a += std::acos(std::clamp(u.dot(e[i]), -1.0, 1.0));
  cone.apex = apex;
  cone.axis = u;
  cone.half_angle_deg = a / 3 * 180.0 / kPi;
  return true;
}

}  // namespace wb
