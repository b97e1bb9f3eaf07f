#include "calibration/stereo/stereo_calibration.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>  // after Eigen (opencv issue 17366)
#include <opencv2/imgproc.hpp>

#include "algorithms/core/error.h"

namespace wb::calib {

namespace {

vision::CameraIntrinsics visionCamera(const cv::Mat& K, const cv::Mat& D, int width, int height) {
  vision::CameraIntrinsics c;
  cv::cv2eigen(K, c.K);
  cv::Mat d;
  D.convertTo(d, CV_64F);
  c.distortion.assign(d.ptr<double>(), d.ptr<double>() + d.total());
  c.width = width, c.height = height;
  return c;
}

// The points both detections hold (by object point: a ChArUco board may show
// different corners to each camera), in the left detection's order.
void commonPoints(const TargetDetection& l, const TargetDetection& r, std::vector<cv::Point3f>& obj,
                  std::vector<cv::Point2f>& left, std::vector<cv::Point2f>& right) {
  std::map<std::tuple<long, long, long>, std::size_t> inRight;
  auto key = [](const Eigen::Vector3d& p) {
    return std::make_tuple(std::lround(p.x() * 1e4), std::lround(p.y() * 1e4), std::lround(p.z() * 1e4));
  };
  for (std::size_t i = 0; i < r.object_points.size(); ++i) inRight[key(r.object_points[i])] = i;
  for (std::size_t i = 0; i < l.object_points.size(); ++i) {
    const auto it = inRight.find(key(l.object_points[i]));
    if (it == inRight.end()) continue;
    const Eigen::Vector3d& p = l.object_points[i];
    obj.emplace_back(float(p.x()), float(p.y()), float(p.z()));
    left.emplace_back(float(l.image_points[i].x()), float(l.image_points[i].y()));
    right.emplace_back(float(r.image_points[it->second].x()), float(r.image_points[it->second].y()));
  }
}

std::string targetName(const GridSpec& g) {
  return gridKindName(g.kind) + " " + std::to_string(g.rows) + "x" + std::to_string(g.cols);
}

}  // namespace

StereoCalibrationResult calibrateStereoFromDetections(const std::vector<TargetDetection>& left,
                                                      const std::vector<TargetDetection>& right, int width, int height,
                                                      const std::string& source, Progress& progress) {
  if (left.size() != right.size())
    throwInput(source,
               std::to_string(left.size()) + " left views but " + std::to_string(right.size()) + " right views");
  std::vector<std::vector<cv::Point3f>> obj;
  std::vector<std::vector<cv::Point2f>> imgL, imgR;
  for (std::size_t v = 0; v < left.size(); ++v) {
    obj.emplace_back(), imgL.emplace_back(), imgR.emplace_back();
    commonPoints(left[v], right[v], obj.back(), imgL.back(), imgR.back());
    if (obj.back().size() < 6)
      throwInput(source, "pair " + std::to_string(v + 1) + ": the two images share only " +
                             std::to_string(obj.back().size()) + " target points (at least 6 are needed)");
  }
  if (int(obj.size()) < kMinStereoPairs)
    throwInput(source, "stereo calibration needs at least " + std::to_string(kMinStereoPairs) +
                           " pairs with the target in both images (got " + std::to_string(obj.size()) + ")");
  StereoCalibrationResult out;
  progress.setStep("camera intrinsics");
  std::vector<TargetDetection> l2, r2;  // the common points only, as each camera's own calibration sees them
  for (std::size_t v = 0; v < obj.size(); ++v) {
    TargetDetection a, b;
    for (std::size_t i = 0; i < obj[v].size(); ++i) {
      const Eigen::Vector3d p(obj[v][i].x, obj[v][i].y, obj[v][i].z);
      a.object_points.push_back(p), b.object_points.push_back(p);
      a.image_points.emplace_back(imgL[v][i].x, imgL[v][i].y);
      b.image_points.emplace_back(imgR[v][i].x, imgR[v][i].y);
    }
    l2.push_back(std::move(a)), r2.push_back(std::move(b));
  }
  const Intrinsics kl = calibrateIntrinsics(l2, width, height, &out.left_intrinsics_rms_px);
  progress.setProgress(0.3);
  progress.checkCancelled();
  const Intrinsics kr = calibrateIntrinsics(r2, width, height, &out.right_intrinsics_rms_px);
  progress.setProgress(0.6);
  progress.checkCancelled();

  progress.setStep("stereo pair");
  cv::Mat K1 = cameraMatrix(kl), D1 = distCoeffs(kl), K2 = cameraMatrix(kr), D2 = distCoeffs(kr);
  cv::Mat R, T, E, F, perView;
  const cv::Size size(width, height);
  const cv::TermCriteria criteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 200, 1e-12);
  // The pair with each camera's own intrinsics fixed, then everything refined
  // together from there: the joint problem alone can trade focal length for
  // baseline when it starts far away.
  cv::stereoCalibrate(obj, imgL, imgR, K1, D1, K2, D2, size, R, T, E, F, perView, cv::CALIB_FIX_INTRINSIC, criteria);
  progress.setProgress(0.8);
  progress.checkCancelled();
  out.rms_px = cv::stereoCalibrate(obj, imgL, imgR, K1, D1, K2, D2, size, R, T, E, F, perView,
                                   cv::CALIB_USE_INTRINSIC_GUESS | cv::CALIB_FIX_K3, criteria);
  if (!std::isfinite(out.rms_px) || cv::norm(T) <= 0)
    throwInput(source, "the stereo calibration did not converge (check the grid's size and pitch)");

  out.stereo.left = visionCamera(K1, D1, width, height);
  out.stereo.right = visionCamera(K2, D2, width, height);
  cv::cv2eigen(R, out.stereo.R);
  cv::cv2eigen(T, out.stereo.T);
  cv::Mat R1, R2, P1, P2, Q;
  cv::stereoRectify(K1, D1, K2, D2, size, R, T, R1, R2, P1, P2, Q, cv::CALIB_ZERO_DISPARITY, 0);
  vision::StereoRectification rect;
  cv::cv2eigen(R1, rect.R1), cv::cv2eigen(R2, rect.R2);
  cv::cv2eigen(P1, rect.P1), cv::cv2eigen(P2, rect.P2);
  cv::cv2eigen(Q, rect.Q);
  out.stereo.rectification = rect;
  for (int v = 0; v < perView.rows; ++v) {
    StereoViewError e;
    e.left_rms_px = perView.at<double>(v, 0);
    e.right_rms_px = perView.at<double>(v, 1);
    out.per_view.push_back(e);
  }
  if (out.rms_px > 1.0)
    out.warnings.push_back("the reprojection RMS is " + std::to_string(out.rms_px).substr(0, 5) +
                           " px: check the grid's size and pitch and that the lists pair the same moments");
  progress.setProgress(1.0);
  return out;
}

StereoCalibrationResult calibrateStereoFromImages(const std::vector<std::string>& left,
                                                  const std::vector<std::string>& right, const GridSpec& grid,
                                                  bool skip_undetected, const std::string& source, Progress& progress) {
  if (left.size() != right.size())
    throwInput(source, "the left list has " + std::to_string(left.size()) + " images but the right list " +
                           std::to_string(right.size()) + "; they must pair line by line");
  progress.setStep("finding the target");
  std::vector<TargetDetection> dl, dr;
  std::vector<std::size_t> used;
  std::vector<std::string> skipped;
  int width = 0, height = 0;
  const std::size_t n = left.size();
  for (std::size_t i = 0; i < n; ++i) {
    progress.checkCancelled();
    std::optional<TargetDetection> found[2];
    std::string missing;
    for (int side = 0; side < 2; ++side) {
      const std::string& path = side == 0 ? left[i] : right[i];
      // Size-checked before decoding (a small PNG can claim gigapixels).
      const cv::Mat image = vision::readGreyImage(path);
      if (width == 0) {
        width = image.cols, height = image.rows;
      } else if (image.cols != width || image.rows != height) {
        throwInput(path, "is " + std::to_string(image.cols) + "x" + std::to_string(image.rows) +
                             " but the first image is " + std::to_string(width) + "x" + std::to_string(height) +
                             " (both cameras must have one image size)");
      }
      found[side] = detectTarget(image, grid);
      if (!found[side] && missing.empty()) missing = path;
    }
    if (!missing.empty()) {
      const std::string problem = "no " + targetName(grid) + " target found";
      if (!skip_undetected)
        throwInput(missing, problem + " (pair " + std::to_string(i + 1) + " of " + source +
                                "; remove the pair from both lists, or skip pairs without the target)");
      skipped.push_back(left[i] + " + " + right[i] + ": " + problem + " in " + missing);
      continue;
    }
    dl.push_back(*found[0]);
    dr.push_back(*found[1]);
    used.push_back(i);
    progress.setProgress(0.5 * double(i + 1) / double(n));
  }
  if (int(dl.size()) < kMinStereoPairs)
    throwInput(source, "the target was found in both images of " + std::to_string(dl.size()) + " of " +
                           std::to_string(n) + " pairs; stereo calibration needs at least " +
                           std::to_string(kMinStereoPairs));
  SubProgress rest(progress, 0.5, 1.0);
  StereoCalibrationResult out = calibrateStereoFromDetections(dl, dr, width, height, source, rest);
  for (std::size_t v = 0; v < out.per_view.size(); ++v) {
    out.per_view[v].left = left[used[v]];
    out.per_view[v].right = right[used[v]];
  }
  out.skipped = skipped;
  for (const auto& s : skipped) out.warnings.push_back("skipped " + s);
  return out;
}

}  // namespace wb::calib
