// Placing a plan from a scan (issue 21): placePlan, the camera-frame test,
// and the frames built from a hand-eye result with the shooting pose and from
// a UCS result, against transforms worked out by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "algorithms/core/error.h"
#include "algorithms/core/math_constants.h"
#include "calibration/plan_frame.h"

namespace {

using wb::kPi;

Eigen::Isometry3d transform(const Eigen::Vector3d& t, double deg, const Eigen::Vector3d& axis) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(deg * kPi / 180, axis).toRotationMatrix();
  T.translation() = t;
  return T;
}

wb::Plan cameraPlan() {
  wb::Plan plan;
  plan.source = "scan plan";
  plan.frame_name = "camera";
  wb::PlanWeld w;
  w.id = "tack";
  w.process = wb::WeldProcess::Spot;
  wb::PlanPose p;
  p.p = {1, 2, 3};
  w.poses.push_back(p);
  plan.welds.push_back(w);
  return plan;
}

std::string matrixJson(const Eigen::Isometry3d& T) {
  std::string s = "[";
  for (int r = 0; r < 4; ++r) {
    s += r ? ",[" : "[";
    for (int c = 0; c < 4; ++c) {
      char buf[40];
      std::snprintf(buf, sizeof buf, "%s%.17g", c ? "," : "", T.matrix()(r, c));
      s += buf;
    }
    s += "]";
  }
  return s + "]";
}

TEST(PlanFrame, CameraFrameIsToldByTheName) {
  wb::Plan plan = cameraPlan();
  EXPECT_TRUE(wb::isCameraFrame(plan));
  plan.frame_name = "CAMERA";
  EXPECT_TRUE(wb::isCameraFrame(plan));
  for (const char* other : {"base", "ucs", "camera2", "cam", ""}) {
    plan.frame_name = other;
    EXPECT_FALSE(wb::isCameraFrame(plan)) << other;
  }
}

TEST(PlanFrame, PlacePlanMapsEveryPose) {
  wb::PlanFrame f;
  f.name = "fixture";
  f.base_T_frame = transform({0, 0, 50}, 0, Eigen::Vector3d::UnitZ());
  f.frame_T_camera = transform({10, 0, 0}, 90, Eigen::Vector3d::UnitZ());
  const wb::Plan placed = wb::placePlan(cameraPlan(), f);
  EXPECT_EQ(placed.frame_name, "fixture");
  EXPECT_NEAR((placed.base_T_frame.translation() - Eigen::Vector3d(0, 0, 50)).norm(), 0, 1e-12);
  // Rz(90°)·(1, 2, 3) + (10, 0, 0) = (-2, 1, 3) + (10, 0, 0).
  EXPECT_NEAR((placed.welds[0].poses[0].p - Eigen::Vector3d(8, 1, 3)).norm(), 0, 1e-12);
  // The tool's X turns to +Y.
  EXPECT_NEAR((placed.welds[0].poses[0].q * Eigen::Vector3d::UnitX() - Eigen::Vector3d::UnitY()).norm(), 0, 1e-12);
  // A plan in another frame is not placed twice.
  EXPECT_THROW(wb::placePlan(placed, f), wb::InputError);
}

TEST(PlanFrame, HandEyeEyeInHandNeedsTheShootingPose) {
  wb::calib::HandEyeTransform he{wb::calib::HandEyeSetup::kEyeInHand,
                                 transform({0, 0, 100}, 0, Eigen::Vector3d::UnitZ())};
  // The flange at (500, 0, 0) turned half about X: the camera 100 mm along the flange's Z ends at z = -100.
  const Eigen::Isometry3d base_T_gripper = transform({500, 0, 0}, 180, Eigen::Vector3d::UnitX());
  const wb::PlanFrame f = wb::calib::handEyePlanFrame(he, base_T_gripper, "he.json");
  EXPECT_EQ(f.name, "base");
  EXPECT_TRUE(f.base_T_frame.isApprox(Eigen::Isometry3d::Identity()));
  EXPECT_NEAR((f.frame_T_camera * Eigen::Vector3d::Zero() - Eigen::Vector3d(500, 0, -100)).norm(), 0, 1e-9);
  EXPECT_NEAR((f.frame_T_camera * Eigen::Vector3d(0, 0, 10) - Eigen::Vector3d(500, 0, -110)).norm(), 0, 1e-9);
  try {
    wb::calib::handEyePlanFrame(he, std::nullopt, "he.json");
    FAIL();
  } catch (const wb::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("he.json"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("shooting pose"), std::string::npos) << e.what();
  }
}

TEST(PlanFrame, HandEyeEyeToHandTakesNoPose) {
  wb::calib::HandEyeTransform he{wb::calib::HandEyeSetup::kEyeToHand,
                                 transform({0, 0, 1000}, 180, Eigen::Vector3d::UnitX())};
  const wb::PlanFrame f = wb::calib::handEyePlanFrame(he, std::nullopt, "fixed.json");
  EXPECT_EQ(f.name, "base");
  EXPECT_NEAR((f.frame_T_camera * Eigen::Vector3d(0, 0, 400) - Eigen::Vector3d(0, 0, 600)).norm(), 0, 1e-9);
  EXPECT_THROW(wb::calib::handEyePlanFrame(he, Eigen::Isometry3d::Identity(), "fixed.json"), wb::InputError);
}

TEST(PlanFrame, UcsResultGivesTheTaughtUserFrame) {
  wb::ucs::SavedUcs saved;
  saved.has_robot = true;
  saved.base_T_ucs = transform({100, 200, 0}, 90, Eigen::Vector3d::UnitZ());
  saved.base_T_camera = transform({0, 0, 1000}, 180, Eigen::Vector3d::UnitX());
  saved.camera_T_ucs = saved.base_T_camera.inverse() * saved.base_T_ucs;
  const wb::PlanFrame f = wb::calib::ucsPlanFrame(saved, "ucs.json");
  EXPECT_EQ(f.name, "ucs");
  EXPECT_TRUE(f.base_T_frame.isApprox(saved.base_T_ucs));
  // Camera (0, 0, 500) is base (0, 0, 500); in the UCS Rz(-90°)·((0, 0, 500) - (100, 200, 0)) = (-200, 100, 500).
  EXPECT_NEAR((f.frame_T_camera * Eigen::Vector3d(0, 0, 500) - Eigen::Vector3d(-200, 100, 500)).norm(), 0, 1e-9);

  // The same from a saved file, as `ucs --json` writes the keys.
  const auto path = std::filesystem::temp_directory_path() / "wb_plan_frame_ucs.json";
  std::ofstream(path) << "{\"camera_T_ucs\": " << matrixJson(saved.camera_T_ucs)
                      << ", \"base_T_ucs\": " << matrixJson(saved.base_T_ucs)
                      << ", \"base_T_camera\": " << matrixJson(saved.base_T_camera) << "}";
  const wb::PlanFrame read = wb::calib::readUcsPlanFrame(path.string());
  std::filesystem::remove(path);
  EXPECT_EQ(read.name, "ucs");
  EXPECT_NEAR((read.frame_T_camera * Eigen::Vector3d(0, 0, 500) - Eigen::Vector3d(-200, 100, 500)).norm(), 0, 1e-9);

  // Without taught points the camera is not placed in the base: refused.
  saved.has_robot = false;
  EXPECT_THROW(wb::calib::ucsPlanFrame(saved, "ucs.json"), wb::InputError);
}

}  // namespace
