#pragma once
// The weld plan (DESIGN §4): the output of the planning commands and the
// input of `export`.
//
// {"units": "mm",
//  "frame": {"name": ..., "base_T_frame": 4x4},
//  "tool":  {"name": ..., "flange_T_tcp": 4x4},
//  "welds": [{"id": ..., "process": "spot"|"arc", "poses": [{"p": [x,y,z], "q": [w,x,y,z]}],
//             "speed_mm_s": ..., "layer": ..., "bead": ...}]}
//
// Poses are frame_T_tcp: where the tool centre point (the wire tip, tool Z
// along the torch towards the work) must be, in the plan's frame, in mm.
#include <Eigen/Geometry>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace wb {

class AtomicFileSet;

enum class WeldProcess { Spot, Arc };
const char* weldProcessName(WeldProcess p);  // "spot", "arc"

struct PlanPose {
  Eigen::Vector3d p = Eigen::Vector3d::Zero();            // mm, in the plan frame
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();  // unit (normalised on reading), [w,x,y,z] in JSON
  Eigen::Isometry3d frame_T_tcp() const;
};

struct PlanWeld {
  std::string id;
  WeldProcess process = WeldProcess::Arc;
  std::vector<PlanPose> poses;  // arc: >= 2 (start ... end); spot: exactly 1
  double speed_mm_s = 0;        // travel speed while welding (arc); 0 = not given (spot)
  int layer = 1;                // multi-layer, multi-bead welds; 1 when not given
  int bead = 1;
};

struct Plan {
  std::string source;  // the file it was read from, for messages ("" when built in code)
  std::string units = "mm";
  std::string frame_name = "frame";
  Eigen::Isometry3d base_T_frame = Eigen::Isometry3d::Identity();
  std::string tool_name = "tool";
  Eigen::Isometry3d flange_T_tcp = Eigen::Isometry3d::Identity();
  std::vector<PlanWeld> welds;
};

// Parses and checks plan text. Every error is an InputError
// "<source>: <json path>: <problem>", e.g. "plan.json: welds[2].poses[0].q: zero quaternion".
// Refused: not JSON, units other than mm, a missing frame or tool, a transform
// that is not rigid, no welds, an unknown process, an arc weld with fewer than
// two poses, a spot weld with other than one pose, an arc weld without a
// positive speed, NaN/Inf, a zero or non-unit quaternion, duplicate weld ids,
// unknown keys.
Plan parsePlan(const std::string& text, const std::string& source);
Plan loadPlan(const std::string& path);
nlohmann::json planToJson(const Plan& plan);
// Writes the plan atomically (temporary file, then rename).
void savePlan(const Plan& plan, const std::string& path);
// The same as one file of `files`, written with the others at their commit().
void savePlan(const Plan& plan, const std::string& path, AtomicFileSet& files);

}  // namespace wb
