#pragma once
// T-joint (fillet weld) inspection, issue 6 / seed 002: the welding angle, the
// leg height h (root line to the toe on the rib), the leg width b (root line to
// the toe on the base), the throat and the convexity along the whole weld.
//
// Two methods, each with its parameters declared once:
//  - "default" (inspectTJoint): needs no hand-set ranges. The dominant planes
//    of the raw scan in any camera frame; the pair of plates whose corner
//    holds a bead (and no other surface) is the joint; the base is the plate
//    with a parallel surface behind it (table, fixture) or with points beyond
//    the rib; both planes refined by least squares on points away from the
//    bead; the root line is their intersection; slices perpendicular to it
//    every slice_step_mm along the whole weld; in each slice the toes are
//    where the profile leaves each plate (first sustained departure beyond
//    k sigma of the plate fit, then a hinge fit: plate line beyond the toe,
//    quadratic bead inside it), and the bead surface between the toes is a
//    smooth least-squares curve for the convexity and the area.
//  - "paper" (inspectTJointPaper): seed 002 as published, for comparison.
//
// Frames and signs: planes are [a, b, c, d] with a unit normal pointing out
// of the material on the weld side (into the corner that holds the bead),
// n.p + d = 0, as the simulator's truth gives them. The joint line's point is
// the root at the start of the weld, its direction base normal x rib normal,
// and s_mm is measured from that point along it. All lengths mm, angles deg.
#include <Eigen/Core>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "algorithms/core/cloud.h"
#include "algorithms/core/params.h"
#include "algorithms/core/progress.h"

namespace wb {

// The default method's parameters (type "tjoint").
const StageDecl& tjointDecl();
// The seed 002 pipeline's parameters (type "tjoint_paper"); its defaults are the paper's values.
const StageDecl& tjointPaperDecl();
// The parameters the inspection page shows with controls of its own.
namespace tjoint_params {
const ParamDecl& method();          // tjointDecl()'s "default" or the paper pipeline
const ParamDecl& sliceStep();       // tjointDecl()
const ParamDecl& paperSliceStep();  // tjointPaperDecl()
}  // namespace tjoint_params
// Whether a tjoint method value selects seed 002's pipeline (tjointPaperDecl()).
bool isPaperMethod(const std::string& method);

struct TJointSlice {
  double s_mm = 0;     // along the joint line from its point
  bool valid = false;  // false: `problem` says why no numbers were measured here
  std::string problem;
  int points = 0;  // profile points in the slice (both plates near the toes and the bead)
  double leg_height_mm = 0, leg_width_mm = 0, throat_mm = 0, convexity_mm = 0;
  double face_width_mm = 0;                              // toe to toe
  double toe_angle_base_deg = 0, toe_angle_rib_deg = 0;  // ISO 5817's alpha (180 = flush), at each toe
  double area_mm2 = 0;                                   // bead cross-section between the plates and the face
  double asymmetry_mm = 0;                               // |h - b|
  double bead_rms_mm = 0;                                // RMS of the profile points about the fitted face
  Eigen::Vector3d root = Eigen::Vector3d::Zero(), toe_rib = Eigen::Vector3d::Zero(), toe_base = Eigen::Vector3d::Zero();
  // The cross-section as measured, for drawing: (x along the base from the
  // root, y above the base) in mm; a decimated copy of the slice's points.
  std::vector<Eigen::Vector2f> profile;
  // The fitted bead face between the toes, same coordinates (a few dozen points).
  std::vector<Eigen::Vector2f> face;
};

struct MetricSummary {
  int n = 0;
  double mean = 0, min = 0, max = 0, std = 0;
};

struct TJointResult {
  std::string method;  // "default" or "paper"
  // False for a method that finds only the toes (the paper's): convexity,
  // toe angles and area are then not measured and not graded.
  bool measures_face = true;
  std::string source;  // the scan
  std::size_t points_in = 0;
  double angle_deg = 0;              // welding angle on the weld side
  double angle_uncertainty_deg = 0;  // 1 sigma from the plane fits
  Eigen::Vector4d rib_plane = Eigen::Vector4d::Zero(), base_plane = Eigen::Vector4d::Zero();
  Eigen::Vector3d joint_point = Eigen::Vector3d::Zero(), joint_direction = Eigen::Vector3d::UnitY();
  double weld_length_mm = 0;  // extent of the bead along the joint
  double noise_mm = 0;        // RMS of the plate points about their planes
  double spacing_mm = 0;      // estimated point spacing on the plates
  std::vector<TJointSlice> slices;
  // Summaries of the valid slices for every per-slice metric key (leg_height_mm, ...).
  std::map<std::string, MetricSummary> summary;
  std::vector<std::pair<std::string, double>> timing_ms;  // per step, in order
  // Things the user must know to trust the numbers (e.g. base and rib told
  // apart only by size); shown in the JSON and the report.
  std::vector<std::string> warnings;
  nlohmann::json diagnostics = nlohmann::json::object();
};

// The metrics of a slice by key (leg_height_mm, leg_width_mm, throat_mm,
// convexity_mm, face_width_mm, toe_angle_base_deg, toe_angle_rib_deg,
// toe_angle_min_deg, area_mm2, asymmetry_mm), the order of the summary.
const std::vector<std::string>& tjointSliceMetricKeys();
double sliceMetric(const TJointSlice& s, const std::string& key);
// Fills result.summary from the valid slices.
void summarise(TJointResult& result);

// The default method. `params` has passed validateParams(tjointDecl(), ...).
// Throws InputError naming cloud.source when there is no joint to measure
// (fewer than two plates, no plates meeting at an angle, no bead in their
// corner, no slice with both toes) and Cancelled.
TJointResult inspectTJoint(const Cloud& cloud, const nlohmann::json& params, Progress& progress = Progress::none());

// Seed 002 as published: pass-through, 1 mm voxel grid, region growing, FPFH
// weld-line points (bin 16 below a threshold, radius 10 d1), RANSAC planes
// (Eq. 4 angle), slices of thickness 0.1 d1 perpendicular to the planes'
// intersection (Eqs. 8-9), farthest-point endpoints and Eqs. 10-11 for h and
// b. It measures no convexity (left at 0, `slices[].convexity_mm` unused and
// the summary has none). `params` has passed validateParams(tjointPaperDecl(), ...).
TJointResult inspectTJointPaper(const Cloud& cloud, const nlohmann::json& params,
                                Progress& progress = Progress::none());

}  // namespace wb
