// weldbench-cli handeye: hand-eye calibration from pose files or images (DESIGN §4, issue 4).
#include <chrono>
#include <cstdlib>

#include "algorithms/core/atomic_file.h"
#include "algorithms/core/error.h"
#include "algorithms/core/number_text.h"
#include "app/cli/commands.h"
#include "calibration/handeye/handeye.h"
#include "calibration/handeye/handeye_images.h"
#include "calibration/handeye/handeye_io.h"
#include "calibration/handeye/handeye_points.h"
#include "calibration/pose/pose_csv.h"

namespace wb::cli {

namespace {

// "DEG,MM" -> (deg, mm), both >= 0 (target noise > 0).
std::pair<double, double> parseNoise(const Args& args, const std::string& key, std::pair<double, double> fallback,
                                     bool positive) {
  if (!args.has(key)) return fallback;
  const std::string text = args.get(key);
  std::string flag = key;
  std::replace(flag.begin(), flag.end(), '_', '-');
  const auto comma = text.find(',');
  const std::string a = text.substr(0, comma), b = comma == std::string::npos ? "" : text.substr(comma + 1);
  double deg = 0, mm = 0;
  if (comma == std::string::npos || !parseNumberText(a, deg) || !parseNumberText(b, mm) || !std::isfinite(deg) ||
      !std::isfinite(mm) || deg < 0 || mm < 0 || (positive && (deg == 0 || mm == 0)))
    throwInput(args.command, "--" + flag + " '" + text + "': expected DEG,MM (one standard deviation, " +
                                 (positive ? "both > 0" : "both >= 0") + "), e.g. 0.05,0.2");
  return {deg, mm};
}

std::optional<PoseConvention> conventionOption(const Args& args, const std::string& key) {
  if (!args.has(key)) return std::nullopt;
  std::string flag = key;
  std::replace(flag.begin(), flag.end(), '_', '-');
  return parsePoseConvention(args.get(key), "--" + flag);
}

// The target file may name its own convention in its header; an ambiguous
// a,b,c header falls back to --convention.
calib::PoseCsv readTargetCsv(const std::string& path, std::optional<PoseConvention> own,
                             std::optional<PoseConvention> fallback) {
  if (own) return calib::readPoseCsv(path, own);
  try {
    return calib::readPoseCsv(path, std::nullopt);
  } catch (const InputError& e) {
    if (fallback && std::string(e.what()).find("need a rotation convention") != std::string::npos)
      return calib::readPoseCsv(path, fallback);
    throw;
  }
}

}  // namespace

std::string helpHandeye() {
  const calib::HandEyeOptions d;  // the defaults, printed from the one place they are set
  const auto yes = [](bool b) { return std::string(b ? "true" : "false"); };
  const auto pair = [](double a, double b) { return formatNumber(a) + "," + formatNumber(b); };
  return "usage: weldbench-cli handeye --setup eye-in-hand|eye-to-hand --robot R.csv (--target T.csv | --images "
         "LIST.txt --grid G)\n"
         "                             [--convention C] [--method M] [--export PREFIX] [--json FILE|-]\n\n"
         "Hand-eye calibration. Robot poses are base_T_gripper (the flange in the base), target observations\n"
         "camera_T_target (the target in the camera, as solvePnP returns). Every OpenCV closed form (Tsai, Park,\n"
         "Horaud, Andreff, Daniilidis; Shah, Li) is tried as a start, the one with the smallest residual is refined\n"
         "with Ceres on both unknowns jointly (pose residuals weighted by the noise, robust loss; with images, the\n"
         "reprojection error of every target point), outlier poses are flagged and the result recomputed without\n"
         "them. Eye-in-hand solves gripper_T_camera and base_T_target; eye-to-hand base_T_camera and\n"
         "gripper_T_target. a_T_b maps coordinates in frame b to frame a; lengths in mm, angles in degrees.\n"
         "JSON keys: setup, gripper_T_camera + base_T_target (eye-in-hand) or base_T_camera + gripper_T_target\n"
         "(eye-to-hand), method, start_method, residuals (each pose, rotation_deg, translation_mm, normalized,\n"
         "outlier[, reprojection_rms_px]), rms_rotation_deg, rms_translation_mm, std_translation_mm, std_rotation_deg\n"
         "(one sigma per axis of the hand-eye transform), uncertainty (both transforms, max_correlation),\n"
         "initial (each closed form with its result and residual), warnings, reprojection_rms_px and intrinsics\n"
         "(images), point_rms_mm (3-D features), timing_ms.\n\n"
         "Pose CSV: a header row and one pose per line; columns x,y,z,qw,qx,qy,qz (quat/abb), x,y,z,a,b,c or the\n"
         "convention's own names (kuka a,b,c: R = Rz(a) Ry(b) Rx(c); fanuc/yaskawa/rpy w,p,r: R = Rz(r) Ry(p)\n"
         "Rx(w); ur x,y,z in metres and rx,ry,rz a rotation vector in radians) or m00..m33 (matrix).\n\n"
         "options:\n"
         "  --setup <eye-in-hand|eye-to-hand>  camera on the flange, or fixed with the target on the flange "
         "(required)\n"
         "  --robot <file>                 robot poses base_T_gripper, pose CSV (required)\n"
         "  --target <file>                target observations camera_T_target, pose CSV, one per robot row\n"
         "  --images <file>                instead of --target: one image path per line (relative to the list),\n"
         "                                 aligned with the robot rows\n"
         "  --grid <KIND:ROWSxCOLS:PITCH_MM[:MARKER_MM[:DICT]]>  the target in the images: circles, acircles,\n"
         "                                 modified (one large origin dot), chessboard (inner corners), charuco\n"
         "                                 (squares; marker default 0.75 pitch, DICT_6X6_250); required with --images\n"
         "  --intrinsics <fx,fy,cx,cy[,k1,k2,p1,p2[,k3]]|file.yaml|calibrate>  camera intrinsics in pixels, an\n"
         "                                 OpenCV YAML (camera_matrix, distortion_coefficients), or calibrate\n"
         "                                 them from the same images (default)\n"
         "  --skip-undetected <bool>       drop images without the target instead of failing (default false)\n"
         "  --points-3d <file>             instead of --target: 3-D target features measured in the camera (a\n"
         "                                 structured-light camera's sphere centres, cone apexes), CSV with columns\n"
         "                                 pose (1-based robot row),target_x,target_y,target_z,camera_x,camera_y,\n"
         "                                 camera_z in mm; solved on the 3-D point residuals\n"
         "  --convention <name>            rotation convention of the robot file (quat, abb, kuka, fanuc, yaskawa,\n"
         "                                 rpy, ur, matrix); default: from the header\n"
         "  --target-convention <name>     convention of the target file; default: from its header, else --convention\n"
         "  --method <name>                start: auto (best by residual, default), tsai, park, horaud, andreff,\n"
         "                                 daniilidis, shah, li\n"
         "  --refine <bool>                Ceres refinement after the closed form (default " +
         yes(d.refine) +
         ")\n"
         "  --reject-outliers <bool>       recompute without the poses that fail the residual test (default " +
         yes(d.reject_outliers) +
         ")\n"
         "  --robot-noise <DEG,MM>         one sigma of the robot poses, rotation and translation (default " +
         pair(d.noise.robot_rotation_deg, d.noise.robot_translation_mm) +
         ")\n"
         "  --target-noise <DEG,MM>        one sigma of the target poses (default " +
         pair(d.noise.target_rotation_deg, d.noise.target_translation_mm) +
         ")\n"
         "  --export <prefix>              also write PREFIX.yaml (OpenCV FileStorage), PREFIX_abb.txt (tooldata/\n"
         "                                 wobjdata), PREFIX_kuka.txt (TOOL_DATA/BASE_DATA), PREFIX_fanuc.txt\n"
         "                                 (UTOOL/UFRAME), PREFIX_ur.txt (set_tcp / frame pose)\n"
         "  --json <file|->                the JSON result (default: stdout)\n";
}

int runHandeye(const Args& args) {
  args.checkKnownOptions({"setup", "robot", "target", "images", "points_3d", "grid", "intrinsics", "skip_undetected",
                          "convention", "target_convention", "method", "refine", "reject_outliers", "robot_noise",
                          "target_noise", "export"});
  args.checkPositionalCount(0);
  if (!args.has("setup")) throwInput("handeye", "missing --setup eye-in-hand|eye-to-hand");
  if (!args.has("robot")) throwInput("handeye", "missing --robot R.csv (robot poses base_T_gripper)");
  const int sources = args.has("target") + args.has("images") + args.has("points_3d");
  if (sources != 1)
    throwInput("handeye", sources ? "give one of --target, --images and --points-3d"
                                  : "missing --target T.csv (or --images LIST.txt with --grid, or --points-3d P.csv)");
  if (args.has("images") && !args.has("grid"))
    throwInput("handeye", "--images needs --grid KIND:ROWSxCOLS:PITCH_MM (e.g. modified:10x10:25.4)");
  for (const char* key : {"grid", "intrinsics", "skip_undetected"})
    if (args.has(key) && !args.has("images")) {
      std::string flag = key;
      std::replace(flag.begin(), flag.end(), '_', '-');
      throwInput("handeye", "--" + flag + " is only used with --images");
    }

  // Everything the user typed is checked before any file is read.
  const calib::HandEyeSetup setup = calib::parseSetup(args.get("setup"), "--setup");
  const auto robot_conv = conventionOption(args, "convention");
  const auto target_conv = conventionOption(args, "target_convention");
  calib::HandEyeOptions options;  // its initialisers are the defaults (the help text prints them)
  options.method = args.get("method", options.method);
  std::transform(options.method.begin(), options.method.end(), options.method.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  if (options.method != "auto" && std::find(calib::closedFormNames().begin(), calib::closedFormNames().end(),
                                            options.method) == calib::closedFormNames().end())
    throwInput("--method", "unknown method '" + args.get("method") +
                               "' (expected auto, tsai, park, horaud, andreff, daniilidis, shah or li)");
  options.refine = parseBoolOption(args, "refine", options.refine);
  options.reject_outliers = parseBoolOption(args, "reject_outliers", options.reject_outliers);
  const calib::PoseNoise& n0 = options.noise;
  const auto rn = parseNoise(args, "robot_noise", {n0.robot_rotation_deg, n0.robot_translation_mm}, false);
  const auto tn = parseNoise(args, "target_noise", {n0.target_rotation_deg, n0.target_translation_mm}, true);
  options.noise = {rn.first, rn.second, tn.first, tn.second};
  std::optional<calib::GridSpec> grid;
  if (args.has("grid")) grid = calib::parseGridSpec(args.get("grid"), "--grid");
  std::optional<calib::Intrinsics> intrinsics;
  if (args.has("intrinsics") && args.get("intrinsics") != "calibrate")
    intrinsics = calib::parseIntrinsics(args.get("intrinsics"), "--intrinsics");

  std::vector<NamedOutput> outputs;
  const std::string prefix = args.get("export");
  if (args.has("export"))
    for (const char* suffix : {".yaml", "_abb.txt", "_kuka.txt", "_fanuc.txt", "_ur.txt"})
      outputs.push_back({prefix + suffix, "--export"});
  checkOutputs(args, outputs);

  const auto t0 = std::chrono::steady_clock::now();
  const std::string robot_path = args.get("robot");
  const calib::PoseCsv robot = calib::readPoseCsv(robot_path, robot_conv);
  nlohmann::json j;
  calib::HandEyeResult result;
  if (args.has("target")) {
    const std::string target_path = args.get("target");
    const calib::PoseCsv target = readTargetCsv(target_path, target_conv, robot_conv);
    if (robot.poses.size() != target.poses.size())
      throwInput(target_path, "has " + std::to_string(target.poses.size()) + " poses but " + robot_path + " has " +
                                  std::to_string(robot.poses.size()) + "; the rows must be aligned one to one");
    calib::HandEyeData data;
    data.setup = setup;
    data.base_T_gripper = robot.poses;
    data.camera_T_target = target.poses;
    data.source = robot_path;
    result = calib::solveHandEye(data, options);
    j = calib::handEyeResultToJson(result);
    j["target"] = target_path;
    j["target_convention"] = poseConventionName(target.convention);
  } else if (args.has("points_3d")) {
    const std::string path = args.get("points_3d");
    const auto obs = calib::readPointObservationsCsv(path, robot.poses.size());
    const calib::PointHandEyeResult r = calib::solveHandEyeFromPoints(setup, robot.poses, obs, options, path);
    result = r.result;
    j = calib::handEyeResultToJson(result);
    j["points_3d"] = path;
    j["pose_stage"] = {{"method", r.pose_stage.method},
                       {"rms_rotation_deg", r.pose_stage.rms_rotation_deg},
                       {"rms_translation_mm", r.pose_stage.rms_translation_mm}};
  } else {
    const std::string list = args.get("images");
    calib::ImageHandEyeData data;
    data.setup = setup;
    data.base_T_gripper = robot.poses;
    data.image_paths = calib::readImageList(list, &data.list_lines);
    data.grid = *grid;
    data.intrinsics = intrinsics;
    data.skip_undetected = parseBoolOption(args, "skip_undetected", false);
    data.source = list;
    const calib::ImageHandEyeResult r = calib::solveHandEyeFromImages(data, options);
    result = r.result;
    j = calib::handEyeResultToJson(result);
    j["images"] = list;
    j["grid"] = data.grid.text;
    const auto& k = r.intrinsics;
    j["intrinsics"] = {{"fx", k.fx},
                       {"fy", k.fy},
                       {"cx", k.cx},
                       {"cy", k.cy},
                       {"dist", {k.dist[0], k.dist[1], k.dist[2], k.dist[3], k.dist[4]}},
                       {"calibrated", r.intrinsics_calibrated}};
    if (r.intrinsics_calibrated) j["intrinsics"]["rms_px"] = r.intrinsics_rms_px;
    j["skipped"] = r.skipped;
    j["pose_stage"] = {{"method", r.pose_stage.method},
                       {"rms_rotation_deg", r.pose_stage.rms_rotation_deg},
                       {"rms_translation_mm", r.pose_stage.rms_translation_mm}};
  }
  j["robot"] = robot_path;
  j["convention"] = poseConventionName(robot.convention);
  j["noise"] = {{"robot_rotation_deg", options.noise.robot_rotation_deg},
                {"robot_translation_mm", options.noise.robot_translation_mm},
                {"target_rotation_deg", options.noise.target_rotation_deg},
                {"target_translation_mm", options.noise.target_translation_mm}};

  AtomicFileSet files;  // the five exports with the JSON, or none
  if (args.has("export")) {
    const std::string texts[] = {calib::handEyeOpenCvYaml(result), calib::handEyeAbbText(result),
                                 calib::handEyeKukaText(result), calib::handEyeFanucText(result),
                                 calib::handEyeUrText(result)};
    nlohmann::json written = nlohmann::json::array();
    for (std::size_t i = 0; i < outputs.size(); ++i) {
      files.add(outputs[i].path, texts[i]);
      written.push_back(outputs[i].path);
    }
    j["exports"] = written;
  }
  j["timing_ms"] = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  emitJson(args, j, files);
  return kExitOk;
}

}  // namespace wb::cli
