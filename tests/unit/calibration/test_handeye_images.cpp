// Targets in images: each grid kind rendered through a known camera pose and
// found again (pose against the rendering's truth), hand-eye from rendered
// images (truth known), bad inputs (grid text, intrinsics, an image without a
// target), and robot_cal_tools' real 15-image eye-in-hand set.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <opencv2/aruco/charuco.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <random>

#include "algorithms/core/error.h"
#include "calibration/handeye/handeye_images.h"
#include "tests/unit/calibration/board_render.h"

namespace wb::calib {
namespace {

namespace fs = std::filesystem;

const Intrinsics kCamera = [] {
  Intrinsics k;
  k.fx = 1400, k.fy = 1400, k.cx = 640, k.cy = 480;
  return k;
}();

// A view of the board's centre from `distance` mm, tilted; `front_z` says
// whether the target's +z points towards the camera (modified grid) or away.
Pose viewOf(const GridSpec& s, double distance, const Eigen::Vector3d& tilt_deg, double spin_deg, bool z_to_camera) {
  Eigen::Vector3d centre;
  switch (s.kind) {
    case GridKind::kChessboard:
      centre = {(s.cols - 1) * s.pitch_mm / 2, (s.rows - 1) * s.pitch_mm / 2, 0};
      break;
    case GridKind::kAsymmetricCircles:
      centre = {(2 * s.cols - 1) * s.pitch_mm / 2, (s.rows - 1) * s.pitch_mm / 2, 0};
      break;
    case GridKind::kCharuco:
      centre = {s.cols * s.pitch_mm / 2, s.rows * s.pitch_mm / 2, 0};
      break;
    default:
      centre = {(s.cols - 1) * s.pitch_mm / 2, (s.rows - 1) * s.pitch_mm / 2, 0};
  }
  Eigen::Matrix3d R = expRotation(tilt_deg * kPi / 180) * Eigen::AngleAxisd(rad(spin_deg), Eigen::Vector3d::UnitZ());
  if (z_to_camera) R = R * Eigen::AngleAxisd(kPi, Eigen::Vector3d::UnitX()).toRotationMatrix();
  // camera_T_target maps the centre to (0, 0, distance).
  return makePose(R, Eigen::Vector3d(0, 0, distance) - R * centre);
}

struct KindCase {
  const char* grid;
  bool z_to_camera;
  bool oriented;  // the detection fixes the target frame (symmetric circle grids may be turned by 180 deg)
};

TEST(GridTarget, EveryKindIsFoundAndGivesTheRenderedPose) {
  const KindCase cases[] = {{"chessboard:6x9:25", false, true},
                            {"circles:7x9:20", false, false},
                            {"acircles:7x5:15", false, true},
                            {"modified:10x10:20", true, true},
                            {"charuco:5x7:30:22", false, true}};
  for (const auto& kc : cases) {
    const GridSpec spec = parseGridSpec(kc.grid, "--grid");
    const Board board = drawBoard(spec, 80);
    for (int view = 0; view < 3; ++view) {
      const Pose truth = viewOf(spec, 600 + 80 * view, Eigen::Vector3d(10.0 * view, -15 + 12.0 * view, 0),
                                -20 + 25.0 * view, kc.z_to_camera);
      const cv::Mat image = render(board, kCamera, truth);
      const auto d = detectTarget(image, spec);
      ASSERT_TRUE(d.has_value()) << kc.grid << " view " << view;
      const Pose seen = solveTargetPose(*d, kCamera);
      EXPECT_LT(reprojectionRms(*d, kCamera, seen), 0.3) << kc.grid;
      if (kc.oriented) {
        EXPECT_LT(rotationDistanceDeg(seen.linear(), truth.linear()), 0.3) << kc.grid << " view " << view;
        EXPECT_LT((seen.translation() - truth.translation()).norm(), 2.0) << kc.grid << " view " << view;
      }
    }
  }
}

TEST(GridTarget, NoTargetInAnEmptyImage) {
  const cv::Mat blank(480, 640, CV_8U, cv::Scalar(200));
  for (const char* g :
       {"chessboard:6x9:25", "circles:7x9:20", "acircles:7x5:15", "modified:10x10:20", "charuco:5x7:30"})
    EXPECT_FALSE(detectTarget(blank, parseGridSpec(g, "--grid")).has_value()) << g;
}

TEST(GridTarget, BadGridAndIntrinsicsText) {
  auto err = [](const std::function<void()>& f) {
    try {
      f();
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(err([] { parseGridSpec("hexagons:3x3:10", "--grid"); }).find("unknown kind 'hexagons'"), std::string::npos);
  EXPECT_NE(err([] { parseGridSpec("circles:3by3:10", "--grid"); }).find("not ROWSxCOLS"), std::string::npos);
  EXPECT_NE(err([] { parseGridSpec("circles:3x3:-1", "--grid"); }).find("not a positive length"), std::string::npos);
  EXPECT_NE(err([] { parseGridSpec("circles:3x3", "--grid"); }).find("expected KIND:ROWSxCOLS:PITCH_MM"),
            std::string::npos);
  EXPECT_NE(err([] { parseGridSpec("charuco:5x7:30:40", "--grid"); }).find("marker size"), std::string::npos);
  EXPECT_NE(err([] { parseGridSpec("charuco:5x7:30:20:DICT_9X9", "--grid"); }).find("unknown ArUco dictionary"),
            std::string::npos);
  const GridSpec c = parseGridSpec("charuco:5x7:30", "--grid");
  EXPECT_DOUBLE_EQ(c.marker_mm, 22.5);
  EXPECT_NE(err([] { parseIntrinsics("550,550,320", "--intrinsics"); }).find("have 3 numbers"), std::string::npos);
  EXPECT_NE(err([] { parseIntrinsics("/nonexistent/cam.yaml", "--intrinsics"); }).find("/nonexistent/cam.yaml"),
            std::string::npos);
  // An OpenCV FileStorage file as calibration tools write it.
  const std::string yaml = (fs::temp_directory_path() / ("wb_intr_" + std::to_string(::getpid()) + ".yaml")).string();
  {
    cv::FileStorage out(yaml, cv::FileStorage::WRITE);
    out << "camera_matrix" << (cv::Mat_<double>(3, 3) << 1200, 0, 640, 0, 1210, 480, 0, 0, 1);
    out << "distortion_coefficients" << (cv::Mat_<double>(1, 5) << -0.1, 0.05, 0.001, -0.002, 0.01);
  }
  const Intrinsics y = parseIntrinsics(yaml, "--intrinsics");
  EXPECT_DOUBLE_EQ(y.fy, 1210);
  EXPECT_DOUBLE_EQ(y.cy, 480);
  EXPECT_DOUBLE_EQ(y.dist[4], 0.01);
  fs::remove(yaml);
  const Intrinsics k = parseIntrinsics("550,551,320,240,0.1,-0.2,0.001,0.002", "--intrinsics");
  EXPECT_DOUBLE_EQ(k.fy, 551);
  EXPECT_DOUBLE_EQ(k.dist[3], 0.002);
  EXPECT_DOUBLE_EQ(k.dist[4], 0);
}

fs::path tempDir(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("wb_handeye_" + name + "_" + std::to_string(::getpid()));
  fs::create_directories(p);
  return p;
}

// Eye-in-hand from rendered images of the modified grid: X and Z known.
TEST(HandEyeImages, RenderedEyeInHandRecoversTheTruth) {
  const GridSpec spec = parseGridSpec("modified:10x10:20", "--grid");
  const Board board = drawBoard(spec, 60);
  const Pose X = makePose(expRotation(Eigen::Vector3d(rad(2), rad(-3), rad(-90))), Eigen::Vector3d(-60, 30, 80));
  const Pose Z = makePose(expRotation(Eigen::Vector3d(0, 0, rad(-90))), Eigen::Vector3d(700, 10, 20));
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> u(-1, 1);
  const fs::path dir = tempDir("render");
  ImageHandEyeData data;
  data.setup = HandEyeSetup::kEyeInHand;
  data.grid = spec;
  data.intrinsics = kCamera;
  data.source = (dir / "list.txt").string();
  for (int i = 0; i < 10; ++i) {
    const Eigen::Vector3d tilt = Eigen::Vector3d(u(rng), u(rng), 0).normalized() * (15 + 15 * (u(rng) + 1) / 2);
    const Pose B = viewOf(spec, 550 + 100 * u(rng), tilt, 60 * u(rng), true);
    const Pose A = Z * B.inverse() * X.inverse();  // Z = A X B
    data.base_T_gripper.push_back(A);
    const std::string path = (dir / ("view" + std::to_string(i) + ".png")).string();
    cv::imwrite(path, render(board, kCamera, B));
    data.image_paths.push_back(path);
  }
  const ImageHandEyeResult r = solveHandEyeFromImages(data);
  EXPECT_LT(rotationDistanceDeg(r.result.hand_eye.linear(), X.linear()), 0.05);
  EXPECT_LT((r.result.hand_eye.translation() - X.translation()).norm(), 0.5);
  EXPECT_LT((r.result.world.translation() - Z.translation()).norm(), 0.5);
  EXPECT_LT(r.result.reprojection_rms_px, 0.3);
  EXPECT_EQ(r.result.method.find("+ceres-reprojection") != std::string::npos, true) << r.result.method;
  for (const auto& c : r.result.initial)
    if (c.ok) {
      EXPECT_LE(r.result.reprojection_rms_px, c.reprojection_rms_px + 1e-9) << c.method;
    }

  // An image without the target: a clear error naming it, or dropped on request.
  const std::string blank = (dir / "blank.png").string();
  cv::imwrite(blank, cv::Mat(960, 1280, CV_8U, cv::Scalar(180)));
  data.image_paths[3] = blank;
  try {
    solveHandEyeFromImages(data);
    FAIL() << "expected an InputError for the image without a target";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.rfind(blank + ": no modified 10x10 target found", 0), 0u) << msg;
  }
  data.skip_undetected = true;
  const ImageHandEyeResult skipped = solveHandEyeFromImages(data);
  EXPECT_EQ(skipped.used.size(), 9u);
  EXPECT_EQ(skipped.result.residuals[3].index, 4);  // pose numbers still refer to the input rows
  EXPECT_LT((skipped.result.hand_eye.translation() - X.translation()).norm(), 0.5);
  fs::remove_all(dir);
}

// Eye-to-hand from rendered chessboard images: the board rides on the flange,
// the camera is fixed; intrinsics calibrated from the same images.
TEST(HandEyeImages, RenderedEyeToHandChessboard) {
  const GridSpec spec = parseGridSpec("chessboard:6x9:25", "--grid");
  const Board board = drawBoard(spec, 60);
  const Pose Y = makePose(expRotation(Eigen::Vector3d(rad(170), rad(10), rad(-20))), Eigen::Vector3d(800, -200, 1100));
  const Pose W = makePose(expRotation(Eigen::Vector3d(0, 0, rad(30))), Eigen::Vector3d(-100, 20, 60));
  std::mt19937 rng(10);
  std::uniform_real_distribution<double> u(-1, 1);
  PoseList robot;
  std::vector<TargetDetection> detections;
  for (int i = 0; i < 10; ++i) {
    const Eigen::Vector3d tilt = Eigen::Vector3d(u(rng), u(rng), 0).normalized() * (15 + 15 * (u(rng) + 1) / 2);
    const Pose B = viewOf(spec, 600 + 100 * u(rng), tilt, 40 * u(rng), false);
    robot.push_back(Y * B * W.inverse());  // base_T_gripper = base_T_camera camera_T_target target_T_gripper
    const auto d = detectTarget(render(board, kCamera, B), spec);
    ASSERT_TRUE(d.has_value()) << "view " << i;
    detections.push_back(*d);
  }
  const ImageHandEyeResult r =
      solveHandEyeFromDetections(HandEyeSetup::kEyeToHand, robot, detections, std::nullopt, 1280, 960);
  EXPECT_TRUE(r.intrinsics_calibrated);
  EXPECT_NEAR(r.intrinsics.fx, kCamera.fx, 5.0);
  EXPECT_LT(rotationDistanceDeg(r.result.hand_eye.linear(), Y.linear()), 0.1);
  EXPECT_LT((r.result.hand_eye.translation() - Y.translation()).norm(), 2.0);
  EXPECT_LT((r.result.world.translation() - W.translation()).norm(), 1.0);
  EXPECT_LT(r.result.reprojection_rms_px, 0.3);
}

std::map<std::string, double> readFlatYaml(const std::string& path) {
  std::ifstream in(path);
  std::map<std::string, double> m;
  std::string line;
  while (std::getline(in, line)) {
    const auto colon = line.find(':');
    if (colon == std::string::npos) continue;
    std::string key = line.substr(0, colon);
    key.erase(0, key.find_first_not_of(' '));
    m[key] = std::atof(line.substr(colon + 1).c_str());
  }
  return m;
}

// robot_cal_tools' test_set_10x10: 15 wrist poses (metres, quaternion) and
// images of a 10x10 modified circle grid, 25.4 mm pitch (target.yaml). Solved
// from the images; its own test accepts a reprojection cost of 1.5 px with the
// uncalibrated intrinsics. Here: the intrinsics calibrated from the same images.
TEST(HandEyeImages, RobotCalToolsRealSet) {
  const std::string dir = std::string(WB_SHARED_DATASETS) + "/handeye/rct_test_set_10x10/";
  ASSERT_TRUE(fs::exists(dir + "cal_data.yaml")) << "missing the shared data set";
  ImageHandEyeData data;
  data.setup = HandEyeSetup::kEyeInHand;
  data.grid = parseGridSpec("modified:10x10:25.4", "--grid");
  data.source = dir + "cal_data.yaml";
  for (int i : {0, 1, 10, 11, 12, 13, 14, 2, 3, 4, 5, 6, 7, 8, 9}) {  // cal_data.yaml's order
    auto p = readFlatYaml(dir + "poses/" + std::to_string(i) + ".yaml");
    const Eigen::Quaterniond q(p["qw"], p["qx"], p["qy"], p["qz"]);
    data.base_T_gripper.push_back(
        makePose(q.normalized().toRotationMatrix(), Eigen::Vector3d(p["x"], p["y"], p["z"]) * 1000.0));
    data.image_paths.push_back(dir + "images/" + std::to_string(i) + ".png");
  }
  const ImageHandEyeResult calibrated = solveHandEyeFromImages(data);  // intrinsics from the same images
  EXPECT_TRUE(calibrated.intrinsics_calibrated);
  EXPECT_EQ(calibrated.used.size(), 15u);  // the target is found in every image
  EXPECT_LT(calibrated.intrinsics_rms_px, 1.0);
  EXPECT_LT(calibrated.result.reprojection_rms_px, 2.5);
  data.intrinsics = parseIntrinsics(dir + "camera_intr.yaml", "--intrinsics");  // the uncalibrated 550/320/240
  const ImageHandEyeResult given = solveHandEyeFromImages(data);
  EXPECT_LT(given.result.reprojection_rms_px, 3.0);
  for (const auto* r : {&calibrated, &given})
    for (const auto& c : r->result.initial)
      if (c.ok) {
        EXPECT_LT(r->result.reprojection_rms_px, c.reprojection_rms_px) << c.method;
      }
  // pose_guesses.yaml's wrist_to_camera guess: 90 deg about -z, camera near the wrist.
  const Eigen::Matrix3d guess = Eigen::Quaterniond(0.7071068, 0, 0, -0.7071068).toRotationMatrix();
  EXPECT_LT(rotationDistanceDeg(calibrated.result.hand_eye.linear(), guess), 5.0);
  EXPECT_LT(calibrated.result.hand_eye.translation().norm(), 200.0);
  std::printf(
      "rct: reprojection RMS %.3f px (intrinsics calibrated, %.3f px), %.3f px (given 550/550/320/240); "
      "closed forms:",
      calibrated.result.reprojection_rms_px, calibrated.intrinsics_rms_px, given.result.reprojection_rms_px);
  for (const auto& c : calibrated.result.initial) std::printf(" %s %.2f", c.method.c_str(), c.reprojection_rms_px);
  const Eigen::Vector3d t = calibrated.result.hand_eye.translation();
  std::printf(" px; gripper_T_camera t = (%.1f, %.1f, %.1f) mm\n", t.x(), t.y(), t.z());
}

}  // namespace
}  // namespace wb::calib
