#pragma once
// The cylinder model (infinite): a point on the axis, the unit axis, a
// radius. Minimal sample: two points with their surface normals (the axis
// n1 x n2, the centre where the normal lines cross), or in the bar fit a
// cross-section circle (circle_model.h); least-squares refit:
// Levenberg-Marquardt on the true distance |(x - p) x d| - r with the radius
// free or fixed.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

namespace wb::geometry {

// Signed distance of w (relative to an axis point) to the cylinder of unit
// axis `axis` and radius r (positive outside), in any scalar.
template <typename T>
inline T cylinderDistance(const Eigen::Matrix<T, 3, 1>& w, const Eigen::Matrix<T, 3, 1>& axis, T r) {
  return w.cross(axis).norm() - r;
}

struct CylinderModel {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();       // on the axis
  Eigen::Vector3d direction = Eigen::Vector3d::UnitX();  // unit
  double radius = 0;
  // Signed distance of x to the surface (positive outside).
  double distance(const Eigen::Vector3d& x) const { return cylinderDistance<double>(x - point, direction, radius); }
};

// The cylinder through p[0], p[1] with unit surface normals n[0], n[1];
// false when the normals are within 3 degrees of parallel or the two radii
// differ by more than 10 %.
bool cylinderFromOrientedPair(const Eigen::Vector3d* p, const Eigen::Vector3d* n, CylinderModel& out);

// Levenberg-Marquardt refinement of `model` on `points` (all weighted
// equally), the axis point kept at the foot of the points' mean. Returns
// the RMS distance.
double refitCylinder(const std::vector<Eigen::Vector3d>& points, CylinderModel& model, bool fixedRadius,
                     int maxIterations = 30);

}  // namespace wb::geometry
