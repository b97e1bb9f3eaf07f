// weldbench-cli handeye and transform on files the test writes (label "cli"):
// exit codes, the DESIGN §4 JSON keys, accuracy against the simulated truth,
// the exports, seed 000's table 7 -> 8, and every bad input of issue 4 giving
// exit 2, one line naming the file, and no output file.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

#include "tests/cli/cli_runner.h"

#include "handeye_sim.h"

namespace fs = std::filesystem;

namespace wb::calib {
namespace {

using wb::test::CliRun;
using wb::test::slurp;

// Pose CSV written by hand (not by the library under test): quat columns, mm.
std::string quatCsv(const PoseList& poses) {
  std::string s = "x,y,z,qw,qx,qy,qz\n";
  char buf[256];
  for (const auto& p : poses) {
    const Eigen::Quaterniond q(p.linear());
    std::snprintf(buf, sizeof buf, "%.9f,%.9f,%.9f,%.12f,%.12f,%.12f,%.12f\n", p.translation().x(), p.translation().y(),
                  p.translation().z(), q.w(), q.x(), q.y(), q.z());
    s += buf;
  }
  return s;
}

// KUKA A,B,C = Rz(A) Ry(B) Rx(C), by hand: the standard ZYX extraction.
std::string kukaCsv(const PoseList& poses) {
  std::string s = "x,y,z,a,b,c\n";
  char buf[256];
  for (const auto& p : poses) {
    const Eigen::Matrix3d R = p.linear();
    const double b = std::asin(-R(2, 0)), a = std::atan2(R(1, 0), R(0, 0)), c = std::atan2(R(2, 1), R(2, 2));
    std::snprintf(buf, sizeof buf, "%.9f,%.9f,%.9f,%.12f,%.12f,%.12f\n", p.translation().x(), p.translation().y(),
                  p.translation().z(), deg(a), deg(b), deg(c));
    s += buf;
  }
  return s;
}

std::string matrixCsv(const PoseList& poses) {
  std::string s;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) s += (r + c ? "," : "") + std::string("m") + std::to_string(r) + std::to_string(c);
  s += "\n";
  char buf[64];
  for (const auto& p : poses) {
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) {
        std::snprintf(buf, sizeof buf, "%.12g", p.matrix()(r, c));
        s += (r + c ? "," : "") + std::string(buf);
      }
    s += "\n";
  }
  return s;
}

Pose jsonPose(const nlohmann::json& j) {
  Eigen::Matrix4d m;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) m(r, c) = j[r][c].get<double>();
  return makePose(m.topLeftCorner<3, 3>(), m.topRightCorner<3, 1>());
}

class HandEyeCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("wb_handeye_cli_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  CliRun cli(const std::string& args) { return wb::test::runCli(WB_CLI, dir_, args); }
  std::string p(const std::string& name) const { return (dir_ / name).string(); }
  void write(const std::string& name, const std::string& text) { std::ofstream(dir_ / name) << text; }
  void expectBadInput(const CliRun& r, const std::string& mention, const std::string& no_file) {
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_NE(r.err.find(mention), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << "one line expected: " << r.err;
    EXPECT_FALSE(fs::exists(no_file)) << no_file;
  }

  fs::path dir_;
};

TEST_F(HandEyeCli, EyeInHandFromPoseFilesWithOneBadPose) {
  std::mt19937 rng(21);
  auto s = sim::industrial(rng, HandEyeSetup::kEyeInHand, 18, PoseNoise{});
  s.data.camera_T_target[5] =
      s.data.camera_T_target[5] * makePose(Eigen::Matrix3d::Identity(), Eigen::Vector3d(8, 0, 0));
  write("robot.csv", quatCsv(s.data.base_T_gripper));
  write("target.csv", quatCsv(s.data.camera_T_target));
  const CliRun r = cli("handeye --setup eye-in-hand --robot " + p("robot.csv") + " --target " + p("target.csv") +
                       " --json " + p("he.json") + " --export " + p("cell"));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(r.out.empty());
  const nlohmann::json j = nlohmann::json::parse(slurp(p("he.json")));
  for (const char* key : {"gripper_T_camera", "base_T_target", "method", "residuals", "rms_rotation_deg",
                          "rms_translation_mm", "std_translation_mm", "std_rotation_deg", "initial", "warnings"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_FALSE(j.contains("base_T_camera"));
  ASSERT_EQ(j["residuals"].size(), 18u);
  for (const auto& e : j["residuals"])
    for (const char* key : {"rotation_deg", "translation_mm", "outlier"}) EXPECT_TRUE(e.contains(key));
  EXPECT_TRUE(j["residuals"][5]["outlier"].get<bool>());
  EXPECT_EQ(j["outliers"], 1);
  EXPECT_EQ(j["initial"].size(), 8u);  // seven closed forms and the least-median start
  const Pose X = jsonPose(j["gripper_T_camera"]);
  EXPECT_LT(rotationDistanceDeg(X.linear(), s.truth.hand_eye.linear()), 0.1);
  EXPECT_LT((X.translation() - s.truth.hand_eye.translation()).norm(), 1.0);
  for (const char* ext : {".yaml", "_abb.txt", "_kuka.txt", "_fanuc.txt", "_ur.txt"})
    EXPECT_TRUE(fs::exists(p(std::string("cell") + ext))) << ext;
  cv::FileStorage fs(p("cell.yaml"), cv::FileStorage::READ);
  cv::Mat m;
  fs["gripper_T_camera"] >> m;
  ASSERT_EQ(m.rows, 4);
  EXPECT_NEAR(m.at<double>(0, 3), X.translation().x(), 1e-9);

  // transform with this result: the target origin seen from pose 0 lands on base_T_target's origin.
  const Pose B0 = s.data.camera_T_target[0];
  char pts[128];
  std::snprintf(pts, sizeof pts, "x,y,z\n%.9f,%.9f,%.9f\n", B0.translation().x(), B0.translation().y(),
                B0.translation().z());
  write("origin.csv", pts);
  const Eigen::Quaterniond q(s.data.base_T_gripper[0].linear());
  char pose[256];
  std::snprintf(pose, sizeof pose, "%.9f,%.9f,%.9f,%.12f,%.12f,%.12f,%.12f", s.data.base_T_gripper[0].translation().x(),
                s.data.base_T_gripper[0].translation().y(), s.data.base_T_gripper[0].translation().z(), q.w(), q.x(),
                q.y(), q.z());
  const CliRun t = cli("transform --points " + p("origin.csv") + " --hand-eye " + p("he.json") + " --pose " + pose +
                       " --convention quat -o " + p("origin_base.csv") + " --json " + p("t.json"));
  ASSERT_EQ(t.code, 0) << t.err;
  std::ifstream in(p("origin_base.csv"));
  std::string header, line;
  std::getline(in, header);
  std::getline(in, line);
  EXPECT_EQ(header, "x,y,z");
  double x, y, z;
  ASSERT_EQ(std::sscanf(line.c_str(), "%lf,%lf,%lf", &x, &y, &z), 3);
  EXPECT_LT((Eigen::Vector3d(x, y, z) - s.truth.world.translation()).norm(), 2.0);
}

// Issue 20 §3: 1,000 poses took 27 s and 1.5 GB (OpenCV's closed forms and the
// pose-set checks took every pair of poses); 3 x 10^4 now run in a 1.5 GB
// address space, which the pairs alone (4.5 x 10^8 of them) would exceed.
TEST_F(HandEyeCli, ThirtyThousandPosesInBoundedMemory) {
  std::mt19937 rng(23);
  const auto s = sim::industrial(rng, HandEyeSetup::kEyeInHand, 30000, PoseNoise{});
  write("robot.csv", quatCsv(s.data.base_T_gripper));
  write("target.csv", quatCsv(s.data.camera_T_target));
  const std::string cmd = "ulimit -v 1500000; " + std::string(WB_CLI) + " handeye --setup eye-in-hand --robot " +
                          p("robot.csv") + " --target " + p("target.csv") + " --json " + p("he.json") + " 2>" +
                          p("err.txt");
  const int status = std::system(("bash -c '" + cmd + "'").c_str());
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << slurp(p("err.txt"));
  const nlohmann::json j = nlohmann::json::parse(slurp(p("he.json")));
  EXPECT_EQ(j["residuals"].size(), 30000u);
  const Pose X = jsonPose(j["gripper_T_camera"]);
  EXPECT_LT(rotationDistanceDeg(X.linear(), s.truth.hand_eye.linear()), 0.01);
  EXPECT_LT((X.translation() - s.truth.hand_eye.translation()).norm(), 0.05);
}

TEST_F(HandEyeCli, EyeToHandWithKukaRobotAndMatrixTargets) {
  std::mt19937 rng(22);
  const auto s = sim::industrial(rng, HandEyeSetup::kEyeToHand, 15, PoseNoise{});
  write("robot.csv", kukaCsv(s.data.base_T_gripper));
  write("target.csv", matrixCsv(s.data.camera_T_target));
  const CliRun r = cli("handeye --setup eye-to-hand --robot " + p("robot.csv") + " --convention kuka --target " +
                       p("target.csv") + " --method park --json -");
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j.contains("base_T_camera"));
  EXPECT_TRUE(j.contains("gripper_T_target"));
  EXPECT_EQ(j["method"], "park+ceres");
  EXPECT_EQ(j["convention"], "kuka");
  EXPECT_EQ(j["target_convention"], "matrix");
  const Pose Y = jsonPose(j["base_T_camera"]);
  EXPECT_LT(rotationDistanceDeg(Y.linear(), s.truth.hand_eye.linear()), 0.15);
  EXPECT_LT((Y.translation() - s.truth.hand_eye.translation()).norm(), 1.5);
}

// Structured-light camera: 3-D features of the target measured in the camera.
TEST_F(HandEyeCli, EyeInHandFromThreeDFeatures) {
  std::mt19937 rng(24);
  const auto s = sim::industrial(rng, HandEyeSetup::kEyeInHand, 12, PoseNoise{0.01, 0.05, 0, 0});
  const std::vector<Eigen::Vector3d> features = {{0, 0, 0}, {100, 0, 0}, {0, 80, 0}, {100, 80, 25}, {50, 40, 50}};
  std::normal_distribution<double> n(0, 0.05);
  std::string csv = "pose,target_x,target_y,target_z,camera_x,camera_y,camera_z\n";
  char buf[256];
  for (std::size_t i = 0; i < s.data.camera_T_target.size(); ++i)
    for (const auto& f : features) {
      const Eigen::Vector3d c = s.data.camera_T_target[i] * f + Eigen::Vector3d(n(rng), n(rng), n(rng));
      std::snprintf(buf, sizeof buf, "%zu,%.3f,%.3f,%.3f,%.6f,%.6f,%.6f\n", i + 1, f.x(), f.y(), f.z(), c.x(), c.y(),
                    c.z());
      csv += buf;
    }
  write("robot.csv", quatCsv(s.data.base_T_gripper));
  write("features.csv", csv);
  const CliRun r = cli("handeye --setup eye-in-hand --robot " + p("robot.csv") + " --points-3d " + p("features.csv"));
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j.contains("point_rms_mm"));
  EXPECT_LT(j["point_rms_mm"].get<double>(), 0.2);
  const Pose X = jsonPose(j["gripper_T_camera"]);
  EXPECT_LT(rotationDistanceDeg(X.linear(), s.truth.hand_eye.linear()), 0.05);
  EXPECT_LT((X.translation() - s.truth.hand_eye.translation()).norm(), 0.3);
  write("bad_features.csv", "pose,target_x,target_y,target_z,camera_x,camera_y\n1,0,0,0,1,2\n");
  expectBadInput(cli("handeye --setup eye-in-hand --robot " + p("robot.csv") + " --points-3d " + p("bad_features.csv") +
                     " --json " + p("o.json")),
                 p("bad_features.csv") + ": missing column 'camera_z'", p("o.json"));
}

// Seed 000 §5.3: table 7 through Eq. 19 and the shooting posture (rpy) gives table 8.
TEST_F(HandEyeCli, TransformReproducesSeed000Table8) {
  write("eq19.json",
        R"({"gripper_T_camera": [[0.9997, 0.0221, -0.0051, -40.7215], [-0.0221, 0.9996, 0.0147, 115.4470],
            [0.0054, -0.0146, 0.9999, -126.3277], [0.0, 0.0, 0.0, 1.0]]})");
  write("table7.csv",
        "name,x,y,z\nH1,120.63,-55.97,384.34\nG1,110.86,-55.96,385.06\nE1,115.74,-55.97,384.70\n"
        "H1,57.87,24.51,381.91\nG1,48.12,25.18,382.56\nE1,52.93,24.85,382.24\nH1,57.22,-55.90,389.11\n"
        "G1,47.45,-55.89,389.83\nE1,52.33,-55.90,389.47\nH1,120.21,20.19,377.60\nG1,110.45,20.86,378.25\n"
        "E1,115.33,20.52,377.92\n");
  const double table8[12][3] = {{-201.54, 632.45, 151.17}, {-210.68, 628.92, 151.06}, {-206.11, 630.68, 151.11},
                                {-230.77, 534.64, 151.21}, {-239.65, 530.49, 151.11}, {-235.21, 532.57, 151.16},
                                {-260.85, 609.55, 150.35}, {-270.00, 606.02, 150.24}, {-265.42, 607.78, 150.29},
                                {-174.02, 561.12, 151.97}, {-182.90, 556.98, 151.87}, {-178.46, 559.05, 151.92}};
  const CliRun r = cli("transform --points " + p("table7.csv") + " --hand-eye " + p("eq19.json") +
                       " --pose=-272.08,647.67,419.28,-174.76,3.37,20.09 --convention fanuc -o " + p("table8.csv"));
  ASSERT_EQ(r.code, 0) << r.err;
  std::ifstream in(p("table8.csv"));
  std::string line;
  std::getline(in, line);
  for (int i = 0; i < 12; ++i) {
    ASSERT_TRUE(std::getline(in, line));
    double v[3];
    ASSERT_EQ(std::sscanf(line.c_str(), "%lf,%lf,%lf", &v[0], &v[1], &v[2]), 3);
    for (int a = 0; a < 3; ++a) EXPECT_NEAR(v[a], table8[i][a], 0.07) << "row " << i;
  }
}

TEST_F(HandEyeCli, BadInputsGiveExit2OneLineAndNoOutput) {
  std::mt19937 rng(23);
  const auto s = sim::industrial(rng, HandEyeSetup::kEyeInHand, 10, PoseNoise{});
  write("robot.csv", quatCsv(s.data.base_T_gripper));
  write("target.csv", quatCsv(s.data.camera_T_target));
  const std::string out = p("out.json");
  const std::string base = "handeye --setup eye-in-hand --json " + out + " ";

  // A CSV with a missing column.
  write("no_qw.csv", "x,y,z,qx,qy,qz\n1,2,3,0,0,0\n1,2,3,0,0,0\n1,2,3,0,0,0\n");
  expectBadInput(cli(base + "--robot " + p("no_qw.csv") + " --convention quat --target " + p("target.csv")),
                 p("no_qw.csv") + ": missing column 'qw'", out);
  // An unknown convention.
  expectBadInput(cli(base + "--robot " + p("robot.csv") + " --convention euler --target " + p("target.csv")),
                 "unknown pose convention 'euler'", out);
  // Two poses.
  PoseList two(s.data.base_T_gripper.begin(), s.data.base_T_gripper.begin() + 2);
  PoseList two_t(s.data.camera_T_target.begin(), s.data.camera_T_target.begin() + 2);
  write("robot2.csv", quatCsv(two));
  write("target2.csv", quatCsv(two_t));
  expectBadInput(cli(base + "--robot " + p("robot2.csv") + " --target " + p("target2.csv")),
                 "needs at least 3 poses (got 2)", out);
  // Identical rotations.
  PoseList same, same_t;
  for (int i = 0; i < 5; ++i) {
    same.push_back(makePose(s.data.base_T_gripper[0].linear(), Eigen::Vector3d(500 + 30 * i, 10 * i, 600)));
    same_t.push_back(s.truth.hand_eye.inverse() * same.back().inverse() * s.truth.world);
  }
  write("robot_same.csv", quatCsv(same));
  write("target_same.csv", quatCsv(same_t));
  expectBadInput(cli(base + "--robot " + p("robot_same.csv") + " --target " + p("target_same.csv")),
                 p("robot_same.csv") + ": the robot rotations differ by at most 0.00 deg", out);
  // Row counts that do not match.
  expectBadInput(cli(base + "--robot " + p("robot.csv") + " --target " + p("target2.csv")),
                 p("target2.csv") + ": has 2 poses but", out);
  // A value that is not a number.
  write("nan.csv", "x,y,z,w,p,r\n1,2,3,4,5,6\n1,2,x3,4,5,6\n");
  expectBadInput(cli(base + "--robot " + p("nan.csv") + " --target " + p("target.csv")),
                 p("nan.csv") + ": line 3, column z: 'x3' is not a number", out);
  // A missing file, an unknown method, bad noise, a bad setup, an unknown option.
  expectBadInput(cli(base + "--robot " + p("nope.csv") + " --target " + p("target.csv")), p("nope.csv"), out);
  expectBadInput(cli(base + "--robot " + p("robot.csv") + " --target " + p("target.csv") + " --method magic"),
                 "unknown method 'magic'", out);
  expectBadInput(cli(base + "--robot " + p("robot.csv") + " --target " + p("target.csv") + " --target-noise 0,1"),
                 "--target-noise '0,1'", out);
  expectBadInput(
      cli("handeye --setup sideways --robot " + p("robot.csv") + " --target " + p("target.csv") + " --json " + out),
      "unknown setup 'sideways'", out);
  expectBadInput(cli(base + "--robot " + p("robot.csv") + " --target " + p("target.csv") + " --frobnicate 1"),
                 "unknown option --frobnicate", out);

  // An image without a target.
  const cv::Mat blank(480, 640, CV_8U, cv::Scalar(190));
  write("images.txt", "");
  std::string list;
  for (int i = 0; i < 10; ++i) {
    const std::string name = "img" + std::to_string(i) + ".png";
    cv::imwrite(p(name), blank);
    list += name + "\n";
  }
  write("images.txt", list);
  expectBadInput(cli(base + "--robot " + p("robot.csv") + " --images " + p("images.txt") +
                     " --grid modified:10x10:25.4 --intrinsics 550,550,320,240"),
                 p("img0.png") + ": no modified 10x10 target found (line 1 of " + p("images.txt") + ")", out);
  // Issue 20 §3: an image whose PNG header claims 20000 x 20000 pixels (a decompression bomb: the run took
  // minutes and gigabytes) is refused before it is decoded, naming the file and its line.
  {
    std::ifstream in(p("img0.png"), std::ios::binary);
    std::string png((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const unsigned char big[8] = {0, 0, 0x4e, 0x20, 0, 0, 0x4e, 0x20};  // IHDR width and height, by hand
    png.replace(16, 8, reinterpret_cast<const char*>(big), 8);
    std::ofstream(p("img1.png"), std::ios::binary) << png;
    std::string bombList = "img1.png\n";  // as many images as images.txt, the bomb first
    for (int i = 0; i < 10; ++i)
      if (i != 1) bombList += "img" + std::to_string(i) + ".png\n";
    write("bomb.txt", bombList);
    expectBadInput(cli(base + "--robot " + p("robot.csv") + " --images " + p("bomb.txt") +
                       " --grid modified:10x10:25.4 --intrinsics 550,550,320,240"),
                   p("img1.png") + ": image of 20000 x 20000 pixels is larger than 100 megapixels (line 1 of " +
                       p("bomb.txt") + ")",
                   out);
  }
  expectBadInput(cli(base + "--robot " + p("robot.csv") + " --images " + p("images.txt") + " --grid hex:3x3:1"),
                 "unknown kind 'hex'", out);
  expectBadInput(cli(base + "--robot " + p("robot.csv") + " --images " + p("images.txt")), "--images needs --grid",
                 out);

  // transform: no pose for an eye-in-hand result, a short pose, no convention for 6 values.
  write("eq19.json", R"({"gripper_T_camera": [[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]]})");
  write("pts.csv", "x,y,z\n1,2,3\n");
  const std::string t_out = p("t.csv");
  const std::string t = "transform --points " + p("pts.csv") + " --hand-eye " + p("eq19.json") + " -o " + t_out;
  expectBadInput(cli(t), "needs the shooting pose", t_out);
  expectBadInput(cli(t + " --pose 1,2,3,4,5 --convention kuka"), "a kuka pose has 6 values, got 5", t_out);
  expectBadInput(cli(t + " --pose 1,2,3,4,5,6"), "6 values need --convention", t_out);
  write("bad.json", R"({"gripper_T_camera": [[1,0,0,0],[0,1,0,0],[0,0,1,0]]})");
  expectBadInput(cli("transform --points " + p("pts.csv") + " --hand-eye " + p("bad.json") +
                     " --pose 1,2,3,4,5,6 --convention rpy -o " + t_out),
                 p("bad.json"), t_out);
}

// Issue 20: one robot pose at x = 1e200 crashed Ceres' covariance (exit 139)
// after 188 lines of its log; it is refused with the file and line, before solving.
TEST_F(HandEyeCli, PoseBeyondTheCellIsOneLineWithoutSolverLog) {
  std::mt19937 rng(23);
  auto s = sim::industrial(rng, HandEyeSetup::kEyeInHand, 12, PoseNoise{});
  s.data.base_T_gripper[3].translation().x() = 1e200;
  write("robot.csv", matrixCsv(s.data.base_T_gripper));  // %.12g: "1e+200" in column m03
  write("target.csv", quatCsv(s.data.camera_T_target));
  const CliRun r = cli("handeye --setup eye-in-hand --robot " + p("robot.csv") + " --target " + p("target.csv") +
                       " --json " + p("he.json"));
  expectBadInput(r, p("robot.csv") + " line 5: translation 1e+200 mm is beyond", p("he.json"));
  EXPECT_EQ(r.err.find("ResidualBlock"), std::string::npos) << r.err;
}

// Issue 20: with one export target unwritable, four of the five were left.
TEST_F(HandEyeCli, ExportsAreAllOrNothing) {
  std::mt19937 rng(25);
  const auto s = sim::industrial(rng, HandEyeSetup::kEyeInHand, 12, PoseNoise{});
  write("robot.csv", quatCsv(s.data.base_T_gripper));
  write("target.csv", quatCsv(s.data.camera_T_target));
  fs::create_directories(dir_ / "cell_kuka.txt");  // a folder where a file must go, refused even for root
  const CliRun r = cli("handeye --setup eye-in-hand --robot " + p("robot.csv") + " --target " + p("target.csv") +
                       " --export " + p("cell") + " --json " + p("he.json"));
  expectBadInput(r, p("cell_kuka.txt"), p("he.json"));
  for (const char* name : {"cell.yaml", "cell_abb.txt", "cell_fanuc.txt", "cell_ur.txt"})
    EXPECT_FALSE(fs::exists(p(name))) << name;
  // The JSON on a full device (as root our own copy of /dev/full): the five exports are not left either.
  std::string device = "/dev/full";
  if (::mknod(p("full").c_str(), S_IFCHR | 0666, makedev(1, 7)) == 0) device = p("full");
  const CliRun full = cli("handeye --setup eye-in-hand --robot " + p("robot.csv") + " --target " + p("target.csv") +
                          " --export " + p("ok") + " --json " + device);
  expectBadInput(full, device + ": write failed", p("ok.yaml"));
  for (const auto& e : fs::directory_iterator(dir_))
    EXPECT_EQ(e.path().filename().string().rfind("ok", 0), std::string::npos) << e.path();
}

TEST_F(HandEyeCli, HelpListsTheOptions) {
  const CliRun h = cli("handeye --help");
  EXPECT_EQ(h.code, 0);
  for (const char* opt : {"--setup", "--robot", "--target", "--images", "--grid", "--intrinsics", "--convention",
                          "--method", "--robot-noise", "--target-noise", "--export", "--json"})
    EXPECT_NE(h.out.find(opt), std::string::npos) << opt;
  const CliRun t = cli("transform --help");
  EXPECT_EQ(t.code, 0);
  for (const char* opt : {"--points", "--hand-eye", "--pose", "--convention", "--output"})
    EXPECT_NE(t.out.find(opt), std::string::npos) << opt;
}

}  // namespace
}  // namespace wb::calib
