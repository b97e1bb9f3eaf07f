#pragma once
// The weld plan (DESIGN §4): the output of the planning commands and the
// input of `export`.
//
// {"units": "mm",
//  "frame": {"name": ..., "base_T_frame": 4x4},
//  "tool":  {"name": ..., "flange_T_tcp": 4x4},
//  "welds": [{"id": ..., "process": "spot"|"arc", "poses": [{"p": [x,y,z], "q": [w,x,y,z], "v": mm/s}],
//             "speed_mm_s": ..., "layer": ..., "bead": ...}]}
//
// A pose's optional "v" is the travel speed of the welding move that arrives
// at it, overriding the weld's speed_mm_s there (speed compensation, DESIGN
// §4.1, seed 003). No welding move arrives at the first pose of an arc weld
// (it is reached at the travel speed before the arc is struck) nor at a spot,
// so their "v" is read and kept but not used (the exporters warn).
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
  double v = 0;  // mm/s, the welding move arriving here; 0 = not given (the weld's speed_mm_s applies)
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

// The camera (scan) frame's name. A plan made from a scan is "in the camera
// frame" when no calibration placed it in the robot's frames; the planners
// then name its frame "camera" (as `mesh --plan` without --hand-eye always
// has), and a calibrated plan after its frame ("base", "ucs").
constexpr const char* kCameraFrameName = "camera";

// True when the plan's poses are in the camera frame, told by the frame's
// name (case-insensitive: plan files are also written by hand). The
// transform cannot tell: an identity base_T_frame is as right for a plan in
// the base as it is wrong for one in the camera.
bool isCameraFrame(const Plan& plan);

// Where a plan made from a scan is written: the plan's frame (name and
// base_T_frame) and frame_T_camera, which maps the scan's camera coordinates
// into it. The default is the camera itself, uncalibrated. Built from a
// hand-eye result or a UCS result in calibration/plan_frame.h.
struct PlanFrame {
  std::string name = kCameraFrameName;
  Eigen::Isometry3d base_T_frame = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d frame_T_camera = Eigen::Isometry3d::Identity();
};

// `plan` (in the camera frame) moved into `frame`: every pose mapped by
// frame_T_camera, the frame's name and base_T_frame. The one way every
// planner and page places a plan. Throws InputError naming plan.source when
// the plan is not in the camera frame (it would be mapped twice).
Plan placePlan(const Plan& plan, const PlanFrame& frame);

// Parses and checks plan text. Every error is an InputError
// "<source>: <json path>: <problem>", e.g. "plan.json: welds[2].poses[0].q: zero quaternion".
// Refused: not JSON, units other than mm, a missing frame or tool, a transform
// that is not rigid, no welds, an unknown process, an arc weld with fewer than
// two poses, a spot weld with other than one pose, an arc weld without a
// positive speed, a pose "v" that is not a number > 0, NaN/Inf, a zero or
// non-unit quaternion, duplicate weld ids, unknown keys.
Plan parsePlan(const std::string& text, const std::string& source);
Plan loadPlan(const std::string& path);
nlohmann::json planToJson(const Plan& plan);
// Writes the plan atomically (temporary file, then rename).
void savePlan(const Plan& plan, const std::string& path);
// The same as one file of `files`, written with the others at their commit().
void savePlan(const Plan& plan, const std::string& path, AtomicFileSet& files);

}  // namespace wb
