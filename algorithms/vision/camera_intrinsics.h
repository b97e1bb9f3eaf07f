#pragma once
// A pinhole camera with OpenCV's distortion model (k1 k2 p1 p2 [k3 [k4 k5 k6]]),
// the one place where pixels and camera-frame points meet (DESIGN §4.1):
// depth back-projection (u, v, depth -> x, y, z) and projection (x, y, z -> u, v).
// Camera frame: x right, y down, z along the optical axis; millimetres; pixel
// centres at integer coordinates (OpenCV's convention).
#include <Eigen/Core>
#include <string>
#include <vector>

namespace wb::vision {

struct CameraIntrinsics {
  Eigen::Matrix3d K = Eigen::Matrix3d::Identity();  // camera_matrix: fx 0 cx; 0 fy cy; 0 0 1
  std::vector<double> distortion;                   // empty, 4, 5 or 8 coefficients
  int width = 0, height = 0;                        // image_width, image_height (px)
  double depth_scale_mm = 1.0;                      // depth image value * scale = depth in mm

  double fx() const { return K(0, 0); }
  double fy() const { return K(1, 1); }
  double cx() const { return K(0, 2); }
  double cy() const { return K(1, 2); }
  bool hasDistortion() const;

  // Pixel of a camera-frame point (z > 0), distortion applied as cv::projectPoints does.
  Eigen::Vector2d project(const Eigen::Vector3d& p) const;
  // The camera-frame point seen at pixel (u, v) at depth z (mm along the optical
  // axis, as depth cameras report it), distortion removed (iteratively, as
  // cv::undistortPoints does).
  Eigen::Vector3d backProject(double u, double v, double depthMm) const;
  // The unit viewing ray through pixel (u, v).
  Eigen::Vector3d ray(double u, double v) const;

  // Throws InputError naming `source` when K is not a camera matrix (fx, fy <= 0,
  // non-finite values), the size is not positive, or the distortion count is not 0/4/5/8.
  void validate(const std::string& source) const;
};

}  // namespace wb::vision
