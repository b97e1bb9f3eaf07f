#pragma once
// The library of model seams that an observed seam is matched to (seed 004
// §3.5, DESIGN §4.1 `match`): named seams in the part's CAD frame, each with
// its planning information.
//
// A library is a JSON file, or a folder of them (each file a library or one
// model; names unique across the folder):
//
// {"version": 1, "units": "mm",
//  "models": [
//    {"name": "S-150",                        // unique, not empty
//     "closed": false,                        // a closed seam (a pipe saddle) runs round
//     "points": [[x, y, z], ...],             // the seam, in order along it (>= 2 distinct) ...
//     "bspline": {"degree": 3, "control_points": [[x, y, z], ...]},   // ... or a B-spline
//     "approach": [0, 0, -1],                 // tool Z (towards the work) where no poses are given
//     "process": "arc", "speed_mm_s": 10,     // the weld; both optional (arc, 10 mm/s)
//     "poses": [{"p": [x, y, z], "q": [w, x, y, z], "v": mm/s}, ...]}]}   // the planned torch, optional
//
// With `poses` the matched path is those poses moved onto the part; without,
// one pose per model point with tool Z = approach and X along the seam.
// Every error is an InputError "<source>: models[i] \"NAME\": <key>: <problem>".
#include <Eigen/Geometry>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "algorithms/core/params.h"
#include "algorithms/planning/plan.h"

namespace wb {

struct SeamModel {
  std::string name;
  std::vector<Eigen::Vector3d> points;  // in order along the seam; a B-spline is sampled every 0.5 mm on reading
  bool closed = false;
  nlohmann::json bspline;  // the B-spline as given (kept for writing back), null for a polyline
  Eigen::Vector3d approach = -Eigen::Vector3d::UnitZ();
  WeldProcess process = WeldProcess::Arc;
  double speed_mm_s = 10;
  std::vector<PlanPose> poses;  // CAD frame; empty: made from the points and `approach`
  double length() const;        // along the points (round the loop when closed)
};

struct SeamModelLibrary {
  std::string source;  // the file or folder it was read from
  std::vector<SeamModel> models;
  const SeamModel* find(const std::string& name) const;
};

SeamModelLibrary parseSeamModelLibrary(const std::string& text, const std::string& source);
// A .json file, or a folder whose *.json files are read in name order.
SeamModelLibrary loadSeamModelLibrary(const std::string& path);
nlohmann::json seamModelToJson(const SeamModel& model);
nlohmann::json seamModelLibraryToJson(const SeamModelLibrary& library);

// A model from an earlier plan (`match --add-model NAME PLAN.json`): its
// first arc weld's poses, the seam at p + standoff_mm * tool Z (the wire tip
// is standoff_mm above the seam), its process and speeds. InputError naming
// the plan's source when it has no arc weld.
SeamModel seamModelFromPlan(const Plan& plan, const std::string& name, double standoff_mm);
// The options of making a model from a plan (standoff_mm, as the fillet
// planner declares it, default 0).
const StageDecl& seamModelFromPlanDecl();
// A model from seam points (a CAD tool's CSV, a seam found earlier); the
// seam is closed when its ends lie within 1.5 of its mean spacing.
SeamModel seamModelFromPoints(const std::vector<Eigen::Vector3d>& points, const std::string& name,
                              const std::string& source);

// The model's torch poses in its CAD frame: `poses`, or made from the points.
std::vector<PlanPose> seamModelPoses(const SeamModel& model);

}  // namespace wb
