#include "algorithms/geometry/line_model.h"

#include <Eigen/Eigenvalues>

namespace wb::geometry {

bool lineFromPoints(const Eigen::Vector3d& a, const Eigen::Vector3d& b, LineModel& out) {
  const Eigen::Vector3d d = b - a;
  if (!(d.norm() > 1e-9)) return false;
  out.point = a;
  out.direction = d.normalized();
  return true;
}

bool refitLine(const std::vector<Eigen::Vector3d>& pts, LineModel& line) {
  const std::size_t n = pts.size();
  if (n < 2) return false;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& p : pts) mean += p;
  mean /= double(n);
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const auto& p : pts) cov += (p - mean) * (p - mean).transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(cov / double(n));
  if (es.info() != Eigen::Success) return false;
  Eigen::Vector3d d = es.eigenvectors().col(2);
  if (d.dot(line.direction) < 0) d = -d;
  line.point = mean;
  line.direction = d.normalized();
  return line.direction.allFinite();
}

}  // namespace wb::geometry
