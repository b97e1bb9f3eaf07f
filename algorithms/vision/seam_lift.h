#pragma once
// The mono + depth seam (seed 001 §4.1-4.2): edges, edge chains, lifting the
// chain pixels to 3-D through the frame's organised cloud, and the
// least-squares B-spline (algorithms/planning/trajectory/bspline.h).
//
// Lifting: for each chain pixel a segment of segment_px pixels along its
// gradient, centred on it (seed 001's "segment A"); the organised points under
// the segment make a depth profile across the edge. A depth jump over
// max_step_mm between neighbouring samples is a silhouette, not a seam. The
// profile is fitted by two straight lines (the faces either side of the seam,
// split where the sum of squared residuals is least); their intersection is a
// groove when it lies farther from the camera than the chord and the lines
// turn by at least min_groove_deg, and neither face is seen within
// min_face_angle_deg of the viewing rays (a grazing face places no corner).
// The seam point is
//   default:  that intersection (a fit of the whole profile: sub-pixel, and
//             the noise of one pixel averages out);
//   paper001: the one sample deepest below the chord (one pixel, as read from
//             the depth map).
// A chain is a seam chain when at least min_seam_fraction of its pixels lift
// to a groove (the dark band of a seam has an edge on each side: both lift to
// the same groove). A seam point farther than max_deviation_mm from the median
// of its lifted neighbours along the chain (15 px either side; at least two of
// them) is dropped. Pixels of a seam chain that do not lift (no depth there, or
// no groove) are interpolated along the chain between lifted ones, over at most
// max_interpolated_px, and counted. The points are ordered along the curve; the
// longest run without a gap over max_gap_mm is fitted; the default method then
// drops points farther than three RMS from the curve (at least 0.1 mm) and
// fits once more. With an ROI, edges are computed round it only.
#include <Eigen/Core>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "algorithms/core/params.h"
#include "algorithms/core/progress.h"
#include "algorithms/planning/trajectory/bspline.h"
#include "algorithms/vision/edge_chains.h"
#include "algorithms/vision/edges.h"
#include "algorithms/vision/frame.h"

namespace wb::vision {

enum class SeamMethod { Default, Paper001 };

struct SeamOptions {
  SeamMethod method = SeamMethod::Default;
  EdgeOptions edges;
  ChainOptions chains;
  int segment_px = 30;
  double max_step_mm = 2;
  double min_groove_deg = 10;
  double min_face_angle_deg = 15;
  double min_seam_fraction = 0.3;
  int max_interpolated_px = 20;
  double max_deviation_mm = 0.5;
  double max_gap_mm = 6;
  double spacing_mm = 1;  // of the output points along the curve
  traj::BSplineFitOptions fit;
};

// The seam's parameters (the ROI excepted: it is per image), declared once; the fit's are bsplineFitDecl().
const StageDecl& monoSeamDecl();
// The edge and chain options of validated values of monoSeamDecl(), or of a
// declaration that takes those keys from it (stereoSeamDecl).
void edgeChainOptionsFrom(const nlohmann::json& validated, EdgeOptions& edges, ChainOptions& chains);
SeamOptions seamOptionsFrom(const nlohmann::json& validated, const nlohmann::json& fitValidated);

// The seam point across the edge at pixel p (gradient direction in degrees);
// false when the profile has too few points, a step, or no groove.
bool liftEdgePixel(const Frame& frame, cv::Point p, double direction_deg, const SeamOptions& options,
                   Eigen::Vector3d& seam);

// The edges and edge chains a seam starts from (the first two steps of
// findMonoSeam, and the GUI's live preview of them): with an ROI, edges are
// computed on `crop`, the ROI grown by a margin that keeps the smoothing and
// the suppression at the ROI's border as on the whole image (hysteresis may
// miss a weak edge tied to a strong one only beyond the margin), and only
// chains inside the ROI are kept.
//
// `previous` (optional): an earlier result on the same image. When its crop and smoothing are this call's, its
// gradients are reused (only the thresholds, the linking or the ROI within the same crop changed: a threshold
// slider moving) and only the suppression, hysteresis and chains are computed again; the result is the same.
struct SeamEdges {
  cv::Rect crop;                  // the part of the image the edges were computed on
  double sigma_px = 0;            // the smoothing of map's gradients
  EdgeMap map;                    // of image(crop)
  std::vector<EdgeChain> chains;  // longest first, in the whole image's pixels
  bool reused_gradients = false;  // taken from `previous`
  double edges_ms = 0, chains_ms = 0;
};
SeamEdges findSeamEdges(const cv::Mat& image, const EdgeOptions& edges, const ChainOptions& chains,
                        const SeamEdges* previous = nullptr);

struct MonoSeam {
  std::vector<EdgeChain> chains;     // the seam chains
  std::size_t candidate_chains = 0;  // chains in the ROI before the seam test
  // The chains in the ROI that failed the seam test, and how many of each one's pixels lifted to a groove
  // (a seam chain needs min_seam_fraction of them, and at least 2).
  std::vector<EdgeChain> rejected_chains;
  std::vector<std::size_t> rejected_groove_px;
  std::vector<Eigen::Vector3d> lifted;  // the seam chains' points (mm, camera frame), before the fit
  std::size_t interpolated = 0;         // of which interpolated along a chain
  std::size_t rejected = 0;             // dropped by the default method's refit
  traj::BSplineFit fit;
  std::vector<Eigen::Vector3d> fitted;  // the points the curve was fitted to, in order (fit.parameters are theirs)
  double length_mm = 0;
  std::vector<Eigen::Vector3d> points;  // at equal arc length along the curve, spacing_mm apart
  std::map<std::string, double> timing_ms;
};

// Throws InputError naming `source` when no seam chain is found (in the ROI).
// Reports progress over the chains and the fit; Cancelled when `progress` is cancelled.
MonoSeam findMonoSeam(const Frame& frame, const SeamOptions& options, const std::string& source,
                      Progress& progress = Progress::none());

}  // namespace wb::vision
