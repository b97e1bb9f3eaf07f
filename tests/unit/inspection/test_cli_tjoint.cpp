// weldbench-cli tjoint end to end (label "cli"): simulate -> tjoint -> the
// DESIGN §4 keys against the truth, the CSV and the HTML report; bad input
// exits 2 with one line naming the file and writes no output.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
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

class TJointCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = fs::temp_directory_path() / ("wb_cli_tjoint_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    // One modest scan for the suite: 88 deg, unequal legs, convex bead.
    const CliRun r =
        cli("simulate tjoint --seed 66 --spacing-mm 0.3 --angle-deg 88 --leg-height-mm 6 --leg-width-mm 7 "
            "--convexity-mm 0.6 -o " +
            p("scan.pcd") + " --truth " + p("truth.json"));
    ASSERT_EQ(r.code, 0) << r.err;
    truth_ = nlohmann::json::parse(slurp(p("truth.json")));
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }

  static CliRun cli(const std::string& args) { return wb::test::runCli(WB_CLI, dir_, args); }
  static std::string p(const std::string& name) { return (dir_ / name).string(); }
  // Exit 2, one line naming `mention`, none of `outputs` written, no temporary files.
  void expectBadInput(const CliRun& r, const std::string& mention, const std::vector<std::string>& outputs) {
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_NE(r.err.find(mention), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << "one line expected: " << r.err;
    for (const auto& f : outputs) EXPECT_FALSE(fs::exists(f)) << f;
    for (const auto& e : fs::directory_iterator(dir_))
      EXPECT_EQ(e.path().string().find(".tmp-"), std::string::npos) << "temporary file left: " << e.path();
  }

  static fs::path dir_;
  static nlohmann::json truth_;
};

fs::path TJointCli::dir_;
nlohmann::json TJointCli::truth_;

TEST_F(TJointCli, JsonCsvAndReport) {
  const CliRun r = cli("tjoint " + p("scan.pcd") + " --csv " + p("slices.csv") + " --report " + p("report.html") +
                       " --level B --nominal-throat-mm 4.6 --json " + p("result.json"));
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(slurp(p("result.json")));
  // DESIGN §4's keys.
  for (const char* k : {"angle_deg", "leg_height_mm", "leg_width_mm", "throat_mm", "convexity_mm", "rib_plane",
                        "base_plane", "joint_line", "slices", "iso5817", "timing_ms"})
    ASSERT_TRUE(j.contains(k)) << k;
  for (const char* k : {"s_mm", "leg_height_mm", "leg_width_mm", "throat_mm"})
    EXPECT_TRUE(j["slices"][0].contains(k)) << k;
  EXPECT_TRUE(j["joint_line"].contains("point") && j["joint_line"].contains("direction"));
  // Against the truth (the issue's bounds).
  EXPECT_NEAR(j["angle_deg"].get<double>(), truth_["angle_deg"].get<double>(), 0.05);
  EXPECT_NEAR(j["leg_height_mm"].get<double>(), truth_["leg_height_mm"].get<double>(), 0.1);
  EXPECT_NEAR(j["leg_width_mm"].get<double>(), truth_["leg_width_mm"].get<double>(), 0.1);
  EXPECT_NEAR(j["throat_mm"].get<double>(), truth_["throat_mm"].get<double>(), 0.1);
  EXPECT_NEAR(j["convexity_mm"].get<double>(), truth_["convexity_mm"].get<double>(), 0.15);
  for (const char* plane : {"rib_plane", "base_plane"}) {
    double dot = 0;
    for (int i = 0; i < 3; ++i) dot += j[plane][i].get<double>() * truth_[plane][i].get<double>();
    EXPECT_GT(dot, std::cos(0.05 * M_PI / 180)) << plane;
    EXPECT_NEAR(j[plane][3].get<double>(), truth_[plane][3].get<double>(), 0.05) << plane;
  }
  EXPECT_EQ(j["iso5817"]["level"], "B");
  EXPECT_TRUE(j["iso5817"]["verdict"] == "pass" || j["iso5817"]["verdict"] == "fail");
  EXPECT_TRUE(j["iso5817"]["levels"].contains("C"));
  EXPECT_TRUE(j.contains("aws_d1_1"));
  EXPECT_TRUE(j["timing_ms"].contains("read") && j["timing_ms"].contains("total"));
  // One CSV row per slice, after the header.
  const std::string csv = slurp(p("slices.csv"));
  EXPECT_EQ(std::size_t(std::count(csv.begin(), csv.end(), '\n')), j["slices"].size() + 1);
  EXPECT_EQ(csv.rfind("s_mm,valid,leg_height_mm,leg_width_mm,throat_mm,convexity_mm", 0), 0u);
  // A self-contained report: inline SVG, the scan's name, no external resources.
  const std::string html = slurp(p("report.html"));
  EXPECT_NE(html.find("<svg"), std::string::npos);
  EXPECT_NE(html.find("scan.pcd"), std::string::npos);
  EXPECT_NE(html.find("ISO 5817"), std::string::npos);
  EXPECT_EQ(html.find("http://www.w3.org/1999/xlink"), std::string::npos);
  EXPECT_EQ(html.find("src=\""), std::string::npos);
  EXPECT_EQ(html.find("<link"), std::string::npos);
}

TEST_F(TJointCli, RecipeCarriesParametersAndFlagsOverride) {
  std::ofstream(p("recipe.json")) << R"({"version": 1, "stages": [
      {"type": "pass_through", "field": "z", "min": -50, "max": 100},
      {"type": "tjoint", "slice_step_mm": 5},
      {"type": "weld_grading", "level": "D"}]})";
  const CliRun r = cli("tjoint " + p("scan.pcd") + " --recipe " + p("recipe.json") + " --level C");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["iso5817"]["level"], "C");  // the flag wins
  ASSERT_GE(j["slices"].size(), 2u);
  EXPECT_NEAR(j["slices"][1]["s_mm"].get<double>() - j["slices"][0]["s_mm"].get<double>(), 5.0, 1e-9);
  EXPECT_TRUE(j["timing_ms"].contains("recipe"));
}

TEST_F(TJointCli, PaperMethodMeasuresNoConvexity) {
  const CliRun r = cli("tjoint " + p("scan.pcd") + " --method paper --pass-x-min -10 --pass-x-max 10 --json -");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["method"], "paper");
  EXPECT_TRUE(j["convexity_mm"].is_null());
  EXPECT_TRUE(j["timing_ms"].contains("fpfh"));
}

TEST_F(TJointCli, HelpComesFromTheDeclarations) {
  const CliRun r = cli("tjoint --help");
  ASSERT_EQ(r.code, 0);
  for (const char* flag : {"--slice-step-mm", "--toe-k-sigma", "--level", "--nominal-throat-mm", "--fpfh-radius-factor",
                           "--report", "--csv", "--recipe"})
    EXPECT_NE(r.out.find(flag), std::string::npos) << flag;
}

TEST_F(TJointCli, BadInputs) {
  const std::vector<std::string> outs = {p("bad.json"), p("bad.csv"), p("bad.html")};
  const std::string outputs = " --json " + outs[0] + " --csv " + outs[1] + " --report " + outs[2];
  // A missing scan.
  expectBadInput(cli("tjoint " + p("missing.pcd") + outputs), "missing.pcd", outs);
  // A scan of one flat plate.
  {
    std::ofstream f(p("plate.xyz"));
    for (int a = 0; a < 200; ++a)
      for (int b = 0; b < 150; ++b) f << a * 0.4 << " " << b * 0.4 << " " << 0.01 * ((a * 7 + b * 13) % 5) << "\n";
  }
  expectBadInput(cli("tjoint " + p("plate.xyz") + outputs), "plate.xyz: tjoint: found only one plane", outs);
  // An option that does not exist, a value out of range, a report that is not HTML.
  expectBadInput(cli("tjoint " + p("scan.pcd") + " --slice-width 3" + outputs), "unknown option --slice-width", outs);
  expectBadInput(cli("tjoint " + p("scan.pcd") + " --slice-step-mm 0" + outputs), "--slice-step-mm = 0 is out of range",
                 outs);
  expectBadInput(cli("tjoint " + p("scan.pcd") + " --report " + p("report.pdf")), "report.pdf", {p("report.pdf")});
  // A recipe with an unknown stage.
  std::ofstream(p("bad_recipe.json")) << R"({"version": 1, "stages": [{"type": "sharpen"}]})";
  expectBadInput(cli("tjoint " + p("scan.pcd") + " --recipe " + p("bad_recipe.json") + outputs), "bad_recipe.json",
                 outs);
  // An output folder that does not exist: nothing is computed or written.
  expectBadInput(cli("tjoint " + p("scan.pcd") + " --csv " + p("nowhere/s.csv")), "does not exist", {});
}

}  // namespace
