// weldbench-cli transform: camera points to robot base coordinates through a
// shooting pose and a hand-eye result (DESIGN §4; seed 000 §5.3, tables 7 -> 8).
#include <sstream>

#include "algorithms/core/atomic_file.h"
#include "algorithms/core/error.h"
#include "algorithms/core/pose_convention.h"
#include "app/cli/commands.h"
#include "calibration/handeye/handeye_io.h"
#include "calibration/pose/pose_csv.h"

namespace wb::cli {

std::string helpTransform() {
  return "usage: weldbench-cli transform --points P.csv --hand-eye X.json [--pose \"x,y,z,a,b,c\" --convention C]\n"
         "                               -o OUT.csv [--json FILE|-]\n\n"
         "Maps points measured in the camera (mm) to the robot base. Eye-in-hand (X.json has gripper_T_camera):\n"
         "p_base = base_T_gripper * gripper_T_camera * p, with base_T_gripper the shooting pose given by --pose.\n"
         "Eye-to-hand (X.json has base_T_camera): p_base = base_T_camera * p, and --pose is not used.\n"
         "Seed 000's shooting posture (-272.08, 647.67, 419.28, -174.76, 3.37, 20.09) is in the rpy convention\n"
         "(fanuc/yaskawa W,P,R: R = Rz(20.09) Ry(3.37) Rx(-174.76)); with Eq. 19 it turns table 7 into table 8.\n"
         "Writes OUT.csv with a header x,y,z. JSON keys: points, output, setup, base_T_camera.\n\n"
         "options:\n"
         "  --points <file>                points in the camera: a header naming x,y,z, or three numbers per line\n"
         "  --hand-eye <file>              a handeye JSON result (or any JSON with gripper_T_camera or base_T_camera)\n"
         "  --pose <values>                the shooting pose base_T_gripper, comma separated, in --convention's\n"
         "                                 values: 7 (quat x,y,z,qw,qx,qy,qz), 6 (kuka, rpy, ur) or 16 (matrix)\n"
         "  --convention <name>            quat, abb, kuka, fanuc, yaskawa, rpy, ur, matrix; needed for 6 values\n"
         "  --output, -o <file>            the points in the robot base, CSV x,y,z (required)\n"
         "  --json <file|->                a JSON summary (default: stdout)\n";
}

int runTransform(const Args& args) {
  args.checkKnownOptions({"points", "hand_eye", "pose", "convention", "output"});
  args.checkPositionalCount(0);
  if (!args.has("points")) throwInput("transform", "missing --points P.csv");
  if (!args.has("hand_eye")) throwInput("transform", "missing --hand-eye X.json");
  if (!args.has("output")) throwInput("transform", "missing -o OUT.csv");
  checkOutputs(args, {{args.get("output"), "-o"}});

  // The pose text first: it is what a user mistypes.
  std::optional<calib::Pose> pose;
  std::optional<PoseConvention> convention;
  if (args.has("convention")) convention = parsePoseConvention(args.get("convention"), "--convention");
  if (args.has("pose")) {
    pose = poseFromText(args.get("pose"), convention, "--pose");
  } else if (convention) {
    throwInput("transform", "--convention is given without --pose");
  }

  const calib::HandEyeTransform he = calib::readHandEyeJson(args.get("hand_eye"));
  const std::vector<Eigen::Vector3d> points = calib::readPointsCsv(args.get("points"));
  const auto base = calib::cameraPointsToBase(points, he, pose, args.get("hand_eye"));
  const std::string out = args.get("output");
  AtomicFileSet files;
  files.add(out, calib::formatPointsCsv(base));

  const calib::Pose base_T_camera = he.setup == calib::HandEyeSetup::kEyeInHand ? *pose * he.camera : he.camera;
  nlohmann::json j;
  j["points"] = points.size();
  j["output"] = out;
  j["setup"] = calib::setupName(he.setup);
  j["base_T_camera"] = calib::poseToJson(base_T_camera);
  if (convention) j["convention"] = poseConventionName(*convention);
  emitJson(args, j, files);
  return kExitOk;
}

}  // namespace wb::cli
