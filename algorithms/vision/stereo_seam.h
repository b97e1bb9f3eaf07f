#pragma once
// The seam from a stereo pair (seed 004 §3.1-3.4): rectification (OpenCV's
// Bouguet, cv::stereoRectify), edge chains on the rectified left image
// (edges.h, edge_chains.h), sparse matching of the chain pixels along their
// rows of the rectified right image, triangulation, point filtering, the
// least-squares B-spline (planning/trajectory/bspline.h).
//
// Seam chains: a narrow seam is a dark line between two bright faces; its two
// edges each lie beside the line's minimum. An edge pixel is beside the line
// when the row's grey minimum within line_width_px / 2 of it (not at the end of
// that search) rises on both sides by at least min_line_contrast within
// line_width_px; only those edge pixels are chained (a plate's border, dark on
// one side only, is not, and so cannot join the seam's edges where they meet).
//
// Matching (Eq. 7, OpenCV's TM_CCOEFF_NORMED): the zero-mean NCC of the left window (ncc_window_px
// square) centred on the chain pixel against the right window at x - d on
// the same row, for every d of the disparity range that min_depth_mm and
// max_depth_mm give (d = f b / Z, rectified f and b); winner takes all, a
// score under min_ncc is no match, the right pixel's own best match back in
// the left image must lie within lr_tolerance_px (left-right consistency),
// and a parabola through the scores at d-1, d, d+1 gives the sub-pixel
// disparity. Then
//   paper004: seed 004's rules: of the pixels of one chain adjacent on one
//             row only the lowest cost is kept, and matches are taken in order
//             of cost, each right pixel once (a later one on a taken pixel is
//             dropped); the chain pixel itself is triangulated;
//   default:  a match farther than max_disparity_dev_px from the median
//             disparity of its matched neighbours along the chain (15 either
//             side) is dropped, and the point triangulated is the dark line's
//             centre on the row (sub-pixel, a parabola through the grey
//             minimum) with the edge pixel's disparity, so that both edges
//             of the seam give points on its middle.
// Triangulation (Eqs. 4-6) through the rectified Q, then back into the left
// camera's own frame (R1^T). Points farther than max_deviation_mm from the
// median of their neighbours along the chain (15 either side) are dropped, the
// rest ordered along the curve, the longest run without a gap over max_gap_mm
// fitted; the default method drops points farther than three RMS from the
// curve (at least 0.1 mm) and fits once more. Output points at equal arc
// length, spacing_mm apart, in the left camera's frame (mm).
#include <Eigen/Core>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "algorithms/core/params.h"
#include "algorithms/planning/trajectory/bspline.h"
#include "algorithms/vision/edge_chains.h"
#include "algorithms/vision/edges.h"
#include "algorithms/vision/frame_io.h"

namespace wb::vision {

enum class StereoSeamMethod { Default, Paper004 };

struct StereoSeamOptions {
  StereoSeamMethod method = StereoSeamMethod::Default;
  EdgeOptions edges;
  ChainOptions chains;  // chains.roi: in the (original) left image; empty = all of it
  double min_depth_mm = 150;
  double max_depth_mm = 1500;
  int ncc_window_px = 15;
  double min_ncc = 0.6;
  double lr_tolerance_px = 1;
  int line_width_px = 8;
  double min_line_contrast = 15;
  double max_disparity_dev_px = 1;
  double max_deviation_mm = 0.5;
  double max_gap_mm = 6;
  double spacing_mm = 1;
  traj::BSplineFitOptions fit;
};

// The stereo seam's parameters (the ROI excepted), declared once; the fit's are bsplineFitDecl().
const StageDecl& stereoSeamDecl();
StereoSeamOptions stereoSeamOptionsFrom(const nlohmann::json& validated, const nlohmann::json& fitValidated);

struct Rectification {
  cv::Mat R1, R2, P1, P2, Q;  // cv::stereoRectify's, CV_64F
  cv::Mat map1x, map1y, map2x, map2y;
  double focal_px = 0, baseline_mm = 0, doffs_px = 0;  // d = focal b / Z + doffs
};
// Throws InputError naming `source` when the pair cannot be rectified for
// matching along rows (zero baseline, a mostly vertical baseline, the right
// camera on the left).
Rectification rectifyStereo(const StereoCalibration& calibration, cv::Size size, const std::string& source);

// Eq. 7: the NCC of the (2 half + 1)^2 window of `left` centred on p against
// the window of `right` centred on (p.x - d, p.y), for d = dmin..dmax (index
// d - dmin); NaN where a window leaves the image or has no contrast. CV_32F images.
std::vector<float> nccAlongRow(const cv::Mat& left, const cv::Mat& right, cv::Point p, int dmin, int dmax, int half);

// A rectified left pixel (u, v) with disparity d, through Q, in the rectified left frame (mm).
Eigen::Vector3d triangulateRectified(const cv::Mat& Q, double u, double v, double d);

struct StereoSeam {
  std::vector<EdgeChain> chains;     // the seam chains (rectified left image pixels)
  std::size_t candidate_chains = 0;  // chains in the ROI before the seam test
  std::size_t candidates = 0;        // seam chain pixels matched
  std::size_t matches = 0;           // accepted matches
  std::size_t rejected = 0;          // points dropped by the filters and the refit
  int min_disparity_px = 0, max_disparity_px = 0;
  std::vector<Eigen::Vector3d> triangulated;  // left camera frame, before the fit
  traj::BSplineFit fit;
  std::vector<Eigen::Vector3d> fitted;  // the points the curve was fitted to, in order (fit.parameters are theirs)
  double length_mm = 0;
  std::vector<Eigen::Vector3d> points;  // left camera frame, equal arc length, spacing_mm apart
  std::map<std::string, double> timing_ms;
};

// Throws InputError naming `source` (no chain or no seam in the ROI, too few matches) or
// `calibrationSource` (not rectifiable; empty = `source`).
StereoSeam findStereoSeam(const StereoPair& pair, const StereoSeamOptions& options, const std::string& source,
                          const std::string& calibrationSource = "");

}  // namespace wb::vision
