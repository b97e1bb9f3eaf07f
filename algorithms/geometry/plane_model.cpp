#include "algorithms/geometry/plane_model.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace wb::geometry {

bool planeFromPoints(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c, PlaneModel& out) {
  const Eigen::Vector3d u = b - a, v = c - a;
  const Eigen::Vector3d nrm = u.cross(v);
  const double len = nrm.norm();
  if (!(len > 1e-9 * u.norm() * v.norm()) || len == 0) return false;  // collinear sample
  out.n = nrm / len;
  out.d = -out.n.dot(a);
  return true;
}

bool planeFromMoments(const PlaneMoments& m, PlaneModel& out, double* sigma, Eigen::Matrix3d* cov) {
  if (m.count < 3) return false;
  const Eigen::Vector3d mean = m.sum / m.count;
  const Eigen::Matrix3d c = m.outer / m.count - mean * mean.transpose();
  if (cov) *cov = c;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(c);
  if (es.info() != Eigen::Success) return false;
  const Eigen::Vector3d nrm = es.eigenvectors().col(0);  // smallest eigenvalue first
  if (!nrm.allFinite() || es.eigenvalues()(1) <= 0) return false;
  out.n = nrm.normalized();
  out.d = -out.n.dot(mean);
  if (sigma) *sigma = std::sqrt(std::max(0.0, es.eigenvalues()(0)));
  return true;
}

}  // namespace wb::geometry
