// weldbench-cli mesh end to end (label "cli"): simulate -> mesh -> the
// DESIGN §4 keys and the gaps against the truth; --plan writes a plan that
// `export` takes, in the camera or (with --hand-eye and --pose) the robot
// base frame; bad input exits 2 with one line and writes nothing.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "tests/cli/cli_runner.h"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

using wb::test::CliRun;
using wb::test::slurp;

Eigen::Vector3d v3(const json& j) { return {j[0].get<double>(), j[1].get<double>(), j[2].get<double>()}; }

// Exports `plan` in every format; returns per format the stderr lines that
// name the camera frame, the JSON result's warnings that do, and whether the
// program's header (its first 40 lines) carries the warning.
struct CameraWarnings {
  std::size_t stderr_lines = 0, json_warnings = 0;
  bool in_header = false;
};
std::map<std::string, CameraWarnings> exportEveryFormat(const std::function<CliRun(const std::string&)>& cli,
                                                        const std::function<std::string(const std::string&)>& p,
                                                        const std::string& plan, const std::string& stem) {
  std::map<std::string, CameraWarnings> out;
  for (const auto& [format, ext] : std::vector<std::pair<std::string, std::string>>{{"rapid", ".mod"},
                                                                                    {"krl", ".src"},
                                                                                    {"jbi", ".jbi"},
                                                                                    {"fanuc", ".ls"},
                                                                                    {"urscript", ".script"},
                                                                                    {"csv", ".csv"},
                                                                                    {"json", ".json"}}) {
    const std::string file = p(stem + "_" + format + ext), result = p(stem + "_" + format + ".result.json");
    const CliRun e = cli("export " + plan + " --format " + format + " -o " + file + " --json " + result);
    EXPECT_EQ(e.code, 0) << format << ": " << e.err;
    CameraWarnings w;
    std::istringstream err(e.err);
    for (std::string line; std::getline(err, line);)
      w.stderr_lines += line.find("warning: ") != std::string::npos && line.find("camera frame") != std::string::npos;
    const json j = json::parse(slurp(result));
    for (const auto& m : j["warnings"])
      w.json_warnings += m.get<std::string>().find("camera frame") != std::string::npos;
    // The warning's first words (JBI and Fanuc wrap the rest over further comment lines).
    std::istringstream text(slurp(file));
    std::string line;
    for (int n = 0; n < 40 && std::getline(text, line); ++n)
      w.in_header = w.in_header || line.find("WARNING: the plan is in the") != std::string::npos;
    // The JSON table has no comments: its "warnings" key is the header (keys are sorted, so not on top).
    if (format == "json") w.in_header = json::parse(slurp(file)).contains("warnings");
    out[format] = w;
  }
  return out;
}

class MeshCli : public ::testing::Test {
 protected:
  static fs::path dir() {
    static const fs::path d = fs::temp_directory_path() / ("wb_cli_mesh_" + std::to_string(::getpid()));
    return d;
  }
  static std::string p(const std::string& name) { return (dir() / name).string(); }
  static CliRun cli(const std::string& args) { return wb::test::runCli(WB_CLI, dir(), args); }
  // One small scene for the whole suite: 10 / 12 mm bars, gaps 1.2 2.6 3.4 0.8 mm.
  static void SetUpTestSuite() {
    fs::remove_all(dir());
    fs::create_directories(dir());
    const CliRun r =
        cli("simulate mesh --seed 5 --spacing-mm 0.4 --noise-mm 0.1 --gaps-mm 1.2,2.6,3.4,0.8 "
            "--random-pose true -o " +
            p("mesh.pcd") + " --truth " + p("truth.json"));
    ASSERT_EQ(r.code, 0) << r.err;
  }
  static void TearDownTestSuite() { fs::remove_all(dir()); }

  void expectBadInput(const CliRun& r, const std::string& mention, const std::string& no_file) {
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_NE(r.err.find(mention), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << "one line expected: " << r.err;
    if (!no_file.empty()) {
      EXPECT_FALSE(fs::exists(no_file)) << no_file;
    }
    for (const auto& e : fs::directory_iterator(dir()))
      EXPECT_EQ(e.path().string().find(".tmp-"), std::string::npos) << "temporary file left: " << e.path();
  }
};

TEST_F(MeshCli, KeysAndGapsAgainstTheTruth) {
  const CliRun r = cli("mesh " + p("mesh.pcd") + " --json " + p("mesh.json"));
  ASSERT_EQ(r.code, 0) << r.err;
  const json j = json::parse(slurp(p("mesh.json")));
  const json truth = json::parse(slurp(p("truth.json")));
  ASSERT_EQ(j["bars"].size(), 4u);
  for (const auto& b : j["bars"])
    for (const char* k : {"id", "layer", "point", "direction", "diameter_mm"}) EXPECT_TRUE(b.contains(k)) << k;
  ASSERT_EQ(j["crossings"].size(), 4u);
  for (const auto& c : j["crossings"]) {
    for (const char* k : {"upper", "lower", "gap_mm", "process", "P", "E1", "F1", "G1", "H1"})
      ASSERT_TRUE(c.contains(k)) << k;
    const Eigen::Vector3d P = v3(c["P"]);
    const json* t = nullptr;
    double best = 1e300;
    for (const auto& tc : truth["crossings"])
      if ((v3(tc["P"]) - P).norm() < best) best = (v3(tc["P"]) - P).norm(), t = &tc;
    EXPECT_LT(best, 0.3);
    EXPECT_NEAR(c["gap_mm"].get<double>(), (*t)["gap_mm"].get<double>(), 0.1);
    EXPECT_EQ(c["process"], (*t)["process"]);
    EXPECT_EQ(j["bars"][c["upper"].get<int>()]["layer"], "upper");
    EXPECT_EQ(j["bars"][c["lower"].get<int>()]["layer"], "lower");
  }
}

TEST_F(MeshCli, PlanInTheCameraFrameIsExported) {
  const CliRun r = cli("mesh " + p("mesh.pcd") + " --upper-diameter-mm 10 --lower-diameter-mm 12 --plan " +
                       p("plan.json") + " --json -");
  ASSERT_EQ(r.code, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["plan_frame"], "camera");
  EXPECT_EQ(j["welds"], 4);
  const json plan = json::parse(slurp(p("plan.json")));
  EXPECT_EQ(plan["units"], "mm");
  ASSERT_EQ(plan["welds"].size(), 4u);
  int spots = 0;
  for (const auto& w : plan["welds"]) spots += w["process"] == "spot";
  EXPECT_EQ(spots, 2);  // 1.2 and 0.8 mm
  EXPECT_EQ(plan["frame"]["name"], "camera");
  // Exported all the same, but every format warns: one stderr line, the JSON, the program's header.
  for (const auto& [format, w] : exportEveryFormat(cli, p, p("plan.json"), "mesh")) {
    EXPECT_EQ(w.stderr_lines, 1u) << format;
    EXPECT_EQ(w.json_warnings, 1u) << format;
    EXPECT_TRUE(w.in_header) << format;
  }
}

TEST_F(MeshCli, PlanInTheRobotBaseFrame) {
  // Seed 000 Eq. 19's gripper_T_camera and its shooting posture (rpy: W, P, R).
  {
    std::ofstream f(p("handeye.json"));
    f << R"({"gripper_T_camera": [[0.9997, 0.0221, -0.0051, -40.7215], [-0.0221, 0.9996, 0.0147, 115.4470],
             [0.0054, -0.0146, 0.9999, -126.3277], [0, 0, 0, 1]], "method": "test"})";
  }
  const std::string pose = "\"-272.08,647.67,419.28,-174.76,3.37,20.09\"";
  const CliRun r = cli("mesh " + p("mesh.pcd") + " --plan " + p("base_plan.json") + " --hand-eye " + p("handeye.json") +
                       " --pose " + pose + " --convention rpy --json " + p("base.json"));
  ASSERT_EQ(r.code, 0) << r.err;
  const json j = json::parse(slurp(p("base.json")));
  EXPECT_EQ(j["plan_frame"], "base");
  const json plan = json::parse(slurp(p("base_plan.json")));
  EXPECT_EQ(plan["frame"]["name"], "base");
  // The first pose of each weld is base_T_gripper * gripper_T_camera * (its path's first point).
  Eigen::Matrix3d R = (Eigen::AngleAxisd(20.09 * M_PI / 180, Eigen::Vector3d::UnitZ()) *
                       Eigen::AngleAxisd(3.37 * M_PI / 180, Eigen::Vector3d::UnitY()) *
                       Eigen::AngleAxisd(-174.76 * M_PI / 180, Eigen::Vector3d::UnitX()))
                          .toRotationMatrix();
  Eigen::Isometry3d base_T_gripper = Eigen::Isometry3d::Identity();
  base_T_gripper.linear() = R;
  base_T_gripper.translation() = Eigen::Vector3d(-272.08, 647.67, 419.28);
  Eigen::Matrix4d m;
  m << 0.9997, 0.0221, -0.0051, -40.7215, -0.0221, 0.9996, 0.0147, 115.4470, 0.0054, -0.0146, 0.9999, -126.3277, 0, 0,
      0, 1;
  Eigen::Isometry3d gripper_T_camera(m);
  ASSERT_EQ(plan["welds"].size(), j["crossings"].size());
  for (std::size_t k = 0; k < plan["welds"].size(); ++k) {
    const Eigen::Vector3d expected = base_T_gripper * gripper_T_camera * v3(j["crossings"][k]["path"][0]);
    // 4-decimal matrices are re-orthonormalised by the reader: within 0.05 mm.
    EXPECT_LT((v3(plan["welds"][k]["poses"][0]["p"]) - expected).norm(), 0.05) << k;
  }
  const CliRun e = cli("export " + p("base_plan.json") + " --format jbi -o " + p("MESH.JBI"));
  EXPECT_EQ(e.code, 0) << e.err;
  // In the robot base: no camera-frame warning anywhere.
  for (const auto& [format, w] : exportEveryFormat(cli, p, p("base_plan.json"), "base")) {
    EXPECT_EQ(w.stderr_lines, 0u) << format;
    EXPECT_EQ(w.json_warnings, 0u) << format;
    EXPECT_FALSE(w.in_header) << format;
  }
}

TEST_F(MeshCli, BadInput) {
  // No bars: a flat plate.
  {
    std::ofstream f(p("plate.xyz"));
    for (int i = 0; i < 200; ++i)
      for (int k = 0; k < 200; ++k) f << i * 0.5 << " " << k * 0.5 << " 400\n";
  }
  expectBadInput(cli("mesh " + p("plate.xyz") + " --plan " + p("bad1.json")), "no bars found", p("bad1.json"));
  // Not a steel mesh: a T-joint whose plate strips fit as bars crossing close together (issue 20 §1).
  ASSERT_EQ(cli("simulate tjoint --seed 6 --spacing-mm 0.3 --random-pose true --angle-deg 100 --both-sides true -o " +
                p("tjoint.pcd") + " --truth " + p("tjoint.json"))
                .code,
            0);
  expectBadInput(cli("mesh " + p("tjoint.pcd") + " --plan " + p("bad0.json")), "not a steel mesh", p("bad0.json"));
  // The paper's method needs the measured diameters.
  expectBadInput(cli("mesh " + p("mesh.pcd") + " --method paper --plan " + p("bad2.json")), "--upper-diameter-mm",
                 p("bad2.json"));
  expectBadInput(cli("mesh " + p("nothere.pcd") + " --plan " + p("bad3.json")), "nothere.pcd", p("bad3.json"));
  expectBadInput(cli("mesh " + p("mesh.pcd") + " --upper-diameter-mm -3"), "--upper-diameter-mm = -3 is out of range",
                 "");
  expectBadInput(cli("mesh " + p("mesh.pcd") + " --method magic"), "method", "");
  expectBadInput(cli("mesh " + p("mesh.pcd") + " --no-such-option 1"), "--no-such-option", "");
  // Pose without hand-eye, hand-eye without pose, a bad pose value, a hand-eye file without the key.
  expectBadInput(cli("mesh " + p("mesh.pcd") + " --plan " + p("bad4.json") + " --pose 1,2,3,4,5,6 --convention rpy"),
                 "--hand-eye", p("bad4.json"));
  {
    std::ofstream f(p("handeye2.json"));
    f << R"({"gripper_T_camera": [[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]]})";
  }
  expectBadInput(cli("mesh " + p("mesh.pcd") + " --plan " + p("bad5.json") + " --hand-eye " + p("handeye2.json")),
                 "--pose", p("bad5.json"));
  expectBadInput(cli("mesh " + p("mesh.pcd") + " --plan " + p("bad6.json") + " --hand-eye " + p("handeye2.json") +
                     " --pose 1,2,x,4,5,6 --convention rpy"),
                 "'x' is not a number", p("bad6.json"));
  {
    std::ofstream f(p("handeye3.json"));
    f << R"({"something": 1})";
  }
  expectBadInput(cli("mesh " + p("mesh.pcd") + " --plan " + p("bad7.json") + " --hand-eye " + p("handeye3.json") +
                     " --pose 1,2,3,4,5,6 --convention rpy"),
                 "handeye3.json", p("bad7.json"));
  // A JSON result that cannot be written leaves no plan behind either.
  expectBadInput(cli("mesh " + p("mesh.pcd") + " --plan " + p("bad8.json") + " --json " + p("no/such/dir/r.json")),
                 "r.json", p("bad8.json"));
}

}  // namespace
