#pragma once
// Matching an observed seam to the library's model seams (seed 004 §3.5,
// DESIGN §4.1 `match`): which model it is, where the part lies
// (model_T_observed), and the model's complete path moved onto the part.
//
// default:
//  1. The observed points (in order along the seam) lose their outliers
//     (points off the running median of their neighbours) and get a
//     smoothing B-spline, whose arc length they are sampled on.
//  2. A global start per model: the observation slid along the model's arc
//     length (both directions; round the loop when closed), each offset's
//     rigid transform from the arc-length pairs (Kabsch), the best few
//     offsets kept. Any pose converges; no start near the answer is needed.
//  3. ICP from each start on a subsample, then on every point from the best:
//     point-to-curve (the distance to the model polyline's nearest segment,
//     not to its nearest vertex), Gauss-Newton with Tukey weights (scale from
//     the residuals' median), pairs whose foot falls beyond an open model's
//     ends left out (the observation overhangs), feet followed along the
//     curve from one iteration to the next and checked against the global
//     nearest (PCL's kd-tree) at the end.
//  4. The score: the truncated Dist, mean of min(d^2, inlier_mm^2) over all
//     observed points, so that outliers count as misses, not as huge
//     distances; the lowest wins, a second within ambiguity_margin warns.
// paper004 (for comparison): the observation's centroid moved onto the
// model's, then ICP as seed 004 Eqs. 16-25 give it: for every model point
// its nearest observed point (kd-tree), pairs beyond pair_distance_mm
// dropped (s_ij = 0), centroids, SVD with R = V U^T and det = +1 (the
// printed Eq. 24 R = Lambda V^T is not a rotation), until the mean squared
// pair error is below tolerance or stops falling, or max_iterations; the
// model with the smallest Dist (Eq. 26, nearest model point, every observed
// point) is chosen.
#include <Eigen/Geometry>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "algorithms/core/params.h"
#include "algorithms/core/progress.h"
#include "algorithms/planning/plan.h"
#include "algorithms/planning/seam_model_library.h"

namespace wb {

const StageDecl& seamMatcherDecl();
nlohmann::json seamMatcherPaperPreset();  // method paper004 and its values

// to_T_from minimising sum w_i |R from_i + t - to_i|^2 (seed 004 Eqs.
// 19-25): the weighted centroids, H = sum w_i (from_i - cf)(to_i - ct)^T =
// U S V^T, R = V diag(1, 1, det(V U^T)) U^T. `reflected` (optional) is set
// when the unconstrained optimum was a reflection (det(V U^T) < 0) and the
// sign fix applied. Needs >= 3 pairs with weight > 0 (fewer: identity).
Eigen::Isometry3d rigidTransformSvd(const std::vector<Eigen::Vector3d>& from, const std::vector<Eigen::Vector3d>& to,
                                    const std::vector<double>* weights = nullptr, bool* reflected = nullptr);

// Seed 004's Dist (Eq. 26): the mean over `observed` of the squared
// distance to the nearest point of `model` (a point set).
double seamDist(const std::vector<Eigen::Vector3d>& model, const std::vector<Eigen::Vector3d>& observed);

struct SeamModelScore {
  std::string name;
  double score = 0;         // what chose the model (default: the truncated Dist; paper004: Dist)
  double dist_mm2 = 0;      // Eq. 26 against the model curve, every observed point
  double rms_mm = 0;        // of the inliers
  std::size_t inliers = 0;  // observed points within inlier_mm of the model
  double inlier_fraction = 0;
  double coverage = 0;  // the share of the model's length that inliers' feet cover
  int iterations = 0;
  // Refined on every point; false: a model far from the best, placed and
  // scored on the subsample (inliers scaled to the whole observation).
  bool refined = true;
  Eigen::Isometry3d model_T_observed = Eigen::Isometry3d::Identity();
};

struct SeamMatchResult {
  std::string method;
  std::size_t observed_points = 0;
  std::size_t outliers_removed = 0;    // default: points dropped before the start (step 1)
  std::vector<SeamModelScore> scores;  // in library order
  int chosen = -1;                     // index into scores and the library
  std::string model;                   // the chosen model's name
  Eigen::Isometry3d model_T_observed = Eigen::Isometry3d::Identity();
  double rms_mm = 0;
  std::size_t inliers = 0;
  int iterations = 0;
  std::vector<double> residuals_mm;          // per observed point (input order): its distance to the chosen model
  std::vector<PlanPose> path;                // the chosen model's poses in the observed frame
  std::vector<Eigen::Vector3d> model_curve;  // the chosen model's points in the observed frame
  std::vector<std::string> warnings;
  double timing_ms = 0;
};

// Matches `observed` (mm, in order along the seam) against every model.
// InputError naming `source` for fewer than 3 finite points, an empty
// library, or an observation with no extent.
SeamMatchResult matchSeam(const std::vector<Eigen::Vector3d>& observed, const SeamModelLibrary& library,
                          const nlohmann::json& params, const std::string& source, Progress& progress);
nlohmann::json seamMatchResultToJson(const SeamMatchResult& r);
// The chosen model's path as a plan (one weld, the model's process and
// speed, per-pose "v" where the model has them), placed in `frame`.
Plan seamMatchPlan(const SeamMatchResult& r, const SeamModelLibrary& library, const PlanFrame& frame);

}  // namespace wb
