#pragma once
// A calibration board drawn at a known scale and rendered through a pinhole
// camera at a known pose (a homography of the drawing, area-averaged and
// slightly blurred as a lens would): the truth behind the target tests of
// hand-eye and stereo calibration.
#include <Eigen/Geometry>
#include <cmath>
#include <opencv2/aruco/charuco.hpp>
#include <opencv2/imgproc.hpp>

#include "calibration/target/grid_target.h"

namespace wb::calib {

// A drawn board and how its pixels map to target coordinates (mm):
// X = (u - margin) * mm_per_px, Y = y0 + y_sign * (v - margin) * mm_per_px.
struct Board {
  cv::Mat image;
  double margin = 0, mm_per_px = 1, y0 = 0, y_sign = 1;
};

inline Board drawBoard(const GridSpec& s, int px) {
  Board b;
  b.margin = px;
  b.mm_per_px = s.pitch_mm / px;
  auto dot = [&](cv::Mat& img, double x, double y, double r) {
    cv::circle(img, cv::Point(static_cast<int>(std::lround(x * 16)), static_cast<int>(std::lround(y * 16))),
               static_cast<int>(std::lround(r * 16)), cv::Scalar(0), cv::FILLED, cv::LINE_AA, 4);
  };
  switch (s.kind) {
    case GridKind::kChessboard: {
      b.image = cv::Mat((s.rows + 3) * px, (s.cols + 3) * px, CV_8U, cv::Scalar(255));
      for (int i = 0; i <= s.rows; ++i)
        for (int j = 0; j <= s.cols; ++j)
          if ((i + j) % 2 == 0) b.image(cv::Rect(px / 2 + j * px, px / 2 + i * px, px, px)).setTo(0);
      b.margin = 1.5 * px;  // inner corner (0,0) sits one square in from the board edge
      break;
    }
    case GridKind::kCircles:
    case GridKind::kModifiedCircles: {
      b.image = cv::Mat((s.rows + 1) * px, (s.cols + 1) * px, CV_8U, cv::Scalar(255));
      for (int r = 0; r < s.rows; ++r)
        for (int c = 0; c < s.cols; ++c) {
          const bool big = s.kind == GridKind::kModifiedCircles && r == s.rows - 1 && c == 0;
          dot(b.image, px + c * px, px + r * px, big ? 0.45 * px : 0.22 * px);
        }
      if (s.kind == GridKind::kModifiedCircles) {
        // industrial_calibration's frame: origin at the large dot (bottom left), y up the page.
        b.y0 = (s.rows - 1) * s.pitch_mm;
        b.y_sign = -1;
      }
      break;
    }
    case GridKind::kAsymmetricCircles: {
      b.image = cv::Mat((s.rows + 1) * px, (2 * s.cols + 1) * px, CV_8U, cv::Scalar(255));
      for (int r = 0; r < s.rows; ++r)
        for (int c = 0; c < s.cols; ++c) dot(b.image, px + (2 * c + r % 2) * px, px + r * px, 0.3 * px);
      break;
    }
    case GridKind::kCharuco: {
      auto dict = cv::aruco::getPredefinedDictionary(cv::aruco::DICT_6X6_250);
      auto board = cv::aruco::CharucoBoard::create(s.cols, s.rows, static_cast<float>(s.pitch_mm),
                                                   static_cast<float>(s.marker_mm), dict);
      board->draw(cv::Size(s.cols * px + 2 * px, s.rows * px + 2 * px), b.image, px, 1);
      break;
    }
  }
  return b;
}

inline cv::Mat render(const Board& b, const Intrinsics& k, const Eigen::Isometry3d& camera_T_target,
                      cv::Size size = cv::Size(1280, 960)) {
  Eigen::Matrix3d A;  // board pixel -> target (X, Y, 1)
  A << b.mm_per_px, 0, -b.margin * b.mm_per_px, 0, b.y_sign * b.mm_per_px, b.y0 - b.y_sign * b.margin * b.mm_per_px, 0,
      0, 1;
  Eigen::Matrix3d K;
  K << k.fx, 0, k.cx, 0, k.fy, k.cy, 0, 0, 1;
  Eigen::Matrix3d Rt;
  Rt.col(0) = camera_T_target.linear().col(0);
  Rt.col(1) = camera_T_target.linear().col(1);
  Rt.col(2) = camera_T_target.translation();
  const Eigen::Matrix3d H = K * Rt * A;
  cv::Mat Hcv(3, 3, CV_64F);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) Hcv.at<double>(r, c) = H(r, c);
  cv::Mat out;
  cv::warpPerspective(b.image, out, Hcv, size, cv::INTER_AREA, cv::BORDER_CONSTANT, cv::Scalar(150));
  cv::GaussianBlur(out, out, cv::Size(3, 3), 0.6);
  return out;
}

}  // namespace wb::calib
