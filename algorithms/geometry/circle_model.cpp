#include "algorithms/geometry/circle_model.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include "algorithms/geometry/least_squares.h"

namespace wb::geometry {

bool circleFromPoints(const Eigen::Vector3d* p, CircleModel& m) {
  const Eigen::Vector3d a = p[0] - p[2], b = p[1] - p[2], axb = a.cross(b);
  const double s = axb.squaredNorm();
  if (!(s > 1e-12 * a.squaredNorm() * b.squaredNorm()) || s == 0) return false;
  m.centre = p[2] + (a.squaredNorm() * b - b.squaredNorm() * a).cross(axb) / (2 * s);
  m.normal = axb.normalized();
  m.radius = (p[0] - m.centre).norm();
  return std::isfinite(m.radius);
}

bool refitCircle(const std::vector<Eigen::Vector3d>& pts, CircleModel& m) {
  const std::size_t n = pts.size();
  if (n < 3) return false;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& p : pts) mean += p;
  mean /= double(n);
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const auto& p : pts) cov += (p - mean) * (p - mean).transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(cov / double(n));
  if (es.info() != Eigen::Success) return false;
  // Start from the PCA plane and the current centre in it.
  Eigen::Vector3d nrm = es.eigenvectors().col(0);
  if (nrm.dot(m.normal) < 0) nrm = -nrm;
  m.normal = nrm.normalized();
  m.centre -= (m.centre - mean).dot(m.normal) * m.normal;
  // Normal tilt (2), centre shift (3), radius; residuals out of the plane and in it.
  const AxisParametrisation start(m.normal, m.centre);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(6);
  x[5] = m.radius;
  levenbergMarquardt(
      x,
      [&](const Eigen::VectorXd& q) {
        Eigen::Vector3d c, a;
        start.apply(q, true, c, a);
        Eigen::VectorXd r(2 * n);
        for (std::size_t i = 0; i < n; ++i) {
          const Eigen::Vector3d w = pts[i] - c;
          const double h = w.dot(a);
          r[Eigen::Index(2 * i)] = h;
          r[Eigen::Index(2 * i + 1)] = (w - h * a).norm() - q[5];
        }
        return r;
      },
      15);
  start.apply(x, true, m.centre, m.normal);
  m.radius = std::fabs(x[5]);
  return m.centre.allFinite() && m.normal.allFinite() && std::isfinite(m.radius);
}

bool circleFromPoints2(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                       Eigen::Vector2d& centre, double& radius) {
  const double den = 2 * (a.x() * (b.y() - c.y()) + b.x() * (c.y() - a.y()) + c.x() * (a.y() - b.y()));
  if (std::abs(den) < 1e-9) return false;
  const double a2 = a.squaredNorm(), b2 = b.squaredNorm(), c2 = c.squaredNorm();
  centre = Eigen::Vector2d((a2 * (b.y() - c.y()) + b2 * (c.y() - a.y()) + c2 * (a.y() - b.y())) / den,
                           (a2 * (c.x() - b.x()) + b2 * (a.x() - c.x()) + c2 * (b.x() - a.x())) / den);
  radius = (a - centre).norm();
  return true;
}

bool circlesFromChord2(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double r, double minChord,
                       Eigen::Vector2d centres[2]) {
  const double c = (b - a).norm();
  if (c < minChord || c >= 2 * r) return false;
  const Eigen::Vector2d mid = 0.5 * (a + b), perp = Eigen::Vector2d(a.y() - b.y(), b.x() - a.x()) / c;
  const double hgt = std::sqrt(r * r - 0.25 * c * c);
  centres[0] = mid + hgt * perp;
  centres[1] = mid - hgt * perp;
  return true;
}

}  // namespace wb::geometry
