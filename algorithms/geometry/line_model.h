#pragma once
// The line model: a point and a unit direction. Minimal sample: two points;
// least-squares refit: the principal axis of the inliers.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

namespace wb::geometry {

// Distance of w (relative to a point of the line) to the line along unit `axis`, in any scalar.
template <typename T>
inline T lineDistance(const Eigen::Matrix<T, 3, 1>& w, const Eigen::Matrix<T, 3, 1>& axis) {
  return w.cross(axis).norm();
}

struct LineModel {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  Eigen::Vector3d direction = Eigen::Vector3d::UnitX();  // unit
  double distance(const Eigen::Vector3d& p) const { return lineDistance<double>(p - point, direction); }
};

// The line through a and b; false when they coincide.
bool lineFromPoints(const Eigen::Vector3d& a, const Eigen::Vector3d& b, LineModel& out);
// The least-squares line (PCA) of at least two points, its direction on
// the side of line.direction; false when degenerate.
bool refitLine(const std::vector<Eigen::Vector3d>& points, LineModel& line);

}  // namespace wb::geometry
