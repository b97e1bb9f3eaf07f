#pragma once
// V-groove multi-layer, multi-bead planning (seed 003 §2.2, DESIGN §4.1
// `vgroove`), from a scan of the groove seen from above.
//
//  1. The plates' top surface: the dominant plane (fitPlaneFast); groove
//     points lie below it, between min_depth_mm and max_depth_mm.
//  2. The centreline, on the top surface: per 2 mm along the groove's
//     principal direction the median across of its points, then a curve
//     fitted on the arc-length parameter: a least-squares cubic B-spline
//     (default) or seed 003's cubic polynomial on u in [0, 1] with the
//     lambda = 0.1 penalty on its second derivative (paper003). The default
//     then moves the centreline to the middle of the sections' top edges and
//     cuts the sections again (a groove's points are not symmetric about its
//     middle when one bevel is seen better than the other).
//  3. Sections: cutting planes normal to the centreline (and to the top
//     surface) every section_spacing_mm of arc length; each section's profile
//     is the points within slab_mm / 2 of its plane, in 2-D (x across, left
//     negative, z up from the top surface).
//  4. Features per section: four lines (the two plates' top surfaces, the two
//     bevels) and Pt1..Pt4: Pt1 and Pt4 where the top lines meet the bevels,
//     Pt2 and Pt3 the bevels' lower ends (their meeting point when the bevels
//     meet before their ends: no root gap). Default: the points split by the
//     groove's extent, each line a robust least-squares fit, every point
//     given to its nearest line and the lines refitted (three rounds), and
//     the bevels' ends found on the points moved along their viewing rays
//     onto the fitted line (a scanner's noise is along the ray). paper003:
//     seed 003's improved RANSAC (lines in a row, iterations scaled to the
//     points, both samples from one centroid cluster, the inlier threshold
//     re-estimated from the residuals), ends at the extreme inliers.
//     Rules (opening angle, depth, top width) reject a section with its
//     reason.
//  5. The feature sequences smoothed along the seam: local quadratic
//     regression with its window chosen by leave-one-out cross-validation
//     (default) or seed 003's 7th-order polynomial (paper003); rejected
//     sections are filled from their neighbours (and marked).
//  6. Beads (bead_layout.h): per section (default) or on the planar model
//     (the median section) carried to each section by the least-squares
//     affine map of A-D onto Pt1-Pt4 (paper003). The torch point of a bead
//     is its centre; its axis the layout's, tilted by torch_angle_deg about
//     the seam (seed 003: alpha = 10 deg) and by the travel angle along it.
//  7. Speed compensation per section and bead (seed 003): v = v_standard
//     S_standard / S_actual where the bead's area departs from the standard
//     one by more than speed_threshold, clamped to [min_speed_mm_s,
//     max_speed_mm_s].
#include <Eigen/Geometry>
#include <array>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "algorithms/core/cloud.h"
#include "algorithms/core/params.h"
#include "algorithms/core/progress.h"
#include "algorithms/planning/bead_layout.h"
#include "algorithms/planning/plan.h"

namespace wb {

const StageDecl& vgroovePlannerDecl();
// Seed 003's values (§2.2, §3.2): method paper003, 13.0 mm^2 beads at 6.0
// mm/s, 3 layers of 1, 2 and 3 beads, alpha = 10 deg, sections every 2 mm,
// the 45 +- 5 deg and 8-12 mm rules. Parameters given by the user override.
nlohmann::json vgroovePaperPreset();

enum class SectionStatus { Measured, Filled };  // Filled: rejected, features from its neighbours

struct GrooveSection {
  double s_mm = 0;                                     // arc length along the centreline
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();    // on the top surface, scan frame
  Eigen::Vector3d tangent = Eigen::Vector3d::UnitY();  // the section plane's normal (travel direction)
  Eigen::Vector3d across = Eigen::Vector3d::UnitX();   // the section's x axis (left negative)
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();       // its z axis (the top surface's normal)
  std::array<Eigen::Vector3d, 4> pt;                   // Pt1..Pt4 (smoothed), scan frame
  GrooveQuad profile_pt;                               // the same in the section's 2-D frame
  SectionStatus status = SectionStatus::Measured;
  std::string reason;  // why it was rejected
  double area_mm2 = 0, groove_angle_deg = 0, depth_mm = 0, top_width_mm = 0, root_gap_mm = 0;
  double bead_area_mm2 = 0;  // area / beads
  double speed_mm_s = 0;     // compensated
  std::size_t points = 0;    // in its profile
  // Lines fitted in the profile: point and unit direction (2-D): left top,
  // left bevel, right bevel, right top.
  std::array<Eigen::Vector2d, 4> line_point, line_direction;
  std::vector<Eigen::Vector2d> profile;  // the profile's points (kept for display when keep_profiles)
};

struct GroovePose {
  PlanPose pose;
  Eigen::Vector3d axis;  // torch axis, from the wire tip up the torch
  std::size_t section = 0;
  double speed_mm_s = 0;  // compensated travel speed there
};

struct GrooveBead {
  int layer = 1, bead = 1;
  std::vector<GroovePose> poses;  // one per section, in welding order
  double speed_min_mm_s = 0, speed_max_mm_s = 0;
};

struct VGrooveResult {
  std::string method;
  Eigen::Vector4d top_plane = Eigen::Vector4d::Zero();
  std::vector<Eigen::Vector3d> centreline;  // every section's centre (top surface)
  std::vector<GrooveSection> sections;
  std::size_t rejected = 0;
  std::vector<int> beads_per_layer;
  BeadLayout model;  // the planar model's layout (paper003) or the median section's
  std::vector<GrooveBead> beads;
  std::size_t groove_points = 0;
  double length_mm = 0;
  int smoothing_window = 0;  // sections each side (default method)
  std::vector<std::string> warnings;
  nlohmann::json timing_ms = nlohmann::json::object();
};

// `params` checked against vgroovePlannerDecl(). keep_profiles keeps each
// section's profile points (the GUI's section view). Throws InputError
// naming `source` for: no top surface, no groove below it, too few sections
// within the rules (with the first rejected section's reason), a bead area
// <= 0, a layout the sections cannot take.
VGrooveResult planVGroove(const Cloud& cloud, const nlohmann::json& params, const std::string& source,
                          Progress& progress, bool keep_profiles = false);

// DESIGN §4.1's keys: sections (each s_mm, Pt1..Pt4, area_mm2,
// groove_angle_deg, depth_mm; and centre, direction, top_width_mm,
// root_gap_mm, bead_area_mm2, speed_mm_s, status, reason), layers (each
// layer, beads: each bead, poses (count), speed_mm_s {min, max}), beads
// (count); and method, beads_per_layer, rejected_sections, length_mm,
// groove_points, top_plane, poses (count), warnings, timing_ms.
nlohmann::json vgrooveResultToJson(const VGrooveResult& r);

// One arc weld a bead (id "L<layer>B<bead>", layer, bead, the weld speed
// speed_mm_s, each pose's compensated "v" where it differs), in welding
// order, placed in `frame` (plan.h placePlan).
Plan vgroovePlan(const VGrooveResult& r, const nlohmann::json& params, const PlanFrame& frame);

// The seam-wise smoothers, for the comparison in the README and the tests:
// values[i] at positions s[i] (increasing); `mask[i]` false where a value is
// missing (filled from its neighbours). Local quadratic regression over
// `half_window` samples each side (0: chosen by leave-one-out
// cross-validation, the window returned through `chosen`), and a
// least-squares polynomial of `degree` over the whole seam.
std::vector<double> smoothLocalQuadratic(const std::vector<double>& s, const std::vector<double>& values,
                                         const std::vector<bool>& mask, int half_window, int* chosen = nullptr);
// The window of smoothLocalQuadratic with the least leave-one-out error
// summed over the sequences in `values` (a feature point's two coordinates).
int crossValidatedWindow(const std::vector<double>& s, const std::array<std::vector<double>, 2>& values,
                         const std::vector<bool>& mask);
std::vector<double> smoothPolynomial(const std::vector<double>& s, const std::vector<double>& values,
                                     const std::vector<bool>& mask, int degree);

}  // namespace wb
