// The options that place a planner's plan in the robot's frames (--hand-eye
// with --pose, or --ucs), shared by every planning command.
#include <optional>

#include "algorithms/core/error.h"
#include "algorithms/core/pose_convention.h"
#include "app/cli/commands.h"
#include "calibration/handeye/handeye_io.h"
#include "calibration/plan_frame.h"

namespace wb::cli {

const std::vector<std::string> kPlanFrameKeys = {"plan", "pose", "convention", "hand_eye", "ucs"};

std::string planFrameHelp(const std::string& plan_text) {
  return "  --plan <file>                  also write " + plan_text +
         "; in the camera frame, or with\n"
         "                                 --hand-eye in the robot base frame (seed 000 Eq. 18)\n"
         "  --hand-eye <file>              a handeye result: gripper_T_camera (eye-in-hand, needs --pose) or\n"
         "                                 base_T_camera (eye-to-hand)\n"
         "  --ucs <file>                   a ucs result with taught points (ucs --robot --json): the plan in the\n"
         "                                 taught user frame \"ucs\" (base_T_frame = base_T_ucs)\n"
         "  --pose <values>                eye-in-hand: the shooting pose base_T_gripper, comma-separated, as\n"
         "                                 transform takes it: 7 (quat), 6 (kuka, rpy, ur) or 16 (matrix) values\n"
         "  --convention <name>            of --pose: " +
         knownPoseConventionNames() + "; needed for 6 values\n";
}

PlanFrame planFrameFrom(const Args& args, const std::string& command) {
  if (args.has("plan") && args.get("plan").empty()) throwInput(command, "--plan needs a file name");
  if ((args.has("pose") || args.has("hand_eye") || args.has("convention") || args.has("ucs")) && !args.has("plan"))
    throwInput(command,
               "--pose, --convention, --hand-eye and --ucs place the plan in the robot's frames: give --plan FILE");
  if (args.has("ucs") && (args.has("hand_eye") || args.has("pose")))
    throwInput(command, "--ucs and --hand-eye/--pose are two calibrations of the same camera: give one");
  if (args.has("pose") && !args.has("hand_eye"))
    throwInput(command, "--pose needs --hand-eye X.json (the camera on the flange)");
  // The plan's frame: the camera, with a hand-eye result the robot base, with a UCS result the user frame.
  PlanFrame frame;
  if (args.has("ucs")) frame = calib::readUcsPlanFrame(args.get("ucs"));
  if (args.has("hand_eye")) {
    std::optional<Eigen::Isometry3d> base_T_gripper;
    if (args.has("pose")) {
      std::optional<PoseConvention> c;
      if (args.has("convention")) c = parsePoseConvention(args.get("convention"), command + " --convention");
      base_T_gripper = poseFromText(args.get("pose"), c, command + " --pose");
    }
    frame = calib::handEyePlanFrame(calib::readHandEyeJson(args.get("hand_eye")), base_T_gripper, args.get("hand_eye"));
  }
  return frame;
}

std::string planOutputFrom(const Args& args) {
  const std::string plan_path = args.get("plan");
  checkOutputs(args, plan_path.empty() ? std::vector<NamedOutput>{} : std::vector<NamedOutput>{{plan_path, "--plan"}});
  return plan_path;
}

std::optional<Plan> addPlanOutput(const Args& args, nlohmann::json& j, AtomicFileSet& files,
                                  const std::function<Plan()>& make) {
  const std::string plan_path = args.get("plan");
  if (plan_path.empty()) return std::nullopt;
  Plan plan = make();
  savePlan(plan, plan_path, files);
  j["plan"] = plan_path;
  j["plan_frame"] = plan.frame_name;
  return plan;
}

}  // namespace wb::cli
