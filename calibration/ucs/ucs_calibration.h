#pragma once
// Cone-block user-frame (UCS) calibration, end to end (seed 003 §3.1, issue 5):
// scan -> blocks -> cone apexes -> camera_T_ucs; with taught points (the
// robot's tool touched on the cone tips, PA, PB, PC in order, then any
// further blocks) -> base_T_ucs, base_T_camera, residuals, checkpoints.
//
// Labels without taught points: the three apexes with the largest triangle
// (all of them when there are three) are PA, PB, PC with PA -> PB along the
// triangle's longest side and PA, PB, PC counter-clockwise seen from the
// cone openings (so the vendor-rule Z points out of the cones, towards the
// camera). With taught points the taught order names them: the taught
// triangle is matched to the apexes by its side lengths, further taught
// points to the nearest apex once the first three have placed the camera.
//
// base_T_camera: the least-squares rigid fit over the fitted pairs (all
// taught points, or the first fit_points; the rest are checkpoints), or with
// frame_fit = three_point the paper's composition base_T_ucs · camera_T_ucs⁻¹
// of the two three-point frames (both exact without noise; the fit spreads
// the touch and apex errors over all points instead of loading them onto PA).
//
// The result's `frame` ({"name": "ucs", "base_T_frame": base_T_ucs,
// "frame_T_camera"}) is what planning and export take: robot programs in the
// taught user frame, scan points mapped into it by frame_T_camera.
#include <Eigen/Geometry>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "algorithms/core/cloud.h"
#include "algorithms/core/params.h"
#include "algorithms/core/progress.h"
#include "algorithms/recipe/recipe.h"
#include "calibration/ucs/block_finder.h"
#include "calibration/ucs/cone_fit.h"
#include "calibration/ucs/taught_points.h"
#include "calibration/ucs/ucs_frame.h"

namespace wb::ucs {

// Every option of the calibration, declared once (the CLI's flags, the GUI's
// panel, the result's "params").
const StageDecl& ucsDecl();
// The parameters the UCS page shows with controls of its own, declared once
// here and part of ucsDecl().
namespace params {
const ParamDecl& blocks();
const ParamDecl& halfAngle();  // 0 = fitted
const ParamDecl& zRule();
const ParamDecl& fitPoints();  // 0 = all taught points; n = the first n, the rest are checkpoints
}  // namespace params

struct UcsInput {
  CloudPtr scan;
  nlohmann::json params = nlohmann::json::object();  // checked with validateParams(ucsDecl(), ...)
  std::optional<Recipe> recipe;                      // the paper's chain instead of the default block finder
  std::string recipe_source;
  std::vector<TaughtPoint> taught;  // empty: camera side only
  std::string taught_source;
};

struct UcsCone {
  std::string label;  // PA, PB, PC, P4, ... (or the taught name); "" when no taught point matched it
  ConeFit fit;
  BlockCluster block;  // the cluster it was fitted in (indices into the scan)
  int taught = -1;     // index into UcsInput::taught, or -1
};

struct UcsResidual {
  std::string label;
  std::size_t taught_line = 0;
  bool checkpoint = false;                                   // not used in the fit
  Eigen::Vector3d camera_in_base = Eigen::Vector3d::Zero();  // base_T_camera · apex
  Eigen::Vector3d taught = Eigen::Vector3d::Zero();
  Eigen::Vector3d error_base_mm = Eigen::Vector3d::Zero();  // camera - robot, base axes
  Eigen::Vector3d camera_ucs = Eigen::Vector3d::Zero();     // ucs_T_base · base_T_camera · apex
  Eigen::Vector3d robot_ucs = Eigen::Vector3d::Zero();      // ucs_T_base · taught
  Eigen::Vector3d error_ucs_mm = Eigen::Vector3d::Zero();   // camera - robot, UCS axes (seed 003 table 2)
  double distance_mm = 0;
};

struct UcsResult {
  nlohmann::json params;       // validated
  std::vector<UcsCone> cones;  // PA, PB, PC first
  Eigen::Isometry3d camera_T_ucs = Eigen::Isometry3d::Identity();
  bool has_robot = false;
  bool check = false;  // checkUcs: the frames are a saved calibration's
  Eigen::Isometry3d base_T_ucs = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d base_T_camera = Eigen::Isometry3d::Identity();
  std::vector<UcsResidual> residuals;  // one per taught point, in taught order
  TriangleMatch match;
  BlockSearch search;
  std::vector<std::string> warnings;
  double find_ms = 0, fit_ms = 0;
};

// Throws InputError (naming the scan, the recipe or the taught file) for bad
// parameters, no or too few blocks, merged blocks, a failed cone fit, apexes
// or taught points nearly in a line, a taught triangle that matches no (or
// more than one) set of apexes, a taught point with no block; Cancelled.
UcsResult calibrateUcs(const UcsInput& input, Progress& progress = Progress::none());

// The JSON result (DESIGN §4): cones, camera_T_ucs and, with taught points,
// base_T_ucs, base_T_camera, residuals_mm; plus details.
nlohmann::json ucsResultToJson(const UcsResult& result);

// Reads the transforms back from a saved result (for planning, export and
// checks); InputError naming `source` when a key is missing or not rigid.
struct SavedUcs {
  Eigen::Isometry3d camera_T_ucs = Eigen::Isometry3d::Identity();
  bool has_robot = false;
  Eigen::Isometry3d base_T_ucs = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d base_T_camera = Eigen::Isometry3d::Identity();
};
SavedUcs parseUcsResult(const nlohmann::json& j, const std::string& source);

// Seed 003's accuracy check (table 2): after calibrating, blocks are placed
// elsewhere, scanned and touched again. Their apexes are mapped through the
// saved base_T_camera; each taught point takes the nearest one (within
// match_tolerance_mm, else InputError naming the taught file), and every
// residual is a checkpoint: camera - robot in the base and in the user
// frame's axes. At least one block is needed, not three.
UcsResult checkUcs(const UcsInput& input, const SavedUcs& saved, const std::string& saved_source,
                   Progress& progress = Progress::none());

}  // namespace wb::ucs
