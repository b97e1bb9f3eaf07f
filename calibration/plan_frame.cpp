#include "calibration/plan_frame.h"

#include "algorithms/core/atomic_file.h"
#include "algorithms/core/error.h"

namespace wb::calib {

PlanFrame handEyePlanFrame(const HandEyeTransform& hand_eye, const std::optional<Pose>& base_T_gripper,
                           const std::string& source) {
  PlanFrame f;
  f.name = "base";
  if (hand_eye.setup == HandEyeSetup::kEyeInHand) {
    if (!base_T_gripper)
      throwInput(source,
                 "eye-in-hand (gripper_T_camera): give the shooting pose base_T_gripper with --pose "
                 "\"x,y,z,a,b,c\" --convention C");
    f.frame_T_camera = *base_T_gripper * hand_eye.camera;
  } else {
    if (base_T_gripper) throwInput(source, "eye-to-hand (base_T_camera): the camera is fixed, --pose does not apply");
    f.frame_T_camera = hand_eye.camera;
  }
  return f;
}

PlanFrame ucsPlanFrame(const ucs::SavedUcs& saved, const std::string& source) {
  if (!saved.has_robot)
    throwInput(source, "has no base_T_camera: calibrate the user frame with the taught points (ucs --robot)");
  PlanFrame f;
  f.name = "ucs";
  f.base_T_frame = saved.base_T_ucs;
  f.frame_T_camera = saved.base_T_ucs.inverse() * saved.base_T_camera;
  return f;
}

PlanFrame readUcsPlanFrame(const std::string& path) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(readFile(path));
  } catch (const nlohmann::json::exception& e) {
    throwInput(path, std::string("not valid JSON (") + e.what() + ")");
  }
  return ucsPlanFrame(ucs::parseUcsResult(j, path), path);
}

}  // namespace wb::calib
