#include "algorithms/vision/camera_intrinsics.h"

#include <cmath>

#include "algorithms/core/error.h"

namespace wb::vision {
namespace {

// OpenCV's forward distortion of normalised coordinates (x, y).
Eigen::Vector2d distort(const std::vector<double>& d, double x, double y) {
  if (d.empty()) return {x, y};
  const auto k = [&](std::size_t i) { return i < d.size() ? d[i] : 0.0; };
  const double r2 = x * x + y * y, r4 = r2 * r2, r6 = r4 * r2;
  const double radial = (1 + k(0) * r2 + k(1) * r4 + k(4) * r6) / (1 + k(5) * r2 + k(6) * r4 + k(7) * r6);
  const double xd = x * radial + 2 * k(2) * x * y + k(3) * (r2 + 2 * x * x);
  const double yd = y * radial + k(2) * (r2 + 2 * y * y) + 2 * k(3) * x * y;
  return {xd, yd};
}

}  // namespace

bool CameraIntrinsics::hasDistortion() const {
  for (double c : distortion)
    if (c != 0) return true;
  return false;
}

Eigen::Vector2d CameraIntrinsics::project(const Eigen::Vector3d& p) const {
  const Eigen::Vector2d n = distort(distortion, p.x() / p.z(), p.y() / p.z());
  return {fx() * n.x() + K(0, 1) * n.y() + cx(), fy() * n.y() + cy()};
}

Eigen::Vector3d CameraIntrinsics::backProject(double u, double v, double depthMm) const {
  const double yd = (v - cy()) / fy();
  const double xd = (u - cx() - K(0, 1) * yd) / fx();
  double x = xd, y = yd;
  if (hasDistortion()) {
    // Fixed-point inversion as cv::undistortPoints: x = (xd - tangential) / radial.
    for (int it = 0; it < 20; ++it) {
      const Eigen::Vector2d dd = distort(distortion, x, y);
      x -= dd.x() - xd;
      y -= dd.y() - yd;
    }
  }
  return {x * depthMm, y * depthMm, depthMm};
}

Eigen::Vector3d CameraIntrinsics::ray(double u, double v) const { return backProject(u, v, 1.0).normalized(); }

void CameraIntrinsics::validate(const std::string& source) const {
  if (!K.allFinite() || fx() <= 0 || fy() <= 0 || K(1, 0) != 0 || K(2, 0) != 0 || K(2, 1) != 0 || K(2, 2) != 1)
    throwInput(source, "camera_matrix is not a camera matrix (fx, fy > 0; last row 0 0 1)");
  if (width <= 0 || height <= 0) throwInput(source, "image_width and image_height must be positive");
  const std::size_t n = distortion.size();
  if (n != 0 && n != 4 && n != 5 && n != 8)
    throwInput(source, "distortion_coefficients must have 4, 5 or 8 values, not " + std::to_string(n));
  for (double c : distortion)
    if (!std::isfinite(c)) throwInput(source, "distortion_coefficients hold a non-finite value");
  if (!(depth_scale_mm > 0) || !std::isfinite(depth_scale_mm)) throwInput(source, "depth_scale_mm must be positive");
}

}  // namespace wb::vision
