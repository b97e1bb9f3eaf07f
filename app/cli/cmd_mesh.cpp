#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "algorithms/core/atomic_file.h"
#include "algorithms/core/error.h"
#include "algorithms/core/pose_convention.h"
#include "algorithms/io/cloud_io.h"
#include "algorithms/planning/mesh_planner.h"
#include "algorithms/planning/plan.h"
#include "app/cli/commands.h"
#include "calibration/handeye/handeye_io.h"

namespace wb::cli {
namespace {

// The shooting pose base_T_gripper, as `transform` reads it: comma-separated
// values of the convention (7 and 16 values name their own convention).
Eigen::Isometry3d parsePose(const std::string& text, const Args& args) {
  std::vector<double> values;
  std::string field;
  std::istringstream in(text);
  while (std::getline(in, field, ',')) {
    char* end = nullptr;
    const double v = std::strtod(field.c_str(), &end);
    if (field.empty() || *end != '\0')
      throwInput("mesh --pose", "'" + field +
                                    "' is not a number (expected comma-separated values, e.g. "
                                    "\"-272.08,647.67,419.28,-174.76,3.37,20.09\")");
    values.push_back(v);
  }
  PoseConvention c;
  if (args.has("convention"))
    c = parsePoseConvention(args.get("convention"), "mesh --convention");
  else if (values.size() == 7)
    c = PoseConvention::Quaternion;
  else if (values.size() == 16)
    c = PoseConvention::Matrix;
  else
    throwInput("mesh --pose",
               std::to_string(values.size()) + " values need --convention (" + knownPoseConventionNames() + ")");
  return poseFromValues(values, c, "mesh --pose");
}

}  // namespace

std::string helpMesh() {
  return "usage: weldbench-cli mesh SCAN [--upper-diameter-mm D] [--lower-diameter-mm D] [--method default|paper]\n"
         "                          [--plan FILE] [--pose \"x,y,z,a,b,c\" --convention C --hand-eye X.json]\n"
         "                          [--json FILE|-]\n\n"
         "Steel-mesh welding points (seed 000): the bars of both layers, every crossing, its gap, spot (gap under\n"
         "spot_max_gap_mm) or arc welding, and the points P (the gap's centre), E1, F1, G1, H1, in the scan's frame.\n"
         "The default method fits each bar as a cylinder (diameter given or fitted) and takes\n"
         "gap = axis distance - r_upper - r_lower; --method paper runs seed 000's chain for comparison.\n"
         "JSON keys: bars (id, layer, point, direction, diameter_mm, fitted_diameter_mm, length_mm, points, rms_mm),\n"
         "crossings (upper, lower, gap_mm, process, M, N, P, E1, F1, G1, H1, passes, path), up, background_plane,\n"
         "method, warnings, diagnostics, total_ms, and with --plan: plan, plan_frame, welds.\n\noptions:\n"
         "  --plan <file>                  also write the welds as a plan (DESIGN §4): one weld per crossing,\n"
         "                                 spot at E1, arc H1 -> E1 -> G1 (and back); in the camera frame, or with\n"
         "                                 --hand-eye in the robot base frame (seed 000 Eq. 18)\n"
         "  --hand-eye <file>              a handeye result: gripper_T_camera (eye-in-hand, needs --pose) or\n"
         "                                 base_T_camera (eye-to-hand)\n"
         "  --pose <values>                eye-in-hand: the shooting pose base_T_gripper, comma-separated, as\n"
         "                                 transform takes it: 7 (quat), 6 (kuka, rpy, ur) or 16 (matrix) values\n"
         "  --convention <name>            of --pose: " +
         knownPoseConventionNames() + "; needed for 6 values\n" + readOptionsHelp() +
         describeOptions(meshPlannerDecl());
}

int runMesh(const Args& args) {
  const StageDecl& decl = meshPlannerDecl();
  std::vector<std::string> allowed = kReadOptionKeys;
  allowed.insert(allowed.end(), {"plan", "pose", "convention", "hand_eye"});
  for (const auto& p : decl.params) allowed.push_back(p.key);
  args.checkKnownOptions(allowed);
  const std::string path = args.requirePositional(0, "SCAN");
  args.checkPositionalCount(1);
  // Everything the user gave is checked before the scan is read.
  const nlohmann::json params = validateParams(decl, args.declaredValues(decl), "mesh");
  const std::string plan_path = args.get("plan");
  if (args.has("plan") && plan_path.empty()) throwInput("mesh", "--plan needs a file name");
  if ((args.has("pose") || args.has("hand_eye") || args.has("convention")) && !args.has("plan"))
    throwInput("mesh", "--pose, --convention and --hand-eye place the plan in the robot base frame: give --plan FILE");
  if (args.has("pose") && !args.has("hand_eye"))
    throwInput("mesh", "--pose needs --hand-eye X.json (the camera on the flange)");
  checkOutputs(args, plan_path.empty() ? std::vector<NamedOutput>{} : std::vector<NamedOutput>{{plan_path, "--plan"}});
  Eigen::Isometry3d frame_T_scan = Eigen::Isometry3d::Identity();
  std::string frame_name = "camera";
  if (args.has("hand_eye")) {
    const calib::HandEyeTransform he = calib::readHandEyeJson(args.get("hand_eye"));
    if (he.setup == calib::HandEyeSetup::kEyeInHand) {
      if (!args.has("pose"))
        throwInput(args.get("hand_eye"),
                   "eye-in-hand (gripper_T_camera): give the shooting pose base_T_gripper with --pose "
                   "\"x,y,z,a,b,c\" --convention C");
      // Seed 000 Eq. 18: base_T_camera = base_T_gripper * gripper_T_camera.
      frame_T_scan = parsePose(args.get("pose"), args) * he.camera;
    } else {
      if (args.has("pose"))
        throwInput(args.get("hand_eye"), "eye-to-hand (base_T_camera): the camera is fixed, --pose does not apply");
      frame_T_scan = he.camera;
    }
    frame_name = "base";
  }

  const auto t0 = std::chrono::steady_clock::now();
  const auto cloud = readCloud(path, readOptionsFrom(args));
  if (cloud->empty()) throwInput(path, "the cloud has no finite points");
  const MeshResult r = planMesh(*cloud, params);
  nlohmann::json j = meshResultToJson(r);
  j["file"] = path;
  AtomicFileSet files;  // no result, no plan: never one output without the other
  if (!plan_path.empty()) {
    const Plan plan = meshPlan(r, params, frame_T_scan, frame_name);
    savePlan(plan, plan_path, files);
    j["plan"] = plan_path;
    j["plan_frame"] = frame_name;
    j["welds"] = plan.welds.size();
  }
  j["total_ms"] = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  emitJson(args, j, files);
  return kExitOk;
}

}  // namespace wb::cli
