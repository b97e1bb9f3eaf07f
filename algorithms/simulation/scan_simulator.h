#pragma once
// The scan simulator (DESIGN §5): deterministic, realistic scans of analytic
// parts with their ground truth, for every accuracy test and for the samples.
//
// How a scan is made. One pinhole camera (a structured-light scanner) looks at
// the part from `distance_mm`, its optical axis tilted `view_tilt_deg` from the
// part's +z towards the azimuth `view_azimuth_deg` (measured in the part's xy
// plane from +x). Its image is a grid of rays whose footprint at the working
// distance is `spacing_mm` and which covers `fov_width_mm` x `fov_height_mm`
// there (0 = a size that fits the part). Each ray keeps only its first hit
// against analytic solids (so hidden surfaces are absent); with `dropout` a hit
// is kept with probability cos(incidence)^dropout_power and never beyond
// `max_incidence_deg`; the range along the ray gets Gaussian noise `noise_mm`;
// a fraction `outlier_fraction` of the returns is moved along its ray (mostly
// 0.5-15 mm in front of or behind the surface, a tenth of them far away). A
// table plane lies `table_gap_mm` below the part's underside (`background`).
//
// Frames. The part frame is the shape's design frame (z up, the table below,
// see each shape). Without `random_pose` the scan (cloud and truth) is in the
// part frame. With `random_pose` the scan is in the camera's optical frame
// (x right, y down, z forward, mm), the camera's roll about its optical axis
// is random and its view slightly jittered, so the scan's axes are not the
// part's. `camera_T_part` in the truth maps part coordinates to scan
// coordinates (identity without random_pose); every truth quantity is given
// in the scan frame.
//
// Determinism. Everything is drawn from std::mt19937_64 streams derived from
// `seed` (one for the scene, one per image row) through our own uniform and
// Box-Muller normal, so a seed gives the same cloud with any thread count and
// any standard library.
//
// Truth keys common to every shape: `shape`, `options` (the validated
// parameters), `camera_T_part` (4x4 row-major), `viewpoint` (camera centre,
// [x,y,z]), `optical_axis` (unit), `image_size` ([columns, rows]), `focal_px`,
// `points`, `outliers` (how many of the points are outliers), `labels` (the
// surface names that SimulatedScan::labels indexes), and `table_plane` when
// `background` is on. Planes are [a,b,c,d] with a unit normal pointing out of
// the material (into the air, towards the camera side) and n.p + d = 0. Lines
// are {"point": [x,y,z], "direction": [unit]}.
//
// tjoint (part frame: x across the joint, towards the weld side; y along the
// weld; z up; base plate top at z = 0; the root line is the y axis, from
// y = -L/2 to y = +L/2): `angle_deg` (welding angle on the weld side: between
// the rib face and the base top, inside the weld; 90 = square joint; because
// both plane normals point out of the material, it is 180 deg minus the angle
// between `rib_plane`'s and `base_plane`'s normals), `leg_height_mm` (h: root
// line to the toe on the rib, along the rib), `leg_width_mm` (b: root line to
// the toe on the base, along the base), `throat_mm` (distance from the root
// line to the straight line through the two toes, h*b*sin(angle)/|toe-toe|),
// `convexity_mm` (sagitta of the circular bead arc through the toes; negative
// = concave), each the mean along the weld; `rib_plane` (rib face on the weld
// side), `base_plane` (base top), `joint_line` (the root line; point at the
// weld start s = 0, direction along the weld), `weld_length_mm`, `slices`
// (every 1 mm from s = 0 to s = L: `s_mm` measured from joint_line.point along
// its direction, `leg_height_mm`, `leg_width_mm`, `throat_mm`, `convexity_mm`,
// `root`, `toe_rib`, `toe_base` points), `both_sides`, and for region tests
// `rib_far_plane`, `rib_top_plane`, `base_bottom_plane`, `base_width_mm`,
// `base_thickness_mm`, `rib_height_mm`, `rib_thickness_mm`. Clutter: `clamps`
// pads on the base plate's weld-side edge and `spatter` balls on both plates
// beyond the toes (surface labels `clamp` and `spatter`); with `background`
// the table lies under the base plate (`table_gap_mm` = 0: the plate lies on
// it) and fills the field of view (`fov_width_mm`, `fov_height_mm` wider than
// the part show it on every side).
//
// mesh (part frame: z up, upper bars along +x, lower bars along the direction
// at crossing_angle_deg from +x, lower bar axes at z = r_lower, the table at
// z = -table_gap_mm, support blocks between them): `bars` (each `id` (0.. for
// the upper bars, then the lower ones), `layer` "upper"/"lower", `point` (the
// axis at the bar's middle), `direction` (unit, the bar's +direction),
// `diameter_mm`, `length_mm`), `crossings` (each `upper`, `lower` (bar ids),
// `gap_mm` = axis distance - r_upper - r_lower, `process` "spot" if gap < 2 mm
// else "arc", `M`, `N` (feet of the common perpendicular on the upper and the
// lower axis), `P`, `E1`, `F1`, `G1`, `H1` as seed 000 defines them, see
// scan_simulator.cpp / mesh), `supports` (boxes: `center`, `size_mm`).
//
// cones (part frame: block bottoms at z = 0, the table top at z = -table_gap_mm):
// `cones` (each `apex`, `axis` (unit, from the apex towards the opening, i.e.
// up), `half_angle_deg`, `radius_mm`, `height_mm`, `depth_mm`, `top_center`),
// `camera_T_ucs` (three-point user frame of DESIGN §3 from the first three
// apexes PA, PB, PC: origin PA, X towards PB, Z = (PB-PA)x(PC-PA), which
// points up because the first three are ordered counter-clockwise seen from
// above), `triangle_sides_mm` ([|PA PB|, |PB PC|, |PC PA|], all different so
// that the apexes can be matched by their triangle).
//
// saddle (seed 001 Eqs. 4-7; part frame: main pipe axis = y axis, branch axis
// = z axis, origin at their intersection): `curve` (360 points
// (r cos a, r sin a, sqrt(R^2 - r^2 cos^2 a)), a = 0, 1, ... 359 deg, the
// intersection of the two outer surfaces), `main_radius_mm`,
// `branch_radius_mm`, `main_axis`, `branch_axis` (lines; the branch axis
// points up, out of the main pipe), `saddle_drop_mm` (R - sqrt(R^2 - r^2)).
//
// vgroove (part frame: the groove runs along y, its centre plane is x = 0, the
// plates' top surface is z = 0 and their bottom z = -thickness):
// `opening_angle_deg`, `depth_mm` (bevel depth = thickness - root face),
// `root_gap_mm`, `root_face_mm`, `plate_thickness_mm`, `weld_length_mm`,
// `groove_area_mm2` (open cross-section between the plates, top to bottom),
// `side_planes` ([left bevel, right bevel]), `top_plane`, `root_line` (centre
// of the gap at the height of the root faces' top), `corner_points` (at the
// middle cross-section: `Pt1` left top edge, `Pt2` left bevel/root-face
// corner, `Pt3` right bevel/root-face corner, `Pt4` right top edge; left =
// -x), `groove_direction`.
//
// pipe (any of seed 001's four kinds; part frame: main pipe axis = y axis,
// branch axis through (offset_mm, 0, 0) along (0, cos a, sin a), a =
// axis_angle_deg, so the x axis is the axes' common perpendicular): `curve`
// (3600 points, one every 0.1 deg around the branch: the outer intersection of
// the two surfaces, where the branch leaves the main pipe), `kind`
// ("orthogonal", "oblique", "offset", "oblique_offset"), `axis_angle_deg`,
// `offset_mm`, `main_radius_mm`, `branch_radius_mm`, `main_axis`,
// `branch_axis` (lines), `pipes` (as the `saddle` command reports them: two,
// each `point`, `axis`, `radius_mm`).
//
// narrow-seam (seed 004 §4.1; part frame: plates' top z = 0, the seam along
// y, its centre line x = s_amplitude_mm sin(2 pi y / seam_length_mm) for the
// s_curve path, x = 0 for the straight one): `curve` (the centre line on the
// top surface, every 0.05 mm of y), `path`, `gap_mm`, `s_amplitude_mm`,
// `seam_length_mm`, `plate_thickness_mm`, `top_plane`.
//
// curved-vgroove (seed 003 §3.2; part frame as vgroove's, the groove's centre
// line x = curve_amplitude_mm sin(2 pi y / weld_length_mm), the root gap
// linear from root_gap_mm at y = -L/2 to root_gap_end_mm at y = +L/2, and
// the depth from depth_mm to depth_end_mm, so the width, depth and area
// vary): `curve` (the root line's centre at z = -depth, every 0.05 mm of y),
// `edges` (`Pt1`..`Pt4`: the feature points' curves, every 0.05 mm of y: left
// top edge, left bevel / root face corner, right corner, right top edge),
// `sections` (every 2 mm of y: `y_mm`, `centre` (on the top surface),
// `root_gap_mm`, `depth_mm`, `top_width_mm`, `area_mm2`, `Pt1`..`Pt4`, in the
// plane y = const), `opening_angle_deg`, `depth_mm`, `depth_end_mm`,
// `root_face_mm`, `root_gap_mm`, `root_gap_end_mm`, `curve_amplitude_mm`,
// `plate_thickness_mm`, `weld_length_mm`, `top_plane`.
//
// Frames and stereo pairs of every shape: frame_simulator.h.
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "algorithms/core/cloud.h"
#include "algorithms/core/params.h"
#include "algorithms/core/progress.h"

namespace wb {

struct SimulatedScan {
  std::shared_ptr<Cloud> cloud;
  nlohmann::json truth;
  // Per point: the index into truth["labels"] of the surface it was sampled
  // from, or -1 for an outlier. For tests that need to know what each point
  // is; a real scan has no such thing.
  std::vector<int> labels;
};

// {"tjoint", "mesh", "cones", "saddle", "vgroove", "pipe", "narrow-seam", "curved-vgroove"}.
std::vector<std::string> simulatorShapes();

// Every option of `shape`, declared once (the common scan options first, then
// the shape's own). Throws InputError for an unknown shape.
const StageDecl& simulatorDecl(const std::string& shape);

// Makes a scan. `params` is checked with validateParams(simulatorDecl(shape),
// ...); missing keys take their defaults. Throws InputError for bad values
// (including combinations, such as legs longer than the plates) and Cancelled.
SimulatedScan simulate(const std::string& shape, const nlohmann::json& params, Progress& progress = Progress::none());

}  // namespace wb
