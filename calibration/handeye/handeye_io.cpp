#include "calibration/handeye/handeye_io.h"

#include <cctype>
#include <cstdio>
#include <opencv2/core.hpp>
#include <opencv2/core/eigen.hpp>

#include "algorithms/core/atomic_file.h"
#include "algorithms/core/error.h"
#include "algorithms/core/json_input.h"
#include "algorithms/core/pose_convention.h"

namespace wb::calib {

namespace {

nlohmann::json vec(const Eigen::Vector3d& v) { return nlohmann::json::array({v.x(), v.y(), v.z()}); }

std::string num(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  std::string s = buf;
  if (s == "-0" || s.find_first_not_of("-0.") == std::string::npos) s = s[0] == '-' ? s.substr(1) : s;
  return s;
}

std::string list(const std::vector<double>& v, std::size_t from, std::size_t to, int decimals) {
  std::string s;
  for (std::size_t i = from; i < to; ++i) s += (i > from ? "," : "") + num(v[i], decimals);
  return s;
}

bool eyeInHand(const HandEyeResult& r) { return r.setup == HandEyeSetup::kEyeInHand; }

// The tool (on the flange) and the frame (in the base) of the result.
const Pose& toolOf(const HandEyeResult& r) { return eyeInHand(r) ? r.hand_eye : r.world; }
const Pose& frameOf(const HandEyeResult& r) { return eyeInHand(r) ? r.world : r.hand_eye; }
std::string toolName(const HandEyeResult& r) { return eyeInHand(r) ? "Camera" : "Target"; }
std::string frameName(const HandEyeResult& r) { return eyeInHand(r) ? "Target" : "Camera"; }

std::string header(const HandEyeResult& r, const char* comment, const std::string& units) {
  std::string s;
  s += std::string(comment) + " WeldBench hand-eye calibration (" + setupName(r.setup) + ", " + r.method + ")\n";
  s += std::string(comment) + " tool  = " + (eyeInHand(r) ? "gripper_T_camera" : "gripper_T_target") +
       ", frame = " + (eyeInHand(r) ? "base_T_target" : "base_T_camera") + "; " + units + "\n";
  s += std::string(comment) + " residual RMS " + num(r.rms_rotation_deg, 4) + " deg, " + num(r.rms_translation_mm, 3) +
       " mm over " + std::to_string(r.residuals.size() - r.outliers) + " poses\n";
  return s;
}

}  // namespace

nlohmann::json handEyeResultToJson(const HandEyeResult& r) {
  nlohmann::json j;
  const char* x = handEyeKey(r.setup);
  const char* z = worldKey(r.setup);
  j["setup"] = setupName(r.setup);
  j[x] = poseToJson(r.hand_eye);
  j[z] = poseToJson(r.world);
  j["method"] = r.method;
  j["start_method"] = r.start_method;
  j["refined"] = r.refined;
  j["poses"] = r.residuals.size();
  j["outliers"] = r.outliers;
  nlohmann::json res = nlohmann::json::array();
  for (std::size_t i = 0; i < r.residuals.size(); ++i) {
    const auto& p = r.residuals[i];
    nlohmann::json e = {{"pose", p.index >= 0 ? p.index + 1 : static_cast<int>(i) + 1},
                        {"rotation_deg", p.rotation_deg},
                        {"translation_mm", p.translation_mm},
                        {"normalized", p.normalized},
                        {"outlier", p.outlier}};
    if (p.reprojection_rms_px >= 0) e["reprojection_rms_px"] = p.reprojection_rms_px;
    if (p.point_rms_mm >= 0) e["point_rms_mm"] = p.point_rms_mm;
    res.push_back(e);
  }
  j["residuals"] = res;
  j["rms_rotation_deg"] = r.rms_rotation_deg;
  j["rms_translation_mm"] = r.rms_translation_mm;
  j["std_translation_mm"] = vec(r.hand_eye_std.std_translation_mm);
  j["std_rotation_deg"] = vec(r.hand_eye_std.std_rotation_deg);
  j["uncertainty"] = {
      {x,
       {{"std_translation_mm", vec(r.hand_eye_std.std_translation_mm)},
        {"std_rotation_deg", vec(r.hand_eye_std.std_rotation_deg)}}},
      {z,
       {{"std_translation_mm", vec(r.world_std.std_translation_mm)},
        {"std_rotation_deg", vec(r.world_std.std_rotation_deg)}}},
      {"variance_factor", r.variance_factor},
      {"noise_scale", r.noise_scale},
      {"max_correlation", r.max_correlation},
      {"max_correlation_between", r.max_correlation_between},
      {"note", "one standard deviation per axis; rotations about the axes of the frame each transform maps to"}};
  if (r.reprojection_rms_px >= 0) j["reprojection_rms_px"] = r.reprojection_rms_px;
  if (r.point_rms_mm >= 0) j["point_rms_mm"] = r.point_rms_mm;
  nlohmann::json init = nlohmann::json::array();
  for (const auto& c : r.initial) {
    nlohmann::json e = {{"method", c.method}, {"ok", c.ok}};
    if (c.ok) {
      e[x] = poseToJson(c.hand_eye);
      e[z] = poseToJson(c.world);
      e["rms_rotation_deg"] = c.rms_rotation_deg;
      e["rms_translation_mm"] = c.rms_translation_mm;
      e["median_normalized"] = c.median_normalized;
      if (c.reprojection_rms_px >= 0) e["reprojection_rms_px"] = c.reprojection_rms_px;
      if (c.point_rms_mm >= 0) e["point_rms_mm"] = c.point_rms_mm;
    } else {
      e["error"] = c.error;
    }
    init.push_back(e);
  }
  j["initial"] = init;
  j["iterations"] = r.iterations;
  j["warnings"] = r.warnings;
  j["frames"] = std::string(x) + " maps " +
                (eyeInHand(r) ? "camera coordinates to gripper (flange)" : "camera coordinates to base") +
                " coordinates; " + z + " maps target coordinates to " + (eyeInHand(r) ? "base" : "gripper (flange)") +
                " coordinates (a_T_b maps b to a)";
  return j;
}

HandEyeTransform parseHandEyeJson(const std::string& text, const std::string& path) {
  const nlohmann::json j = parseJson(text, path);
  if (!j.is_object()) throwInput(path, "expected a JSON object with gripper_T_camera or base_T_camera");
  const bool eih = j.contains("gripper_T_camera"), eth = j.contains("base_T_camera");
  if (eih == eth)
    throwInput(path, eih ? "has both gripper_T_camera and base_T_camera; expected one"
                         : "has neither gripper_T_camera (eye-in-hand) nor base_T_camera (eye-to-hand)");
  HandEyeTransform t;
  t.setup = eih ? HandEyeSetup::kEyeInHand : HandEyeSetup::kEyeToHand;
  const char* key = eih ? "gripper_T_camera" : "base_T_camera";
  t.camera = poseFromJson(j[key], path + ": " + key);
  return t;
}

HandEyeTransform readHandEyeJson(const std::string& path) { return parseHandEyeJson(readFile(path), path); }

std::vector<Eigen::Vector3d> cameraPointsToBase(const std::vector<Eigen::Vector3d>& camera_points,
                                                const HandEyeTransform& hand_eye,
                                                const std::optional<Pose>& base_T_gripper, const std::string& source) {
  Pose base_T_camera;
  if (hand_eye.setup == HandEyeSetup::kEyeInHand) {
    if (!base_T_gripper)
      throwInput(source, "an eye-in-hand result needs the shooting pose (base_T_gripper) given with --pose");
    base_T_camera = *base_T_gripper * hand_eye.camera;
  } else {
    if (base_T_gripper)
      throwInput(source, "an eye-to-hand result has a fixed camera (base_T_camera); --pose is not used, leave it out");
    base_T_camera = hand_eye.camera;
  }
  std::vector<Eigen::Vector3d> out;
  out.reserve(camera_points.size());
  for (const auto& p : camera_points) out.push_back(base_T_camera * p);
  return out;
}

std::string handEyeOpenCvYaml(const HandEyeResult& r) {
  cv::FileStorage fs(".yaml", cv::FileStorage::WRITE | cv::FileStorage::MEMORY);
  auto mat = [](const Pose& p) {
    cv::Mat m;
    const Eigen::Matrix4d e = p.matrix();
    cv::eigen2cv(e, m);
    return m;
  };
  auto v3 = [](const Eigen::Vector3d& v) { return cv::Mat(cv::Vec3d(v.x(), v.y(), v.z())); };
  fs << "setup" << setupName(r.setup);
  fs << "units"
     << "mm, deg";
  fs << "method" << r.method;
  fs << handEyeKey(r.setup) << mat(r.hand_eye);
  fs << worldKey(r.setup) << mat(r.world);
  fs << "rms_rotation_deg" << r.rms_rotation_deg;
  fs << "rms_translation_mm" << r.rms_translation_mm;
  fs << "std_translation_mm" << v3(r.hand_eye_std.std_translation_mm);
  fs << "std_rotation_deg" << v3(r.hand_eye_std.std_rotation_deg);
  fs << "poses" << static_cast<int>(r.residuals.size());
  fs << "outliers" << r.outliers;
  if (r.reprojection_rms_px >= 0) fs << "reprojection_rms_px" << r.reprojection_rms_px;
  return fs.releaseAndGetString();
}

std::string handEyeAbbText(const HandEyeResult& r) {
  const auto t = poseToValues(toolOf(r), PoseConvention::Quaternion);
  const auto f = poseToValues(frameOf(r), PoseConvention::Quaternion);
  std::string s = header(r, "!", "mm, quaternion q1..q4 (q1 scalar)");
  s += "! The load data of the tool are placeholders: enter the real mass and centre of gravity.\n";
  s += "PERS tooldata t" + toolName(r) + ":=[TRUE,[[" + list(t, 0, 3, 3) + "],[" + list(t, 3, 7, 7) +
       "]],[0.5,[0,0,1],[1,0,0,0],0,0,0]];\n";
  s += "PERS wobjdata wobj" + frameName(r) + ":=[FALSE,TRUE,\"\",[[" + list(f, 0, 3, 3) + "],[" + list(f, 3, 7, 7) +
       "]],[[0,0,0],[1,0,0,0]]];\n";
  return s;
}

std::string handEyeKukaText(const HandEyeResult& r) {
  const auto t = poseToValues(toolOf(r), PoseConvention::Kuka);
  const auto f = poseToValues(frameOf(r), PoseConvention::Kuka);
  std::string s = header(r, ";", "mm, A,B,C in deg with R = Rz(A) Ry(B) Rx(C)");
  auto frame = [](const std::vector<double>& v) {
    return "{X " + num(v[0], 3) + ",Y " + num(v[1], 3) + ",Z " + num(v[2], 3) + ",A " + num(v[3], 4) + ",B " +
           num(v[4], 4) + ",C " + num(v[5], 4) + "}";
  };
  s += "TOOL_DATA[1]=" + frame(t) + " ; " + toolName(r) + "\n";
  s += "BASE_DATA[1]=" + frame(f) + " ; " + frameName(r) + "\n";
  return s;
}

std::string handEyeFanucText(const HandEyeResult& r) {
  const auto t = poseToValues(toolOf(r), PoseConvention::Rpy);
  const auto f = poseToValues(frameOf(r), PoseConvention::Rpy);
  std::string s = header(r, "!", "mm, W,P,R in deg about the fixed X, Y, Z axes");
  auto frame = [](const std::vector<double>& v) {
    return "X " + num(v[0], 3) + "  Y " + num(v[1], 3) + "  Z " + num(v[2], 3) + "  W " + num(v[3], 4) + "  P " +
           num(v[4], 4) + "  R " + num(v[5], 4);
  };
  s += "UTOOL[1] (" + toolName(r) + "):  " + frame(t) + "\n";
  s += "UFRAME[1] (" + frameName(r) + "): " + frame(f) + "\n";
  return s;
}

std::string handEyeUrText(const HandEyeResult& r) {
  const auto t = poseToValues(toolOf(r), PoseConvention::UR);
  const auto f = poseToValues(frameOf(r), PoseConvention::UR);
  std::string s = header(r, "#", "metres and rotation vector in radians");
  std::string frame = frameName(r);
  frame[0] = static_cast<char>(std::tolower(frame[0]));
  s += "set_tcp(p[" + list(t, 0, 3, 6) + "," + list(t, 3, 6, 6) + "])  # " + toolName(r) + "\n";
  s += frame + "_frame = p[" + list(f, 0, 3, 6) + "," + list(f, 3, 6, 6) + "]\n";
  return s;
}

}  // namespace wb::calib
