#pragma once
// Reading and writing frames, stereo pairs and their calibration files
// (DESIGN §4.1), to the cloud readers' standard: every error is an InputError
// "<file>: <what is wrong>" on one line, and a writer leaves either all of its
// files or none.
//
// Files:
//   intrinsics  NAME.yaml, OpenCV FileStorage: camera_matrix (3x3),
//               distortion_coefficients (0, 4, 5 or 8), image_width,
//               image_height, optional depth_scale_mm (default 1)
//   stereo      stereo.yaml: K1 D1 K2 D2 R T as cv::stereoCalibrate returns
//               them (x_right = R x_left + T, T in mm), image_width, image_height
//   image       PNG (or anything cv::imdecode reads): 8- or 16-bit grey, or
//               8-bit colour (BGR); at most kMaxImagePixels
//   depth       16-bit PNG (value * depth_scale_mm = depth in mm) or 32-bit
//               float TIFF (mm); 0 or NaN = no depth
//   points      organised PCD (WIDTH x HEIGHT = the image's size, NaN = none)
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <string_view>

#include "algorithms/core/cloud.h"
#include "algorithms/vision/camera_intrinsics.h"
#include "algorithms/vision/frame.h"

namespace wb::vision {

// Images larger than this are refused before they are decoded (a few bytes
// of PNG can claim gigapixels).
constexpr std::uint64_t kMaxImagePixels = 100'000'000;

CameraIntrinsics readIntrinsics(const std::string& path);
// The same on text already in memory (YAML, or FileStorage's XML/JSON); `source` names it in messages.
CameraIntrinsics parseIntrinsics(std::string_view text, const std::string& source);
void writeIntrinsics(const CameraIntrinsics& intrinsics, const std::string& path);

// Bouguet's rectification of a pair (cv::stereoRectify), as stereo-calibrate
// writes it beside K1 D1 K2 D2 R T: readers that rectify themselves (the
// stereo seam) need not read it.
struct StereoRectification {
  Eigen::Matrix3d R1 = Eigen::Matrix3d::Identity(), R2 = Eigen::Matrix3d::Identity();  // rectifying rotations
  Eigen::Matrix<double, 3, 4> P1 = Eigen::Matrix<double, 3, 4>::Zero(), P2 = Eigen::Matrix<double, 3, 4>::Zero();
  Eigen::Matrix4d Q = Eigen::Matrix4d::Zero();  // disparity-to-depth
};

struct StereoCalibration {
  CameraIntrinsics left, right;                      // K1 D1 and K2 D2; both of the pair's image size
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();   // right_T_left's rotation
  Eigen::Vector3d T = Eigen::Vector3d::Zero();       // right_T_left's translation, mm
  std::optional<StereoRectification> rectification;  // R1 R2 P1 P2 Q when the file has them (all five)
};
StereoCalibration readStereo(const std::string& path);
StereoCalibration parseStereo(std::string_view text, const std::string& source);
void writeStereo(const StereoCalibration& stereo, const std::string& path);
// The YAML writeStereo writes, for an AtomicFileSet (validated; `path` names it in messages).
std::string stereoText(const StereoCalibration& stereo, const std::string& path);

struct StereoPair {
  cv::Mat left, right;  // as readImage returns them, both of the calibration's size
  StereoCalibration calibration;
  std::string source;  // for messages
};
StereoPair readStereoPair(const std::string& leftPath, const std::string& rightPath, const std::string& stereoPath);
// All three files or none.
void writeStereoPair(const StereoPair& pair, const std::string& leftPath, const std::string& rightPath,
                     const std::string& stereoPath);

// The bytes of `m` encoded as `ext` (".png", ".tiff", ...); InputError naming `path` when OpenCV cannot.
std::string encodeImage(const cv::Mat& m, const std::string& ext, const std::string& path);

// CV_8UC1, CV_16UC1 or CV_8UC3 (BGR; an alpha channel is dropped).
cv::Mat readImage(const std::string& path);
// The same as 8-bit grey (colour converted, 16-bit scaled by 1/257), as target detection takes it.
cv::Mat readGreyImage(const std::string& path);
cv::Mat decodeImage(std::string_view bytes, const std::string& source);

// A depth image as depth in mm (CV_32FC1, NaN where there is no depth).
cv::Mat readDepth(const std::string& path, const CameraIntrinsics& intrinsics);
// The organised point map of a depth image in mm (CV_32FC1; NaN = none),
// through CameraIntrinsics::backProject; the sizes must agree.
pcl::PointCloud<pcl::PointXYZ> depthToPoints(const cv::Mat& depthMm, const CameraIntrinsics& intrinsics,
                                             const std::string& source);

// A frame from its files: the image, an organised PCD or a depth image
// (by extension: .pcd, else a depth image) and the intrinsics; the image,
// the points and the intrinsics' image_width x image_height must agree.
Frame readFrame(const std::string& imagePath, const std::string& cloudOrDepthPath, const std::string& intrinsicsPath);
// PREFIX.png, PREFIX.pcd (organised, binary) and PREFIX.yaml: all or none.
void writeFrame(const std::string& prefix, const Frame& frame);

// The frame's points as a Cloud (NaNs dropped, organised: each point keeps its pixel) and back.
std::shared_ptr<Cloud> frameCloud(const Frame& frame);
pcl::PointCloud<pcl::PointXYZ> organisedPoints(const Cloud& cloud);
// The points of an organised cloud (frameCloud) whose pixel lies inside `roi` and, when `mask` is not
// empty (CV_8UC1, the grid's size; InputError otherwise), where it is non-zero; in the cloud's order.
// An unorganised cloud has none.
Indices roiPointIndices(const Cloud& cloud, const cv::Rect& roi, const cv::Mat& mask = cv::Mat());

}  // namespace wb::vision
