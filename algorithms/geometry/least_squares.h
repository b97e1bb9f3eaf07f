#pragma once
// Levenberg-Marquardt on a few parameters with a forward-difference
// Jacobian, for the models' least-squares refits: they have 4 to 6
// parameters and refit on at most a few thousand points, so numeric
// derivatives are cheap and simple (no Ceres in algorithms/).
#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace wb::geometry {

// Minimises |residuals(x)|^2 from x; at most `iterations` accepted steps.
template <typename Residuals>
void levenbergMarquardt(Eigen::VectorXd& x, Residuals&& residuals, int iterations) {
  Eigen::VectorXd r = residuals(x);
  double cost = r.squaredNorm(), lambda = 1e-3;
  const int np = int(x.size());
  for (int it = 0; it < iterations; ++it) {
    Eigen::MatrixXd J(r.size(), np);
    for (int j = 0; j < np; ++j) {
      Eigen::VectorXd xh = x;
      const double h = 1e-6 * std::max(1.0, std::fabs(x[j]));
      xh[j] += h;
      J.col(j) = (residuals(xh) - r) / h;
    }
    const Eigen::MatrixXd JtJ = J.transpose() * J;
    const Eigen::VectorXd g = J.transpose() * r;
    bool improved = false;
    for (int tries = 0; tries < 8 && !improved; ++tries) {
      Eigen::MatrixXd A = JtJ;
      A.diagonal() += lambda * JtJ.diagonal().cwiseMax(1e-12);
      const Eigen::VectorXd step = A.ldlt().solve(-g);
      if (!step.allFinite()) break;
      const Eigen::VectorXd xn = x + step;
      const Eigen::VectorXd rn = residuals(xn);
      const double cn = rn.squaredNorm();
      if (std::isfinite(cn) && cn < cost) {
        const bool small = cost - cn < 1e-12 * cost;
        x = xn, r = rn, cost = cn, lambda = std::max(lambda * 0.3, 1e-9), improved = true;
        if (small) return;
      } else {
        lambda *= 10;
      }
    }
    if (!improved) return;
  }
}

// An axis and a point moved by small parameters: the axis tilted by
// (q[0], q[1]) along two unit vectors orthogonal to it, the point shifted
// across it by (q[2], q[3]) and, with `along`, along it by q[4]. The
// parametrisation of the line-like models' refits.
struct AxisParametrisation {
  Eigen::Vector3d axis, point, u, v;
  AxisParametrisation(const Eigen::Vector3d& a, const Eigen::Vector3d& p) : axis(a), point(p) {
    u = a.unitOrthogonal();
    v = a.cross(u);
  }
  template <typename Q>
  void apply(const Q& q, bool along, Eigen::Vector3d& p, Eigen::Vector3d& a) const {
    a = (axis + q[0] * u + q[1] * v).normalized();
    p = point + q[2] * u + q[3] * v;
    if (along) p += q[4] * axis;
  }
};

}  // namespace wb::geometry
