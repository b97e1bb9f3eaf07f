// weldbench-cli saddle end to end (label "cli"): simulate pipe -> saddle ->
// DESIGN §4.1's keys against the truth; --plan writes a plan that `export
// --format rapid` takes; bad input exits 2 with one line and writes nothing.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/cli/cli_runner.h"

namespace fs = std::filesystem;
using nlohmann::json;
using wb::test::CliRun;
using wb::test::slurp;

namespace {

class SaddleCli : public ::testing::Test {
 protected:
  static fs::path dir() {
    static const fs::path d = fs::temp_directory_path() / ("wb_cli_saddle_" + std::to_string(::getpid()));
    return d;
  }
  static std::string p(const std::string& name) { return (dir() / name).string(); }
  static CliRun cli(const std::string& args) { return wb::test::runCli(WB_CLI, dir(), args); }
  static void SetUpTestSuite() {
    fs::remove_all(dir());
    fs::create_directories(dir());
    const CliRun r = cli("simulate pipe --seed 4 --spacing-mm 0.4 --axis-angle-deg 75 --offset-mm 6 -o " +
                         p("pipe.pcd") + " --truth " + p("truth.json"));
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
  }
};

TEST_F(SaddleCli, KeysAgainstTheTruthAndAPlanThatExportsToRapid) {
  const CliRun r = cli("saddle " + p("pipe.pcd") + " --plan " + p("plan.json") + " --json " + p("saddle.json"));
  ASSERT_EQ(r.code, 0) << r.err;
  const json j = json::parse(slurp(p("saddle.json")));
  const json truth = json::parse(slurp(p("truth.json")));
  ASSERT_EQ(j["pipes"].size(), 2u);
  for (int k = 0; k < 2; ++k) {
    for (const char* key : {"point", "axis", "radius_mm"}) EXPECT_TRUE(j["pipes"][k].contains(key)) << key;
    EXPECT_NEAR(j["pipes"][k]["radius_mm"].get<double>(), truth["pipes"][k]["radius_mm"].get<double>(), 0.05);
  }
  EXPECT_EQ(j["kind"], truth["kind"]);
  EXPECT_EQ(j["kind"], "oblique_offset");
  EXPECT_NEAR(j["axis_angle_deg"].get<double>(), 75, 0.05);
  EXPECT_NEAR(j["offset_mm"].get<double>(), 6, 0.1);
  EXPECT_LT(j["seam_rms_mm"].get<double>(), 0.05);
  EXPECT_GT(j["poses"].get<int>(), 100);
  EXPECT_LE(j["max_step_deg"].get<double>(), 0.2);
  EXPECT_EQ(j["plan_frame"], "camera");
  const json plan = json::parse(slurp(p("plan.json")));
  ASSERT_EQ(plan["welds"].size(), 1u);
  EXPECT_EQ(plan["welds"][0]["poses"].size(), j["poses"].get<std::size_t>());
  EXPECT_EQ(plan["welds"][0]["process"], "arc");
  const CliRun e = cli("export " + p("plan.json") + " --format rapid -o " + p("saddle.mod"));
  ASSERT_EQ(e.code, 0) << e.err;
  EXPECT_NE(slurp(p("saddle.mod")).find("MoveL"), std::string::npos);
}

TEST_F(SaddleCli, ASeamGivenAsCsvPlacesThePath) {
  // The simulator's true seam (the curve where the pipes meet, scan frame) as a seam from the images would give it.
  const json truth = json::parse(slurp(p("truth.json")));
  {
    std::ofstream s(p("true_seam.csv"));
    s << "x,y,z\n";
    for (std::size_t i = 0; i < truth["curve"].size(); i += 10)
      s << truth["curve"][i][0].get<double>() << "," << truth["curve"][i][1].get<double>() << ","
        << truth["curve"][i][2].get<double>() << "\n";
  }
  const CliRun r = cli("saddle " + p("pipe.pcd") + " --seam " + p("true_seam.csv") + " --json -");
  ASSERT_EQ(r.code, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["seam"], p("true_seam.csv"));
  EXPECT_LT(j["seam_rms_mm"].get<double>(), 0.05);   // the true seam lies on the fitted pipes' curve
  EXPECT_GT(j["seen_fraction"].get<double>(), 0.9);  // and reaches all round it
  EXPECT_LT(j["position_rms_mm"].get<double>(), 0.05);
}

TEST_F(SaddleCli, BadInputsExit2WithOneLine) {
  // No pipes: a T-joint's plates.
  ASSERT_EQ(cli("simulate tjoint --seed 1 --spacing-mm 0.8 -o " + p("tjoint.pcd") + " --truth " + p("tj.json")).code,
            0);
  expectBadInput(cli("saddle " + p("tjoint.pcd") + " --plan " + p("bad1.json")), p("tjoint.pcd"), p("bad1.json"));
  // paper001 on an oblique intersection.
  expectBadInput(cli("saddle " + p("pipe.pcd") + " --method paper001 --plan " + p("bad2.json")), "orthogonal",
                 p("bad2.json"));
  // A given seam nowhere near the curve.
  {
    std::ofstream s(p("far.csv"));
    s << "x,y,z\n0,0,5000\n1,0,5000\n";
  }
  expectBadInput(cli("saddle " + p("pipe.pcd") + " --seam " + p("far.csv") + " --plan " + p("bad3.json")), "seam",
                 p("bad3.json"));
  {
    std::ofstream s(p("broken.csv"));
    s << "x,y,z\n1,2\n";
  }
  expectBadInput(cli("saddle " + p("pipe.pcd") + " --seam " + p("broken.csv")), p("broken.csv") + ": line 2", "");
  expectBadInput(cli("saddle " + p("pipe.pcd") + " --pose 1,2,3"), "--plan", "");
  // Two parallel pipes (by hand: radii 30 and 20 mm, axes along y, 120 mm apart).
  {
    std::ofstream s(p("parallel.xyz"));
    for (int k = 0; k < 400; ++k)
      for (int a = 0; a < 180; ++a) {
        const double t = a * 3.14159265358979 / 179, y = -100 + 0.5 * k;
        s << 30 * std::cos(t) << " " << y << " " << 30 * std::sin(t) << "\n";
        s << 120 + 20 * std::cos(t) << " " << y << " " << 20 * std::sin(t) << "\n";
      }
  }
  expectBadInput(cli("saddle " + p("parallel.xyz") + " --plan " + p("bad4.json")), "parallel", p("bad4.json"));
  expectBadInput(cli("saddle " + p("pipe.pcd") + " --max-step-deg 0"), "--max-step-deg", "");
}

}  // namespace
