// weldbench-cli ucs end to end (label "cli"): simulate cones -> ucs -> the
// keys of DESIGN §4 against the simulator's truth; with --robot taught
// points made from the truth; bad input exits 2 with one line and no file.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "tests/cli/cli_runner.h"

namespace fs = std::filesystem;

namespace {

using wb::test::CliRun;
using wb::test::slurp;

Eigen::Vector3d vec(const nlohmann::json& j) {
  return Eigen::Vector3d(j[0].get<double>(), j[1].get<double>(), j[2].get<double>());
}
Eigen::Isometry3d pose(const nlohmann::json& j) {
  Eigen::Isometry3d t;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) t.matrix()(r, c) = j[r][c].get<double>();
  return t;
}

class UcsCli : public ::testing::Test {
 protected:
  // One scan for every test: three blocks whose longest side runs from the
  // simulator's PA to PB, so the camera-side labels are the truth's.
  static void SetUpTestSuite() {
    dir_ = fs::temp_directory_path() / ("wb_cli_ucs_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    const CliRun r =
        cli("simulate cones --seed 12 --noise-mm 0.05 --spacing-mm 0.3 --block-radius-mm 16 --block-height-mm 25 "
            "--cone-depth-mm 12 --positions '-40,-25;45,-20;5,35' --random-pose true -o " +
            p("scan.pcd") + " --truth " + p("truth.json"));
    ASSERT_EQ(r.code, 0) << r.err;
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }

  static CliRun cli(const std::string& args) { return wb::test::runCli(WB_CLI, dir_, args); }
  static std::string p(const std::string& name) { return (dir_ / name).string(); }
  static void write(const std::string& name, const std::string& text) { std::ofstream(dir_ / name) << text; }
  nlohmann::json truth() const { return nlohmann::json::parse(slurp(p("truth.json"))); }
  void expectBadInput(const CliRun& r, const std::string& mention, const std::string& no_file) {
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_NE(r.err.find(mention), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << "one line expected: " << r.err;
    EXPECT_FALSE(fs::exists(no_file)) << no_file;
    for (const auto& e : fs::directory_iterator(dir_))
      EXPECT_EQ(e.path().string().find(".tmp-"), std::string::npos) << "temporary file left: " << e.path();
  }

  static fs::path dir_;
};
fs::path UcsCli::dir_;

TEST_F(UcsCli, CamerasFrameAndConesAgainstTheTruth) {
  const CliRun r = cli("ucs " + p("scan.pcd") + " --json " + p("ucs.json"));
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(slurp(p("ucs.json")));
  const auto t = truth();
  ASSERT_EQ(j["cones"].size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) {
    const auto& c = j["cones"][k];
    for (const char* key : {"apex", "axis", "half_angle_deg", "rms_mm", "points"}) EXPECT_TRUE(c.contains(key)) << key;
    EXPECT_LT((vec(c["apex"]) - vec(t["cones"][k]["apex"])).norm(), 0.05) << k;
    EXPECT_LT((vec(c["axis"]) - vec(t["cones"][k]["axis"])).norm(), 0.01) << k;
    EXPECT_NEAR(c["half_angle_deg"].get<double>(), t["cones"][k]["half_angle_deg"].get<double>(), 0.2);
    EXPECT_GT(c["points"].get<int>(), 1000);
  }
  const auto m = pose(j["camera_T_ucs"]), want = pose(t["camera_T_ucs"]);
  EXPECT_LT((m.translation() - want.translation()).norm(), 0.05);
  EXPECT_LT(Eigen::AngleAxisd(m.linear().transpose() * want.linear()).angle() * 180 / M_PI, 0.03);
  EXPECT_FALSE(j.contains("base_T_camera"));
}

TEST_F(UcsCli, TaughtPointsGiveTheCameraInTheBase) {
  // The robot's user frame, chosen by hand; taught = base_T_ucs · ucs_T_camera · apex.
  Eigen::Isometry3d base_T_ucs = Eigen::Isometry3d::Identity();
  base_T_ucs.linear() = Eigen::AngleAxisd(-0.6, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  base_T_ucs.translation() = Eigen::Vector3d(700, 150, 380);
  const auto t = truth();
  const Eigen::Isometry3d base_T_camera = base_T_ucs * pose(t["camera_T_ucs"]).inverse();
  std::string csv = "name,x,y,z\n";
  for (std::size_t k = 0; k < 3; ++k) {
    const Eigen::Vector3d q = base_T_camera * vec(t["cones"][k]["apex"]);
    char row[160];
    std::snprintf(row, sizeof row, "block %zu,%.4f,%.4f,%.4f\n", k + 1, q.x(), q.y(), q.z());
    csv += row;
  }
  write("taught.csv", csv);
  const CliRun r = cli("ucs " + p("scan.pcd") + " --robot " + p("taught.csv") + " --json -");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* key : {"cones", "camera_T_ucs", "base_T_ucs", "base_T_camera", "residuals_mm", "frame"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["cones"][0]["label"], "block 1");
  ASSERT_EQ(j["residuals_mm"].size(), 3u);
  for (const auto& e : j["residuals_mm"]) EXPECT_LT(e.get<double>(), 0.1);
  const auto got = pose(j["base_T_camera"]);
  // Far corners of the scene (the scan is 400 mm from the camera).
  for (const Eigen::Vector3d& q : {Eigen::Vector3d(-150, -100, 300), Eigen::Vector3d(150, 100, 450)})
    EXPECT_LT((got * q - base_T_camera * q).norm(), 0.2);
  EXPECT_LT((pose(j["base_T_ucs"]).matrix() - base_T_ucs.matrix()).cwiseAbs().maxCoeff(), 1e-3);

  // The saved result checks the same blocks again (every residual a checkpoint).
  write("calib.json", r.out);
  const CliRun c =
      cli("ucs " + p("scan.pcd") + " --check " + p("calib.json") + " --robot " + p("taught.csv") + " --json -");
  ASSERT_EQ(c.code, 0) << c.err;
  const auto jc = nlohmann::json::parse(c.out);
  EXPECT_EQ(jc["mode"], "check");
  ASSERT_EQ(jc["checkpoints"]["points"].size(), 3u);
  EXPECT_LT(jc["checkpoints"]["max_distance_mm"].get<double>(), 0.1);
  expectBadInput(cli("ucs " + p("scan.pcd") + " --check " + p("calib.json") + " --json " + p("c.json")),
                 "--check needs --robot", p("c.json"));
}

TEST_F(UcsCli, ThePapersPresetAndTheHelp) {
  const CliRun r = cli("ucs " + p("scan.pcd") + " --recipe " + std::string(WB_SOURCE_DIR) +
                       "/resources/presets/seed003_cone_blocks.json --json -");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["cones"].size(), 3u);
  const CliRun h = cli("ucs --help");
  EXPECT_EQ(h.code, 0);
  for (const char* flag : {"--robot", "--recipe", "--half-angle-deg", "--z-rule", "--fit-points", "--trim-tip-mm"})
    EXPECT_NE(h.out.find(flag), std::string::npos) << flag;
}

TEST_F(UcsCli, BadInputExitsTwoWithOneLineAndNoFile) {
  write("bad.csv", "x,y,z\n1,2,3\n4,five,6\n7,8,9\n");
  expectBadInput(cli("ucs " + p("scan.pcd") + " --robot " + p("bad.csv") + " --json " + p("bad.json")),
                 "bad.csv: line 3, column 2 (y): expected a finite number in mm, got 'five'", p("bad.json"));
  write("line.csv", "x,y,z\n0,0,0\n100,0,0\n200,1,0\n");
  expectBadInput(cli("ucs " + p("scan.pcd") + " --robot " + p("line.csv") + " --json " + p("line.json")),
                 "line.csv: the taught points PA, PB, PC: the three points are nearly in a line", p("line.json"));
  expectBadInput(cli("ucs " + p("scan.pcd") + " --z-rule sideways --json " + p("z.json")),
                 "--z-rule = \"sideways\" is not one of vendor, paper", p("z.json"));
  expectBadInput(cli("ucs " + p("missing.pcd") + " --json " + p("m.json")), "missing.pcd", p("m.json"));
  write("camera_only.json", "{\"camera_T_ucs\": [[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]]}");
  write("taught3.csv", "x,y,z\n0,0,0\n100,0,0\n0,80,0\n");
  expectBadInput(cli("ucs " + p("scan.pcd") + " --check " + p("camera_only.json") + " --robot " + p("taught3.csv") +
                     " --json " + p("co.json")),
                 "camera_only.json: has no base_T_camera", p("co.json"));
  expectBadInput(cli("ucs " + p("scan.pcd") + " --blocks 5 --json " + p("b.json")), "found 3 cone blocks, expected 5",
                 p("b.json"));
}

}  // namespace
