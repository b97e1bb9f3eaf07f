#pragma once
// Edge pixels of a grey image (seed 001 §4.1(2), the "improved Canny"):
// Gaussian smoothing, Sobel gradients (Eq. 8), magnitude (Eq. 9) and
// direction (Eq. 10), non-maximum suppression with the gradient direction
// reduced to two classes (horizontal when |gx| >= |gy|, else vertical), and
// hysteresis between a lower and an upper gradient threshold over
// 8-neighbours. cv::Canny (four direction classes) stays as the comparison.
#include <opencv2/core.hpp>

namespace wb::vision {

struct EdgeOptions {
  double sigma_px = 1.0;     // Gaussian smoothing; 0 = none
  double low_gradient = 10;  // hysteresis thresholds on the Sobel magnitude (seed 001: [10, 20])
  double high_gradient = 20;
};

struct EdgeMap {
  cv::Mat gx, gy;         // CV_32F Sobel gradients of the smoothed image (grey values 0-255)
  cv::Mat magnitude;      // CV_32F, sqrt(gx^2 + gy^2)
  cv::Mat direction_deg;  // CV_32F, atan2(gy, gx) in [0, 360): the way the grey value rises
  cv::Mat edges;          // CV_8U, 255 on edge pixels
};

// Grey values as CV_32F in 0-255 (16-bit images scaled by 1/257, colour to grey).
cv::Mat greyFloat(const cv::Mat& image);
// Gradients and magnitude of an image already smoothed (CV_32F); detectEdges adds the directions.
void sobelGradients(const cv::Mat& smoothed, EdgeMap& map);
// 255 where the magnitude is a maximum across the edge in its direction class:
// larger than the neighbour before and not smaller than the one after
// (cv::Canny's tie rule, so that a two-pixel plateau gives one pixel).
// Pixels under `floor` are skipped (detectEdges passes the lower threshold: hysteresis would drop them).
cv::Mat suppressNonMaxima(const cv::Mat& gx, const cv::Mat& gy, const cv::Mat& magnitude, float floor = 0);
// Candidates at or above `high`, and those at or above `low` 8-connected to them.
cv::Mat hysteresis(const cv::Mat& candidates, const cv::Mat& magnitude, double low, double high);

EdgeMap detectEdges(const cv::Mat& image, const EdgeOptions& options);
// detectEdges in its two halves: the gradients (grey values, smoothing, Sobel, magnitude; `edges` and
// `direction_deg` empty), which a change of the thresholds alone leaves as they were, and the edges and their
// directions from them (non-maximum suppression, hysteresis). detectEdges(image, o) is
// edgesFromGradients(edgeGradients(image, o.sigma_px), o.low_gradient, o.high_gradient).
EdgeMap edgeGradients(const cv::Mat& image, double sigma_px);
EdgeMap edgesFromGradients(const EdgeMap& gradients, double low, double high);
// The comparison method: cv::Canny (L2 magnitude, 3x3 Sobel) on the same smoothed image and thresholds.
cv::Mat cannyEdges(const cv::Mat& image, const EdgeOptions& options);

}  // namespace wb::vision
