#pragma once
// The sphere model. Minimal sample: four points; least-squares refit:
// Levenberg-Marquardt on the radial distances.
#include <Eigen/Core>
#include <vector>

namespace wb::geometry {

// Signed distance of w (relative to the centre) to the sphere of radius r (positive outside), in any scalar.
template <typename T>
inline T sphereDistance(const Eigen::Matrix<T, 3, 1>& w, T r) {
  return w.norm() - r;
}

struct SphereModel {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  double radius = 0;
  double distance(const Eigen::Vector3d& p) const { return sphereDistance<double>(p - centre, radius); }
};

// The sphere through p[0..3]; false when they are coplanar.
bool sphereFromPoints(const Eigen::Vector3d* p, SphereModel& out);
// Least-squares refit from `sphere` on at least four points; false when degenerate.
bool refitSphere(const std::vector<Eigen::Vector3d>& points, SphereModel& sphere);

}  // namespace wb::geometry
