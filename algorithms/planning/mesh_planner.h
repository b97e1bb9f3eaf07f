#pragma once
// Steel-mesh welding path planning (seed 000 §3-5, issue 7): from a raw scan
// of a mesh of round bars, the bars of the upper and the lower layer, every
// crossing, the gap between the crossed bars, spot or arc welding, and the
// welding points of seed 000 Figs. 21-22.
//
// Two methods, one result:
//  * "default" (ours): the dominant background plane removed (when it fills
//    its outline like a table), flat patches parallel to it (the blocks the
//    bars rest on) removed, the bar directions found as the sharpest
//    projections of the rest onto the plane (a Radon transform: a bar is a
//    narrow strip; the candidates are judged by the bars they yield), each
//    strip's bar fitted as a cylinder (robust circle starts in the
//    cross-section, then Levenberg-Marquardt on the point-to-surface
//    distance, the camera-facing half only) with the diameter given or
//    fitted, the common perpendicular MN of the two axes, and
//    gap = |MN| - r_upper - r_lower. A bar that fits far worse than the
//    others is fitted again with its layer's diameter, or dropped (a
//    warning says so).
//  * "paper" (seed 000, for comparison): pass-through, RANSAC plane (PCL,
//    threshold 6, outliers kept), sequential RANSAC lines (PCL, threshold 10)
//    as bar clusters, radius outlier removal (2.5 mm, 12) per bar, SVD lines,
//    the common perpendicular MN of the lines and gap = D_MN - d_up. Its SVD
//    lines lie between each bar's axis and its top, so its gap is biased.
//
// Welding points, for both methods (M on the upper bar's line, N on the
// lower's, m = unit(N -> M), d_u and d_l the bars' directions as reported):
//   P  = centre of the gap on MN (ours: N + (r_l + gap/2) m; the paper's
//        Eq. 11: M + (d_up + D_FN/2)/D_MN (N - M))
//   E1 = P + r_u d_l,  F1 = P + r_l d_u,  G1 = E1 + r_l d_u,  H1 = E1 - r_l d_u
// as the simulator's truth defines them (algorithms/simulation/shape_mesh.cpp).
// Spot welding (gap < spot_max_gap_mm) welds at E1; arc welding runs
// H1 -> E1 -> G1, and back G1 -> E1 -> H1 for every further pass.
//
// Conventions of the result: bar ids 0.. are the upper bars, then the lower
// ones, each layer ordered across its bars; directions are unit; the lower
// bars' direction d_l makes (d_u x d_l) point to the camera side ("up");
// everything is in the scan's frame.
#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "algorithms/core/cloud.h"
#include "algorithms/core/params.h"
#include "algorithms/core/progress.h"
#include "algorithms/planning/plan.h"

namespace wb {

// Every parameter of the mesh planner (both methods, and the weld plan),
// declared once: the CLI's flags and help, the GUI's panel.
const StageDecl& meshPlannerDecl();

// How the crossings are welded, read from parameters validated against
// meshPlannerDecl().
struct MeshWeldOptions {
  double spot_max_gap_mm = 2;
  double large_gap_mm = 3;
  int arc_passes = 1;
  int large_gap_passes = 2;
};
MeshWeldOptions meshWeldOptions(const nlohmann::json& params);

struct MeshBar {
  int id = 0;
  std::string layer;                                     // "upper" or "lower"
  Eigen::Vector3d point = Eigen::Vector3d::Zero();       // on the axis (paper: on the SVD line), at the middle
  Eigen::Vector3d direction = Eigen::Vector3d::UnitX();  // unit
  double diameter_mm = 0;                                // the one used for the gap: given, else fitted
  double fitted_diameter_mm = 0;                         // from the cylinder fit (0 for the paper's method)
  double length_mm = 0;                                  // extent of its points along the axis
  std::size_t points = 0;                                // points assigned to the bar
  double rms_mm = 0;  // RMS distance of those points to the cylinder (paper: to the line)
};

struct MeshCrossing {
  int upper = 0, lower = 0;  // bar ids
  double gap_mm = 0;
  WeldProcess process = WeldProcess::Spot;
  Eigen::Vector3d M, N, P, E1, F1, G1, H1;
  int passes = 1;                     // arc welding passes
  std::vector<Eigen::Vector3d> path;  // spot: {E1}; arc: H1, E1, G1 (, E1, H1, ...)
};

struct MeshResult {
  std::string method;  // "default" or "paper"
  std::vector<MeshBar> bars;
  std::vector<MeshCrossing> crossings;
  std::optional<Eigen::Vector4d> background_plane;        // [a,b,c,d], unit normal towards the bars
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();          // unit, from the mesh towards the camera
  nlohmann::json diagnostics = nlohmann::json::object();  // counts and per-step times (ms)
  std::vector<std::string> warnings;
};

// Plans the mesh. `params` is checked with validateParams(meshPlannerDecl(),
// ...) (missing keys take their defaults). Throws InputError naming
// cloud.source when the scan holds no bars, only one layer or parallel bars
// (no crossing), or when the paper's method lacks a diameter; Cancelled.
MeshResult planMesh(const Cloud& cloud, const nlohmann::json& params, Progress& progress = Progress::none());

// The `mesh` command's JSON (DESIGN §4): bars, crossings (and the rest above).
nlohmann::json meshResultToJson(const MeshResult& r);

// The crossings as a weld plan (DESIGN §4): one weld per crossing, spot or
// arc, with the torch (tool Z towards the work) tilted `torch_tilt_deg` from
// straight down towards the side of E1, tool X along the upper bar. The
// scan is the camera frame: placePlan() puts the plan into `frame` (the
// default PlanFrame leaves it in the camera frame).
Plan meshPlan(const MeshResult& r, const nlohmann::json& params, const PlanFrame& frame = PlanFrame());

// The welding points from the common perpendicular, shared by both methods
// and the tests: fills P (from p_centre), E1, F1, G1, H1 and the path.
void meshWeldPoints(MeshCrossing& c, const Eigen::Vector3d& d_upper, const Eigen::Vector3d& d_lower, double r_upper,
                    double r_lower, const Eigen::Vector3d& p_centre, double spot_max_gap_mm, double large_gap_mm,
                    int large_gap_passes);

}  // namespace wb
