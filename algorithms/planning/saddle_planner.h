#pragma once
// Pipe intersections end to end (seed 001 §4-5, DESIGN §4.1 `saddle`): both
// pipes fitted in the scan, the intersection curve and its kind, the seam
// observed in the cloud (or given), torch frames and the interpolated path.
//
//  1. Pipes: RANSAC cylinders (the ransac_cylinder stage's engine, two models
//     in a row), then a joint refinement: every point goes to the nearer of
//     the two surfaces, the band where they meet (the seam, where a point
//     could be either's) is left out, and each cylinder is refitted on the
//     true point-to-surface distance; three rounds. The pipe that ends at
//     the other (the foot of the axes' common perpendicular lies at one end
//     of its points) is the branch.
//  2. The model curve: pipe_intersection.h (general); `paper001` uses seed
//     001's Eqs. 4-7, for the orthogonal kind only.
//  3. The observed seam, per sample of the model curve: the points within
//     seam_band_mm on each side, their median distance to their own surface
//     moves the seam where the two local surfaces meet; the local normals
//     (the points' plane, corrected by the model's curvature between the
//     patch centre and the seam) give the torch. Or the seam from images
//     (--seam SEAM.csv): each sample moves to the seam's nearest point.
//     Samples the camera did not see keep the model's seam and normals.
//  4. Torch frames (torch_frame.h: Z into the corner, X along the travel;
//     work and travel angles), key frames at equal arc length along a
//     closed cubic B-spline through the seam, `interpolated` poses between
//     neighbouring keys (B-spline positions, Squad orientations), the keys
//     refined until the torch axis turns by no more than max_step_deg
//     between neighbouring poses; the weld runs once round and on by
//     overlap_deg.
#include <Eigen/Geometry>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "algorithms/core/cloud.h"
#include "algorithms/core/params.h"
#include "algorithms/core/progress.h"
#include "algorithms/planning/pipe_intersection.h"
#include "algorithms/planning/plan.h"

namespace wb {

const StageDecl& saddlePlannerDecl();

struct SaddlePipeFit {
  PipeAxis pipe;
  std::size_t inliers = 0;
  double rms_mm = 0;
};

struct SaddlePose {
  PlanPose pose;         // tool centre point, scan frame
  Eigen::Vector3d seam;  // the seam point it is on (pose.p - standoff * axis)
  Eigen::Vector3d axis;  // torch axis, from the wire tip up the torch
  double phi = 0;        // angle round the branch of the nearest model point (rad)
  bool key = false;      // a key frame (else interpolated)
};

struct SaddleResult {
  std::string method;
  SaddlePipeFit main, branch;
  PipeIntersection curve;
  PipeKind kind = PipeKind::Orthogonal;
  // The observed seam: per model sample (equal arc length), where the
  // camera saw both surfaces (or the given seam reached).
  std::vector<Eigen::Vector3d> model_samples, observed;
  std::vector<double> sample_angles;  // of each model sample round the branch (rad)
  std::vector<bool> seen;
  double seam_rms_mm = 0;    // observed seam to the model curve, over the seen samples
  double seen_fraction = 0;  // of the samples
  std::vector<SaddlePose> poses;
  std::size_t loop_poses = 0;  // poses once round; the rest run on over the start (overlap_deg)
  double max_step_deg = 0;     // largest torch-axis change between neighbouring poses
  // Seed 001 Eqs. 15-16 against the model curve and its analytic torch axis.
  double position_rms_mm = 0, attitude_rms_rad = 0, attitude_max_rad = 0;
  double length_mm = 0;
  std::vector<std::string> warnings;
  nlohmann::json timing_ms = nlohmann::json::object();
};

// `params` checked against saddlePlannerDecl(). `seam` (may be empty): a
// seam found in the images, in the scan's frame, in order or not. Throws
// InputError naming `source` for a scan without two pipes, parallel axes, a
// branch larger than the main pipe, paper001 on a kind it does not model,
// no seam near the curve.
SaddleResult planSaddle(const Cloud& cloud, const nlohmann::json& params, const std::vector<Eigen::Vector3d>& seam,
                        const std::string& source, Progress& progress);

// DESIGN §4.1's keys: pipes, kind, axis_angle_deg, offset_mm, seam_rms_mm,
// poses, max_step_deg, and the rest (method, curve_length_mm, seen_fraction,
// position_rms_mm, attitude_rms_rad, attitude_max_rad, warnings, timing_ms).
nlohmann::json saddleResultToJson(const SaddleResult& r);

// One arc weld along the poses, placed in `frame` (plan.h placePlan).
Plan saddlePlan(const SaddleResult& r, const nlohmann::json& params, const PlanFrame& frame);

}  // namespace wb
