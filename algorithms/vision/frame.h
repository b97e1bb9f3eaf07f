#pragma once
// One capture of a structured-light 3-D camera (DESIGN §4.1): an image and an
// organised point map of the same size, pixel for pixel, with the intrinsics.
// Files: NAME.png (8/16-bit grey or colour), NAME.pcd organised (or a depth
// image NAME_depth.png / .tiff) and NAME.yaml (OpenCV FileStorage).
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <opencv2/core.hpp>
#include <string>

#include "algorithms/vision/camera_intrinsics.h"

namespace wb::vision {

struct Frame {
  cv::Mat image;                          // CV_8UC1, CV_16UC1 or CV_8UC3 (BGR), intrinsics.width x height
  pcl::PointCloud<pcl::PointXYZ> points;  // organised: width x height as the image, NaN where nothing was seen; mm
  CameraIntrinsics intrinsics;
  std::string source;  // for messages
};

}  // namespace wb::vision
