#pragma once
// What follows a weld segmentation mask (seed 003 §2.1.3, §2.2.1): the mask
// (CV_8UC1, 0 = background, non-zero = weld) is thinned by Zhang-Suen to a
// one-pixel skeleton; the skeleton's main path (the longest geodesic path of
// its largest 8-connected component: two Dijkstra sweeps over the pixel graph,
// steps of 1 and sqrt(2) px) drops the spurs and side branches; the path is
// smoothed and sampled at equal arc length; each sample takes the median depth
// of its 3x3 neighbourhood in the frame's organised cloud and is
// back-projected through the intrinsics.
//
// Smoothing, `method`:
//   default:  a least-squares cubic B-spline (planning/trajectory/bspline.h)
//             through the path resampled every pixel, one control point per
//             kDefaultControlSpacingPx of path (at least 4): it follows S-shaped
//             and long curved seams;
//   paper003: seed 003's one cubic polynomial x(u), y(u) over the normalised arc
//             length u in [0, 1] of the K equally spaced samples, least squares
//             with the regulariser lambda * integral |P''(t)|^2 dt (lambda = 0.1,
//             seed 003 §2.2.1) over the paper's parameter t = 1..K, that is
//             lambda / (K - 1)^3 * integral_0^1 |P''(u)|^2 du. (Taken over u with
//             lambda = 0.1 on pixel coordinates it flattened a gentle arc by 2 px
//             RMS; over t it hardly acts.) One global cubic cannot follow an S
//             curve.
// Either way the output samples are at equal arc length along the smoothed
// curve, from its start to its end.
//
// Thinning (zhangSuenThinningSparse: ximgproc's result, faster) works on the
// mask's bounding box with a one-pixel empty border, not on the whole image.
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Core>
#include <map>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "algorithms/core/params.h"
#include "algorithms/vision/frame.h"

namespace wb::vision {

enum class SkeletonSmoothing { Default, Paper003 };

constexpr double kDefaultControlSpacingPx = 40;  // path length per B-spline control point (default method)
constexpr double kPaper003Lambda = 0.1;          // seed 003 §2.2.1's regulariser

struct WeldSkeletonOptions {
  int samples = 100;  // seed 003: 100 points
  SkeletonSmoothing method = SkeletonSmoothing::Default;
  double min_path_px = 20;  // a shorter main path is refused
};

// The parameters declared once (type weld_skeleton) and the options of validated values.
const StageDecl& weldSkeletonDecl();
WeldSkeletonOptions weldSkeletonOptionsFrom(const nlohmann::json& validated);

// cv::ximgproc::thinning (Zhang-Suen) of a CV_8UC1 mask; the result is 0/255.
// Throws InputError naming `source` for an empty mask or another type.
cv::Mat zhangSuenThinning(const cv::Mat& mask, const std::string& source = "mask");
// The same thinning, pixel for pixel the same result (OpenCV's sub-iterations
// and stopping rule; the image's outermost rows and columns are never removed,
// as there), but visiting only the foreground pixels instead of every pixel of
// the image in each sub-iteration: ximgproc took 86 ms on the 1320 x 730 box
// of a 12 px band, this 1-2 ms. extractWeldSkeleton uses it.
cv::Mat zhangSuenThinningSparse(const cv::Mat& mask, const std::string& source = "mask");

// The longest geodesic path (8-neighbours, steps 1 and sqrt(2)) of the
// largest 8-connected component (most pixels) of a one-pixel skeleton
// (CV_8UC1, non-zero = set), end to end, in pixel order. Found by two sweeps
// (the farthest pixel from any pixel, then the farthest from that one): exact
// on a tree, close to the longest simple path where the skeleton has loops.
// Empty when the skeleton is empty. `length_px` gets the path's length.
std::vector<cv::Point> skeletonMainPath(const cv::Mat& skeleton, double* length_px = nullptr);

// Length of the polyline through the points.
double polylineLength(const std::vector<cv::Point2d>& polyline);
// `count` points (>= 2) at equal path length along the polyline, the first and
// last at its ends, by linear interpolation between its vertices. A polyline
// of one point (or of zero length) gives `count` copies of its first point.
std::vector<cv::Point2d> resampleEqualLength(const std::vector<cv::Point2d>& polyline, int count);

// The smoothed main path sampled at `count` points of equal arc length (see
// the method above). `path` is in order, at least 2 points long.
std::vector<cv::Point2d> smoothPath(const std::vector<cv::Point2d>& path, int count, SkeletonSmoothing method);
// Seed 003's cubic: coefficients [a0 a1 a2 a3] of x(u) = a0 u^3 + a1 u^2 + a2 u + a3
// (and of y(u)) minimising sum_i |P(u_i) - p_i|^2 + lambda integral_0^1 |P''(u)|^2 du.
void fitCubicArcLength(const std::vector<cv::Point2d>& points, const std::vector<double>& u, double lambda,
                       Eigen::Vector4d& ax, Eigen::Vector4d& ay);

// The median of the valid depths (finite z > 0) among the 3x3 pixels round
// (u, v) rounded to the nearest pixel, those inside the cloud only; with an
// even count the mean of the two middle values. NaN when none is valid or the
// cloud is not organised.
double medianDepth3x3(const pcl::PointCloud<pcl::PointXYZ>& organised, double u, double v);

struct WeldSkeleton {
  std::size_t skeleton_px = 0;              // pixels of the thinned mask
  std::vector<cv::Point> path;              // the main path, end to end
  double path_length_px = 0;                // its length
  std::vector<cv::Point2d> samples;         // smoothed, at equal arc length (px)
  std::vector<Eigen::Vector3d> points;      // the samples with a depth, back-projected (mm, camera frame)
  std::vector<std::size_t> point_sample;    // index into samples of each point
  std::size_t no_depth = 0;                 // samples without a valid depth (dropped)
  std::map<std::string, double> timing_ms;  // thinning, main_path, sampling, lifting (wall clock)
};

// The whole step. `frame` may be null (2-D only); otherwise its organised
// cloud must have the mask's size. Throws InputError naming `source` for a bad
// mask, a cloud of another size, or "the mask has no skeleton longer than N px".
WeldSkeleton extractWeldSkeleton(const cv::Mat& mask, const Frame* frame, const WeldSkeletonOptions& options,
                                 const std::string& source = "mask");

}  // namespace wb::vision
