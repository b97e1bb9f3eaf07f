// weldbench-cli stereo-calibrate on rendered chessboard pairs (label "cli"):
// the DESIGN keys against the rig the images were rendered with, the YAML
// read back by `info --left --right --stereo` (the reader `seam --stereo`
// uses), and bad inputs each exit 2 with one line naming the file and no
// output left.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "tests/cli/cli_runner.h"
#include "tests/unit/calibration/stereo_rig_sim.h"

namespace fs = std::filesystem;

namespace wb::calib {
namespace {

using wb::test::runCli;

class StereoCalibrateCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = fs::temp_directory_path() / ("wb_stereo_cli_" + std::to_string(::getpid()));
    fs::create_directories(dir_ / "pairs");
    std::ofstream l(dir_ / "pairs" / "left.txt"), r(dir_ / "pairs" / "right.txt");
    for (std::size_t i = 0; i < views().left.size(); ++i) {
      const std::string a = "L" + std::to_string(i) + ".png", b = "R" + std::to_string(i) + ".png";
      cv::imwrite((dir_ / "pairs" / a).string(), views().left[i]);
      cv::imwrite((dir_ / "pairs" / b).string(), views().right[i]);
      l << a << "\n";
      r << b << "\n";
    }
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }
  static wb::test::CliRun run(const std::string& args) { return runCli(WB_CLI, dir_, args); }
  static std::string path(const std::string& name) { return (dir_ / name).string(); }
  static fs::path dir_;
};
fs::path StereoCalibrateCli::dir_;

TEST_F(StereoCalibrateCli, WritesTheRigsCalibrationAndRectification) {
  const std::string yaml = path("stereo.yaml");
  const auto r = run("stereo-calibrate --left " + path("pairs/left.txt") + " --right " + path("pairs/right.txt") +
                     " --grid chessboard:6x9:25 -o " + yaml + " --json -");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["pairs"].get<int>(), 12);
  EXPECT_EQ(j["per_view"].size(), 12u);
  EXPECT_TRUE(j["per_view"][0]["left"].get<std::string>().find("L0.png") != std::string::npos);
  EXPECT_LT(j["rms_px"].get<double>(), 0.2);
  const double baseline = kRightTLeft.translation().norm();
  EXPECT_LT(std::fabs(j["baseline_mm"].get<double>() - baseline) / baseline, 1e-3);
  Eigen::Matrix3d R;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) R(a, b) = j["R"][a][b].get<double>();
  EXPECT_LT(Eigen::AngleAxisd(R.transpose() * kRightTLeft.linear()).angle() * 180 / M_PI, 0.01);
  for (const char* k : {"R1", "R2", "P1", "P2", "Q"}) EXPECT_TRUE(j["rectification"].contains(k)) << k;
  EXPECT_EQ(j["rectification"]["P2"].size(), 3u);
  EXPECT_EQ(j["rectification"]["P2"][0].size(), 4u);
  // P2's x translation is -f times the rectified baseline (Bouguet, the rig turned to parallel).
  EXPECT_NEAR(-j["rectification"]["P2"][0][3].get<double>() / j["rectification"]["P2"][0][0].get<double>(), baseline,
              0.1);
  // The YAML reads back as the stereo pair's calibration.
  const auto info = run("info --left " + path("pairs/L0.png") + " --right " + path("pairs/R0.png") + " --stereo " +
                        yaml + " --json -");
  ASSERT_EQ(info.code, 0) << info.err;
  const std::string text = wb::test::slurp(yaml);
  for (const char* k : {"K1:", "D1:", "K2:", "D2:", "R:", "T:", "R1:", "R2:", "P1:", "P2:", "Q:"})
    EXPECT_NE(text.find(k), std::string::npos) << k;
}

TEST_F(StereoCalibrateCli, BadInputsExit2WithOneLineAndNoOutput) {
  std::ofstream(path("pairs/short.txt")) << "R0.png\nR1.png\n";
  std::ofstream(path("pairs/notimage.txt")) << "R0.png\nleft.txt\nR2.png\nR3.png\n";
  std::ofstream(path("pairs/four.txt")) << "L0.png\nL1.png\nL2.png\nL3.png\n";
  const std::string out = path("bad.yaml");
  const std::string lists = " --left " + path("pairs/left.txt") + " --right ";
  struct Case {
    std::string args, names;
  } cases[] = {
      {"stereo-calibrate" + lists + path("pairs/right.txt") + " -o " + out, "--grid"},
      {"stereo-calibrate" + lists + path("pairs/right.txt") + " --grid chessboard:6:25 -o " + out, "--grid"},
      {"stereo-calibrate" + lists + path("pairs/short.txt") + " --grid chessboard:6x9:25 -o " + out, "line by line"},
      {"stereo-calibrate --left " + path("pairs/four.txt") + " --right " + path("pairs/notimage.txt") +
           " --grid chessboard:6x9:25 -o " + out,
       "left.txt"},
      {"stereo-calibrate" + lists + path("pairs/right.txt") + " --grid chessboard:6x9:25", "-o"},
      {"stereo-calibrate" + lists + path("missing.txt") + " --grid chessboard:6x9:25 -o " + out, "missing.txt"},
      {"stereo-calibrate" + lists + path("pairs/right.txt") + " --grid chessboard:6x9:25 --skip-undetected maybe -o " +
           out,
       "--skip-undetected"},
  };
  for (const auto& c : cases) {
    const auto r = run(c.args);
    EXPECT_EQ(r.code, 2) << c.args << "\n" << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.names), std::string::npos) << c.args << "\n" << r.err;
    EXPECT_FALSE(fs::exists(out)) << c.args;
  }
}

}  // namespace
}  // namespace wb::calib
