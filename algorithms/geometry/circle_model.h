#pragma once
// The circle model, in 3D (a centre, the unit normal of its plane, a
// radius) and in a plane (a bar's cross-section). Minimal sample: three
// points, or two and a known radius (two circles); least-squares refit:
// the inliers' plane (PCA), then Levenberg-Marquardt on the distances out
// of the plane and in it.
#include <Eigen/Core>
#include <cmath>
#include <vector>

namespace wb::geometry {

// Distance of w (relative to the centre) to the circle of unit normal `axis`
// and radius r, in any scalar.
template <typename T>
inline T circleDistance(const Eigen::Matrix<T, 3, 1>& w, const Eigen::Matrix<T, 3, 1>& axis, T r) {
  const T h = w.dot(axis);
  const T rho = (w - h * axis).norm();
  return std::sqrt(h * h + (rho - r) * (rho - r));
}

struct CircleModel {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  // unit
  double radius = 0;
  double distance(const Eigen::Vector3d& p) const { return circleDistance<double>(p - centre, normal, radius); }
};

// The circle through p[0..2]; false when they are collinear or coincide.
bool circleFromPoints(const Eigen::Vector3d* p, CircleModel& out);
// Least-squares refit from `circle` on at least three points; false when degenerate.
bool refitCircle(const std::vector<Eigen::Vector3d>& points, CircleModel& circle);

// In a plane: the circle through a, b, c (false when collinear) ...
bool circleFromPoints2(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                       Eigen::Vector2d& centre, double& radius);
// ... and the two circles of radius r through a and b (false when the
// chord is shorter than minChord or not shorter than 2 r).
bool circlesFromChord2(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double r, double minChord,
                       Eigen::Vector2d centres[2]);

}  // namespace wb::geometry
