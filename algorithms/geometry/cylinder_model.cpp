#include "algorithms/geometry/cylinder_model.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace wb::geometry {

namespace {

// Two unit vectors completing d (unit) to an orthonormal basis.
void basisAround(const Eigen::Vector3d& d, Eigen::Vector3d& u, Eigen::Vector3d& v) {
  const Eigen::Vector3d a = std::abs(d.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  u = d.cross(a).normalized();
  v = d.cross(u);
}

double cost(const std::vector<Eigen::Vector3d>& pts, const CylinderModel& m) {
  double s = 0;
  for (const auto& x : pts) {
    const double e = m.distance(x);
    s += e * e;
  }
  return s;
}

}  // namespace

bool cylinderFromOrientedPair(const Eigen::Vector3d* p, const Eigen::Vector3d* n, CylinderModel& m) {
  Eigen::Vector3d a = n[0].cross(n[1]);
  // Nearly parallel normals (the same side of the bar, or a plane) give a
  // poorly defined axis: below 3 degrees apart the sample is dropped.
  if (!(a.norm() > 0.05)) return false;
  a.normalize();
  Eigen::Vector3d q[2], d[2];
  for (int i = 0; i < 2; ++i) {
    q[i] = p[i] - p[i].dot(a) * a;
    d[i] = (n[i] - n[i].dot(a) * a).normalized();
  }
  // q0 + s d0 = q1 + t d1, in the plane normal to a.
  Eigen::Matrix<double, 3, 2> M;
  M.col(0) = d[0];
  M.col(1) = -d[1];
  const Eigen::Vector2d st = (M.transpose() * M).ldlt().solve(M.transpose() * (q[1] - q[0]));
  const Eigen::Vector3d c = 0.5 * (q[0] + st[0] * d[0] + q[1] + st[1] * d[1]);
  const double r0 = (q[0] - c).norm(), r1 = (q[1] - c).norm();
  m.point = c;
  m.direction = a;
  m.radius = 0.5 * (r0 + r1);
  return m.point.allFinite() && std::isfinite(m.radius) && std::fabs(r0 - r1) <= 0.1 * m.radius + 1e-9;
}

double refitCylinder(const std::vector<Eigen::Vector3d>& pts, CylinderModel& m, bool fixedRadius, int maxIterations) {
  if (pts.size() < 5) return std::sqrt(cost(pts, m) / double(std::max<std::size_t>(1, pts.size())));
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& x : pts) mean += x;
  mean /= double(pts.size());
  // Keep the axis point near the data so that the direction and position
  // parameters are not correlated through a long lever arm.
  auto recentre = [&](CylinderModel& c) {
    c.direction.normalize();
    c.point += (mean - c.point).dot(c.direction) * c.direction;
  };
  recentre(m);
  const int np = fixedRadius ? 4 : 5;
  double current = cost(pts, m);
  double lambda = 1e-3;
  for (int it = 0; it < maxIterations; ++it) {
    Eigen::Vector3d u, v;
    basisAround(m.direction, u, v);
    Eigen::Matrix<double, 5, 5> JtJ = Eigen::Matrix<double, 5, 5>::Zero();
    Eigen::Matrix<double, 5, 1> Jte = Eigen::Matrix<double, 5, 1>::Zero();
    for (const auto& x : pts) {
      const Eigen::Vector3d w = x - m.point;
      const double along = w.dot(m.direction);
      const Eigen::Vector3d perp = w - along * m.direction;
      const double rho = perp.norm();
      if (rho < 1e-12) continue;
      const Eigen::Vector3d nrm = perp / rho;
      // d(rho)/d(direction tilt a, b), d(rho)/d(axis shift c, e), d(e)/d(r).
      Eigen::Matrix<double, 5, 1> J;
      J << -along * nrm.dot(u), -along * nrm.dot(v), -nrm.dot(u), -nrm.dot(v), -1.0;
      const double e = rho - m.radius;
      JtJ.noalias() += J * J.transpose();
      Jte.noalias() += J * e;
    }
    const Eigen::MatrixXd A = JtJ.topLeftCorner(np, np);
    const Eigen::VectorXd g = Jte.head(np);
    bool improved = false;
    for (int tries = 0; tries < 10 && !improved; ++tries) {
      Eigen::MatrixXd Ad = A;
      for (int k = 0; k < np; ++k) Ad(k, k) += lambda * std::max(A(k, k), 1e-9);
      const Eigen::VectorXd delta = Ad.ldlt().solve(-g);
      if (!delta.allFinite()) break;
      CylinderModel trial = m;
      trial.direction = (m.direction + delta(0) * u + delta(1) * v).normalized();
      trial.point = m.point + delta(2) * u + delta(3) * v;
      if (!fixedRadius) trial.radius = m.radius + delta(4);
      recentre(trial);
      const double c = cost(pts, trial);
      if (c < current) {
        const double gain = current - c;
        m = trial;
        current = c;
        lambda = std::max(lambda * 0.3, 1e-9);
        improved = true;
        if (gain < 1e-12 * std::max(1.0, current) && delta.norm() < 1e-10) return std::sqrt(current / pts.size());
      } else {
        lambda *= 10;
      }
    }
    if (!improved) break;
  }
  return std::sqrt(current / double(pts.size()));
}

}  // namespace wb::geometry
