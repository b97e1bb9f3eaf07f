#include "algorithms/geometry/sphere_model.h"

#include <Eigen/LU>
#include <cmath>

#include "algorithms/geometry/least_squares.h"

namespace wb::geometry {

bool sphereFromPoints(const Eigen::Vector3d* p, SphereModel& m) {
  Eigen::Matrix3d A;
  Eigen::Vector3d rhs;
  double scale = 1;
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector3d e = p[i + 1] - p[0];
    A.row(i) = 2 * e.transpose();
    rhs[i] = e.squaredNorm();  // centre relative to p[0]
    scale *= 2 * e.norm();
  }
  const double det = A.determinant();
  if (!(std::fabs(det) > 1e-9 * scale) || scale == 0) return false;  // coplanar sample
  const Eigen::Vector3d c = A.partialPivLu().solve(rhs);
  m.centre = p[0] + c;
  m.radius = c.norm();
  return m.centre.allFinite() && std::isfinite(m.radius);
}

bool refitSphere(const std::vector<Eigen::Vector3d>& pts, SphereModel& m) {
  const std::size_t n = pts.size();
  if (n < 4) return false;
  Eigen::VectorXd x(4);
  x << m.centre, m.radius;
  levenbergMarquardt(
      x,
      [&](const Eigen::VectorXd& q) {
        Eigen::VectorXd r(n);
        const Eigen::Vector3d c = q.head<3>();
        for (std::size_t i = 0; i < n; ++i) r[Eigen::Index(i)] = (pts[i] - c).norm() - q[3];
        return r;
      },
      15);
  m.centre = x.head<3>();
  m.radius = std::fabs(x[3]);
  return m.centre.allFinite() && std::isfinite(m.radius);
}

}  // namespace wb::geometry
