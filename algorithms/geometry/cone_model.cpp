#include "algorithms/geometry/cone_model.h"

#include <Eigen/LU>
#include <limits>

#include "algorithms/core/math_constants.h"
#include "algorithms/geometry/least_squares.h"

namespace wb::geometry {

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

double Cone::distance(const Eigen::Vector3d& p) const { return coneCoordinates(*this, p).distance_mm; }

bool refitCone(const std::vector<Eigen::Vector3d>& pts, Cone& m) {
  const std::size_t n = pts.size();
  if (n < 6) return false;
  // Axis tilt (2), apex shift (3), half-angle change (radians); residual:
  // the exact orthogonal distance.
  const AxisParametrisation start(m.axis, m.apex);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(6);
  const double half0 = m.half_angle_deg * kPi / 180.0;
  levenbergMarquardt(
      x,
      [&](const Eigen::VectorXd& q) {
        Eigen::Vector3d c, a;
        start.apply(q, true, c, a);
        const double cs = std::cos(half0 + q[5]), sn = std::sin(half0 + q[5]);
        Eigen::VectorXd r(n);
        double slant = 0;
        for (std::size_t i = 0; i < n; ++i) coneDistanceSlant<double>(pts[i] - c, a, cs, sn, r[Eigen::Index(i)], slant);
        return r;
      },
      15);
  start.apply(x, true, m.apex, m.axis);
  m.half_angle_deg = (half0 + x[5]) * 180.0 / kPi;
  return m.apex.allFinite() && m.axis.allFinite() && std::isfinite(m.half_angle_deg);
}

}  // namespace wb::geometry
