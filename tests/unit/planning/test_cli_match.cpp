// weldbench-cli match end to end (label "cli", issue 18): a library of model
// seams written from their formulas, an observation made with a known
// motion; DESIGN §4.1's keys, the chosen model and its placement against that
// motion, a plan that `export` takes; --add-model; bad inputs exit 2 with one
// line and write nothing.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/cli/cli_runner.h"
#include "tests/unit/planning/seam_match_test_util.h"

namespace fs = std::filesystem;
using nlohmann::json;
using wb::test::CliRun;
using wb::test::slurp;

namespace {

json points(const std::vector<Eigen::Vector3d>& pts) {
  json a = json::array();
  for (const auto& p : pts) a.push_back({p.x(), p.y(), p.z()});
  return a;
}

void writeCsv(const std::string& path, const std::vector<Eigen::Vector3d>& pts) {
  std::ofstream f(path);
  f << "x,y,z\n";
  f.precision(10);
  for (const auto& p : pts) f << p.x() << "," << p.y() << "," << p.z() << "\n";
}

Eigen::Isometry3d matrix(const json& m) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) t.matrix()(r, c) = m[r][c].get<double>();
  return t;
}

class MatchCli : public ::testing::Test {
 protected:
  static fs::path dir() {
    static const fs::path d = fs::temp_directory_path() / ("wb_cli_match_" + std::to_string(::getpid()));
    return d;
  }
  static std::string p(const std::string& name) { return (dir() / name).string(); }
  static CliRun cli(const std::string& args) { return wb::test::runCli(WB_CLI, dir(), args); }
  static wb::test::Observed& observed() {
    static wb::test::Observed o;
    return o;
  }
  static void SetUpTestSuite() {
    fs::remove_all(dir());
    fs::create_directories(dir());
    const json lib = {{"version", 1},
                      {"units", "mm"},
                      {"models",
                       {{{"name", "S150-A12"}, {"points", points(wb::test::sSeam(12, 150))}, {"speed_mm_s", 8}},
                        {{"name", "S150-A10"}, {"points", points(wb::test::sSeam(10, 150))}},
                        {{"name", "saddle"}, {"closed", true}, {"points", points(wb::test::saddleSeam(50, 25))}}}}};
    std::ofstream(p("models.json")) << lib.dump(1);
    wb::SeamModel truth;
    truth.name = "S150-A12";
    truth.points = wb::test::sSeam(12, 150);
    observed() = wb::test::observe(truth, 0.1, 0.6, 1500, 20, 50, 0.05, 0.05, 3);
    writeCsv(p("observed.csv"), observed().points);
  }
  static void TearDownTestSuite() { fs::remove_all(dir()); }

  void expectBadInput(const CliRun& r, const std::string& mention, const std::string& no_file) {
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_NE(r.err.find(mention), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << "one line expected: " << r.err;
    if (!no_file.empty()) {
      EXPECT_FALSE(fs::exists(no_file)) << no_file;
    }
  }
};

TEST_F(MatchCli, KeysTheRightModelItsPlacementAndAPlanThatExports) {
  const CliRun r = cli("match " + p("observed.csv") + " --models " + p("models.json") + " --plan " + p("plan.json") +
                       " --json " + p("match.json"));
  ASSERT_EQ(r.code, 0) << r.err;
  const json j = json::parse(slurp(p("match.json")));
  for (const char* k : {"model", "scores", "model_T_observed", "rms_mm", "iterations", "inliers"})
    EXPECT_TRUE(j.contains(k)) << k;
  EXPECT_EQ(j["model"], "S150-A12");
  ASSERT_EQ(j["scores"].size(), 3u);
  EXPECT_EQ(j["scores"][0]["name"], "S150-A12");
  // The model's points moved by the estimate land where the known motion puts them.
  const Eigen::Isometry3d observed_T_model = matrix(j["model_T_observed"]).inverse();
  double worst = 0;
  for (const auto& q : wb::test::sSeam(12, 150))
    worst = std::max(worst, (observed_T_model * q - observed().observed_T_model * q).norm());
  EXPECT_LT(worst, 0.1);
  EXPECT_NEAR(j["rms_mm"].get<double>(), 0.05 * std::sqrt(2.0), 0.02);  // noise 0.05 per axis, across the seam
  EXPECT_GT(j["inliers"].get<double>(), 0.9 * 1500);
  EXPECT_EQ(j["plan_frame"], "camera");
  const json plan = json::parse(slurp(p("plan.json")));
  ASSERT_EQ(plan["welds"].size(), 1u);
  EXPECT_EQ(plan["welds"][0]["speed_mm_s"].get<double>(), 8);
  EXPECT_EQ(plan["welds"][0]["poses"].size(), wb::test::sSeam(12, 150).size());  // the complete path, not 60 %
  const json& first = plan["welds"][0]["poses"][0]["p"];
  const Eigen::Vector3d expected = observed().observed_T_model * wb::test::sSeam(12, 150).front();
  EXPECT_LT((Eigen::Vector3d(first[0], first[1], first[2]) - expected).norm(), 0.1);
  const CliRun e = cli("export " + p("plan.json") + " --format krl -o " + p("match.src"));
  ASSERT_EQ(e.code, 0) << e.err;
  EXPECT_NE(slurp(p("match.src")).find("LIN"), std::string::npos);
}

TEST_F(MatchCli, PaperPresetRunsSeed004sMethod) {
  const CliRun r =
      cli("match " + p("observed.csv") + " --models " + p("models.json") + " --preset paper004 --json " + p("pp.json"));
  ASSERT_EQ(r.code, 0) << r.err;
  const json j = json::parse(slurp(p("pp.json")));
  EXPECT_EQ(j["method"], "paper004");
  EXPECT_EQ(j["preset"], "paper004");
  EXPECT_EQ(j["scores"].size(), 3u);
}

TEST_F(MatchCli, AddModelFromPointsAndFromAPlanThenMatch) {
  writeCsv(p("s12.csv"), wb::test::sSeam(12, 150));
  CliRun r = cli("match --add-model S12 " + p("s12.csv") + " --models " + p("grown.json") + " --json -");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(json::parse(r.out)["library_models"], 1);
  // The plan written by the first test: its poses are on the observed seam (standoff 0).
  ASSERT_EQ(cli("match " + p("observed.csv") + " --models " + p("models.json") + " --plan " + p("plan2.json")).code, 0);
  r = cli("match --add-model from-plan " + p("plan2.json") + " --models " + p("grown.json") + " --json -");
  ASSERT_EQ(r.code, 0) << r.err;
  const json added = json::parse(r.out);
  EXPECT_EQ(added["library_models"], 2);
  EXPECT_EQ(added["poses"], wb::test::sSeam(12, 150).size());
  // A name already there is refused and the library is unchanged.
  const std::string before = slurp(p("grown.json"));
  expectBadInput(cli("match --add-model S12 " + p("s12.csv") + " --models " + p("grown.json")), "already", "");
  EXPECT_EQ(slurp(p("grown.json")), before);
  r = cli("match " + p("observed.csv") + " --models " + p("grown.json") + " --json -");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(json::parse(r.out)["model"], "");
}

// From images to the robot path: a pipe frame rendered by the simulator, the
// seam found in it (`seam`), matched to a library of the simulator's own
// saddles (branch radius 25, 30 and 35 mm) in their part frames. The truth is
// the frame's camera_T_part.
TEST_F(MatchCli, SeamFromAPipeFrameMatchedEndToEnd) {
  json lib = {{"models", json::array()}};
  for (int r : {25, 30, 35}) {
    const std::string prefix = p("m" + std::to_string(r));
    ASSERT_EQ(cli("simulate pipe --branch-radius-mm " + std::to_string(r) + " --frame " + prefix + " --json " + prefix +
                  "_sim.json")
                  .code,
              0);
    const json t = json::parse(slurp(prefix + "_truth.json"));
    const Eigen::Isometry3d part_T_camera = matrix(t["camera_T_part"]).inverse();
    std::vector<Eigen::Vector3d> curve;
    for (const auto& s : t["seams"])
      if (s["name"] == "intersection")
        for (const auto& q : s["points"]) curve.push_back(part_T_camera * Eigen::Vector3d(q[0], q[1], q[2]));
    ASSERT_GT(curve.size(), 100u);
    lib["models"].push_back({{"name", "saddle-r" + std::to_string(r)}, {"closed", true}, {"points", points(curve)}});
  }
  std::ofstream(p("pipes.json")) << lib.dump();
  // The observed part: the 30 mm branch seen with another seed's noise.
  ASSERT_EQ(cli("simulate pipe --seed 5 --frame " + p("obs") + " --json " + p("obs_sim.json")).code, 0);
  const CliRun s = cli("seam --image " + p("obs.png") + " --cloud " + p("obs.pcd") + " --intrinsics " + p("obs.yaml") +
                       " -o " + p("obs_seam.csv") + " --json " + p("obs_seam.json"));
  ASSERT_EQ(s.code, 0) << s.err;
  const CliRun r = cli("match " + p("obs_seam.csv") + " --models " + p("pipes.json") + " --json " + p("e2e.json"));
  ASSERT_EQ(r.code, 0) << r.err;
  const json j = json::parse(slurp(p("e2e.json")));
  EXPECT_EQ(j["model"], "saddle-r30");
  const json t = json::parse(slurp(p("obs_truth.json")));
  const Eigen::Isometry3d camera_T_part = matrix(t["camera_T_part"]);
  const Eigen::Isometry3d estimate = matrix(j["model_T_observed"]).inverse();
  // Against the true curve: the orthogonal saddle's symmetric placement is the same path.
  wb::SeamModel m30;
  m30.closed = true;
  for (const auto& q : lib["models"][1]["points"]) m30.points.emplace_back(q[0], q[1], q[2]);
  const wb::test::PathError e = wb::test::pathError(m30, estimate, camera_T_part);
  std::printf("end to end: %zu seam points, path RMS %.3f mm, max %.3f mm\n", j["observed_points"].get<std::size_t>(),
              e.rms, e.max);
  EXPECT_LT(e.rms, 0.1);  // the whole loop, from the stretch the camera saw
}

// Seed 004's chain end to end (its Tables 1-2 halved): a rendered stereo pair
// of the S-shaped narrow seam, the seam reconstructed from it (`seam --left
// --right --stereo`), matched to a library of S seams (amplitudes 10, 12 and
// 14 mm; a straight one) written from their formula in the part frame. The
// truth is the pair's camera_T_part (left camera).
TEST_F(MatchCli, StereoSeamMatchedEndToEndTwiceBetterThanSeed004) {
  fs::create_directories(dir() / "pair");
  ASSERT_EQ(
      cli("simulate narrow-seam --path s_curve --seed 3 --stereo " + p("pair/") + " --json " + p("pair.json")).code, 0);
  const CliRun s = cli("seam --left " + p("pair/left.png") + " --right " + p("pair/right.png") + " --stereo " +
                       p("pair/stereo.yaml") + " -o " + p("stereo_seam.csv") + " --json " + p("stereo_seam.json"));
  ASSERT_EQ(s.code, 0) << s.err;
  const json lib = {{"models",
                     {{{"name", "S150-A12"}, {"points", points(wb::test::sSeam(12, 150))}},
                      {{"name", "S150-A10"}, {"points", points(wb::test::sSeam(10, 150))}},
                      {{"name", "S150-A14"}, {"points", points(wb::test::sSeam(14, 150))}},
                      {{"name", "straight-150"}, {"points", points(wb::test::straightSeam(150))}}}}};
  std::ofstream(p("s_models.json")) << lib.dump();
  const CliRun r = cli("match " + p("stereo_seam.csv") + " --models " + p("s_models.json") + " --json " + p("st.json"));
  ASSERT_EQ(r.code, 0) << r.err;
  const json j = json::parse(slurp(p("st.json")));
  EXPECT_EQ(j["model"], "S150-A12");
  const json t = json::parse(slurp(p("pair/truth.json")));
  ASSERT_DOUBLE_EQ(t["s_amplitude_mm"].get<double>(), 12);
  ASSERT_DOUBLE_EQ(t["seam_length_mm"].get<double>(), 150);
  wb::SeamModel s12;
  s12.points = wb::test::sSeam(12, 150);
  const wb::test::PathError e =
      wb::test::pathError(s12, matrix(j["model_T_observed"]).inverse(), matrix(t["camera_T_part"]));
  std::printf("stereo end to end: %zu seam points, path RMSE per axis %.3f %.3f %.3f mm, max %.3f mm\n",
              j["observed_points"].get<std::size_t>(), e.rmse_axis.x(), e.rmse_axis.y(), e.rmse_axis.z(), e.max);
  EXPECT_LE(e.rmse_axis.x(), 0.21);
  EXPECT_LE(e.rmse_axis.y(), 0.175);
  EXPECT_LE(e.rmse_axis.z(), 0.335);
}

TEST_F(MatchCli, BadInputsExitTwoWithOneLine) {
  std::ofstream(p("empty.json")) << R"({"models": []})";
  expectBadInput(cli("match " + p("observed.csv") + " --models " + p("empty.json") + " --plan " + p("no1.json")),
                 "no models", p("no1.json"));
  writeCsv(p("two.csv"), {{0, 0, 400}, {1, 0, 400}});
  expectBadInput(cli("match " + p("two.csv") + " --models " + p("models.json") + " --plan " + p("no2.json")),
                 "at least 3 points", p("no2.json"));
  std::ofstream(p("nopoints.json")) << R"({"models": [{"name": "A", "closed": false}]})";
  expectBadInput(cli("match " + p("observed.csv") + " --models " + p("nopoints.json") + " --plan " + p("no3.json")),
                 "models[0] \"A\"", p("no3.json"));
  std::ofstream(p("onepoint.json")) << R"({"models": [{"name": "B", "points": [[1, 2, 3], [1, 2, 3]]}]})";
  expectBadInput(cli("match " + p("observed.csv") + " --models " + p("onepoint.json")), "\"B\": points", "");
  expectBadInput(cli("match " + p("observed.csv")), "--models", "");
  expectBadInput(cli("match " + p("observed.csv") + " --models " + p("models.json") + " --preset paper999"), "paper999",
                 "");
}

}  // namespace
