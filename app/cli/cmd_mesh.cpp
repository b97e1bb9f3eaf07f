#include <chrono>
#include <cstdio>
#include <optional>

#include "algorithms/core/atomic_file.h"
#include "algorithms/core/error.h"
#include "algorithms/core/pose_convention.h"
#include "algorithms/io/cloud_io.h"
#include "algorithms/planning/mesh_planner.h"
#include "algorithms/planning/plan.h"
#include "app/cli/commands.h"
#include "calibration/handeye/handeye_io.h"
#include "calibration/plan_frame.h"

namespace wb::cli {
std::string helpMesh() {
  return "usage: weldbench-cli mesh SCAN [--upper-diameter-mm D] [--lower-diameter-mm D] [--method default|paper]\n"
         "                          [--plan FILE] [--pose \"x,y,z,a,b,c\" --convention C --hand-eye X.json | --ucs "
         "U.json]\n"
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
         "  --ucs <file>                   a ucs result with taught points (ucs --robot --json): the plan in the\n"
         "                                 taught user frame \"ucs\" (base_T_frame = base_T_ucs)\n"
         "  --pose <values>                eye-in-hand: the shooting pose base_T_gripper, comma-separated, as\n"
         "                                 transform takes it: 7 (quat), 6 (kuka, rpy, ur) or 16 (matrix) values\n"
         "  --convention <name>            of --pose: " +
         knownPoseConventionNames() + "; needed for 6 values\n" + readOptionsHelp() +
         describeOptions(meshPlannerDecl());
}

int runMesh(const Args& args) {
  const StageDecl& decl = meshPlannerDecl();
  std::vector<std::string> allowed = kReadOptionKeys;
  allowed.insert(allowed.end(), {"plan", "pose", "convention", "hand_eye", "ucs"});
  for (const auto& p : decl.params) allowed.push_back(p.key);
  args.checkKnownOptions(allowed);
  const std::string path = args.requirePositional(0, "SCAN");
  args.checkPositionalCount(1);
  // Everything the user gave is checked before the scan is read.
  const nlohmann::json params = args.validatedValues(decl, "mesh");
  const std::string plan_path = args.get("plan");
  if (args.has("plan") && plan_path.empty()) throwInput("mesh", "--plan needs a file name");
  if ((args.has("pose") || args.has("hand_eye") || args.has("convention") || args.has("ucs")) && !args.has("plan"))
    throwInput("mesh",
               "--pose, --convention, --hand-eye and --ucs place the plan in the robot's frames: give --plan FILE");
  if (args.has("ucs") && (args.has("hand_eye") || args.has("pose")))
    throwInput("mesh", "--ucs and --hand-eye/--pose are two calibrations of the same camera: give one");
  if (args.has("pose") && !args.has("hand_eye"))
    throwInput("mesh", "--pose needs --hand-eye X.json (the camera on the flange)");
  checkOutputs(args, plan_path.empty() ? std::vector<NamedOutput>{} : std::vector<NamedOutput>{{plan_path, "--plan"}});
  // The plan's frame: the camera, with a hand-eye result the robot base, with a UCS result the user frame.
  PlanFrame frame;
  if (args.has("ucs")) frame = calib::readUcsPlanFrame(args.get("ucs"));
  if (args.has("hand_eye")) {
    std::optional<Eigen::Isometry3d> base_T_gripper;
    if (args.has("pose")) {
      std::optional<PoseConvention> c;
      if (args.has("convention")) c = parsePoseConvention(args.get("convention"), "mesh --convention");
      base_T_gripper = poseFromText(args.get("pose"), c, "mesh --pose");
    }
    frame = calib::handEyePlanFrame(calib::readHandEyeJson(args.get("hand_eye")), base_T_gripper, args.get("hand_eye"));
  }

  const auto t0 = std::chrono::steady_clock::now();
  const auto cloud = readScan(args, path);
  if (cloud->empty()) throwInput(path, "the cloud has no finite points");
  const MeshResult r = planMesh(*cloud, params);
  nlohmann::json j = meshResultToJson(r);
  j["file"] = path;
  j.update(unitJson(args));
  AtomicFileSet files;  // no result, no plan: never one output without the other
  if (!plan_path.empty()) {
    const Plan plan = meshPlan(r, params, frame);
    savePlan(plan, plan_path, files);
    j["plan"] = plan_path;
    j["plan_frame"] = plan.frame_name;
    j["welds"] = plan.welds.size();
  }
  j["total_ms"] = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  emitJson(args, j, files);
  return kExitOk;
}

}  // namespace wb::cli
