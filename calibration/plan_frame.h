#pragma once
// The frame a plan made from a scan is written in (PlanFrame), from the
// calibrations that place the camera in the robot's frames. The one way the
// CLI (`mesh --hand-eye --pose`) and the GUI's planning pages build it.
//   hand-eye, eye-in-hand:  base_T_camera = base_T_gripper · gripper_T_camera
//                           (seed 000 Eq. 18; base_T_gripper the shooting pose)
//   hand-eye, eye-to-hand:  base_T_camera from the result (no pose)
//   UCS result:             the taught user frame: base_T_frame = base_T_ucs,
//                           frame_T_camera = base_T_ucs⁻¹ · base_T_camera
#include <optional>
#include <string>

#include "algorithms/planning/plan.h"
#include "calibration/handeye/handeye_io.h"
#include "calibration/ucs/ucs_calibration.h"

namespace wb::calib {

// Frame "base". Eye-in-hand needs the shooting pose, eye-to-hand refuses
// one: InputError naming `source` (the hand-eye file) otherwise.
PlanFrame handEyePlanFrame(const HandEyeTransform& hand_eye, const std::optional<Pose>& base_T_gripper,
                           const std::string& source);

// Frame "ucs". The result must hold base_T_camera (calibrated with taught
// points): InputError naming `source` otherwise.
PlanFrame ucsPlanFrame(const ucs::SavedUcs& saved, const std::string& source);
// Reads a saved UCS result (`weldbench-cli ucs --json`, the UCS page's Save).
PlanFrame readUcsPlanFrame(const std::string& path);

}  // namespace wb::calib
