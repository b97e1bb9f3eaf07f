#pragma once
// Edge chains (seed 001 §4.1(3), Eq. 11): edge pixels A and B are linked when
//   |x_A - x_B| <= link_dx_px, |y_A - y_B| <= link_dy_px and
//   |d_A - d_B| < link_angle_deg (gradient directions, modulo 360),
// with seed 001's 2 px, 2 px, 60 deg. Eq. 11 prints "<"; we read the position
// thresholds as "<=", so that a chain bridges a one-pixel gap (two pixels
// apart) but not a gap of two or more. A chain is an ordered walk from one
// end: each step goes to the nearest linked pixel not yet taken. Chains
// shorter than min_length_px, and edge pixels outside the ROI, are dropped.
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "algorithms/vision/edges.h"

namespace wb::vision {

struct ChainOptions {
  int link_dx_px = 2;          // seed 001: Delta_a = 2
  int link_dy_px = 2;          // Delta_b = 2
  double link_angle_deg = 60;  // Delta_d = 60 deg
  int min_length_px = 30;
  cv::Rect roi;  // empty = the whole image
};

struct EdgeChain {
  std::vector<cv::Point> pixels;     // in order along the chain
  std::vector<float> direction_deg;  // gradient direction of each pixel
  std::size_t length() const { return pixels.size(); }
};

// Chains of `edges` (CV_8U, non-zero = edge) with gradient directions
// `direction_deg` (CV_32F, degrees), longest first.
std::vector<EdgeChain> linkEdgeChains(const cv::Mat& edges, const cv::Mat& direction_deg, const ChainOptions& options);

// The region of interest by seed 004's grey-level rule (§3.1.2): in an image
// taken at high exposure the plates saturate while the seam stays dark; the
// image binarised below `threshold` (the paper's tau = 80), of its 8-connected
// dark regions the one spanning the longest distance (its bounding box's
// diagonal) is the seam's, and its bounding box grown by `margin_px` on each
// side (clipped to the image) is the ROI. `within` (empty: the whole image)
// bounds the search, as the paper's right half of the left image. Throws
// InputError naming `source` when no pixel is darker than the threshold.
// Seed 004's threshold tau, and the margin round the dark region (the seam's edges lie beside it) that
// `seam --roi grey` and the seam page use.
constexpr double kDarkRoiThreshold = 80;
constexpr int kDarkRoiMarginPx = 10;
cv::Rect darkRegionRoi(const cv::Mat& image, double threshold, int margin_px, const std::string& source,
                       cv::Rect within = {});

}  // namespace wb::vision
