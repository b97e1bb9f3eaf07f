// weldbench-cli vgroove end to end (label "cli"): simulate curved-vgroove ->
// vgroove -> DESIGN §4.1's keys against the truth; --plan writes one weld a
// bead that `export --format jbi` turns into a program whose per-pose speeds
// are the plan's; the seed 003 preset; bad input exits 2 with one line and
// writes nothing.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <string>

#include "tests/cli/cli_runner.h"

namespace fs = std::filesystem;
using nlohmann::json;
using wb::test::CliRun;
using wb::test::slurp;

namespace {

class VGrooveCli : public ::testing::Test {
 protected:
  static fs::path dir() {
    static const fs::path d = fs::temp_directory_path() / ("wb_cli_vgroove_" + std::to_string(::getpid()));
    return d;
  }
  static std::string p(const std::string& name) { return (dir() / name).string(); }
  static CliRun cli(const std::string& args) { return wb::test::runCli(WB_CLI, dir(), args); }
  static void SetUpTestSuite() {
    fs::remove_all(dir());
    fs::create_directories(dir());
    const CliRun r =
        cli("simulate curved-vgroove --seed 4 --spacing-mm 0.2 --weld-length-mm 80 --curve-amplitude-mm 5 "
            "--root-gap-mm 1 --root-gap-end-mm 3 --depth-end-mm 8 --random-pose true -o " +
            p("groove.pcd") + " --truth " + p("truth.json"));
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

TEST_F(VGrooveCli, KeysAgainstTheTruth) {
  const CliRun r = cli("vgroove " + p("groove.pcd") + " --bead-area-mm2 13 --layers 3 --json " + p("out.json"));
  ASSERT_EQ(r.code, 0) << r.err;
  const json j = json::parse(slurp(p("out.json")));
  const json truth = json::parse(slurp(p("truth.json")));
  ASSERT_GT(j["sections"].size(), 20u);
  double s_prev = -1;
  for (const auto& s : j["sections"]) {
    for (const char* k : {"s_mm", "Pt1", "Pt2", "Pt3", "Pt4", "area_mm2", "groove_angle_deg", "depth_mm"})
      ASSERT_TRUE(s.contains(k)) << k;
    EXPECT_NEAR(s["s_mm"].get<double>() - s_prev, s_prev < 0 ? s["s_mm"].get<double>() + 1 : 2.0, 1e-9);
    s_prev = s["s_mm"].get<double>();
    // The truth: 45 deg in the plane y = const, less in a plane normal to a
    // curved groove; depth 8-10 mm; area d (g + d tan 22.5) from 8 (1 + 3.3)
    // to 10 (3 + 4.1) mm^2 between the ends.
    EXPECT_GT(s["groove_angle_deg"].get<double>(), 40);
    EXPECT_LT(s["groove_angle_deg"].get<double>(), 45.5);
    EXPECT_GT(s["depth_mm"].get<double>(), 7.9);
    EXPECT_LT(s["depth_mm"].get<double>(), 10.1);
    EXPECT_GT(s["area_mm2"].get<double>(), 30);
    EXPECT_LT(s["area_mm2"].get<double>(), 72);
  }
  // --layers 3: layer k holds about k beads, so 1, 2, 3 (n = round(area / 13) is 4 or 5, at least 3).
  ASSERT_EQ(j["layers"].size(), 3u);
  std::size_t beads = 0, poses = 0;
  for (std::size_t l = 0; l < 3; ++l) {
    EXPECT_EQ(j["layers"][l]["layer"], l + 1);
    for (const auto& b : j["layers"][l]["beads"]) {
      ++beads;
      poses += b["poses"].get<std::size_t>();
      EXPECT_EQ(b["poses"].get<std::size_t>(), j["sections"].size());
      EXPECT_LE(b["speed_mm_s"]["min"].get<double>(), b["speed_mm_s"]["max"].get<double>());
    }
  }
  EXPECT_EQ(j["beads"].get<std::size_t>(), beads);
  EXPECT_EQ(j["poses"].get<std::size_t>(), poses);
}

TEST_F(VGrooveCli, APlanWhoseJbiSpeedsAreThePlans) {
  // Beads of 8 mm^2 at 6 mm/s: the sections' beads differ from it, so the speed is compensated per pose.
  const CliRun r = cli("vgroove " + p("groove.pcd") + " --bead-area-mm2 8 --beads-per-layer 1,2,3 --plan " +
                       p("plan.json") + " --json -");
  ASSERT_EQ(r.code, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["plan_frame"], "camera");
  const json plan = json::parse(slurp(p("plan.json")));
  ASSERT_EQ(plan["welds"].size(), 6u);
  std::vector<double> want;  // the plan's speed of each welding move, in order
  int with_v = 0;
  for (std::size_t w = 0; w < plan["welds"].size(); ++w) {
    const json& weld = plan["welds"][w];
    EXPECT_EQ(weld["process"], "arc");
    EXPECT_EQ(weld["layer"], w == 0 ? 1 : (w < 3 ? 2 : 3));
    const double v0 = weld["speed_mm_s"].get<double>();
    EXPECT_DOUBLE_EQ(v0, 6.0);
    for (std::size_t k = 1; k < weld["poses"].size(); ++k) {  // the first pose is reached at the travel speed
      const json& pose = weld["poses"][k];
      with_v += pose.contains("v");
      want.push_back(pose.contains("v") ? pose["v"].get<double>() : v0);
    }
  }
  EXPECT_GT(with_v, 0);
  const CliRun e = cli("export " + p("plan.json") + " --format jbi -o " + p("groove.jbi"));
  ASSERT_EQ(e.code, 0) << e.err;
  // The welding moves: MOVL between ARCON and ARCOF, each with its V=.
  std::istringstream in(slurp(p("groove.jbi")));
  std::string line;
  bool arc = false;
  std::vector<double> got;
  const std::regex v(R"(^MOVL .* V=([0-9.]+))");
  int arcon = 0;
  while (std::getline(in, line)) {
    if (line.rfind("ARCON", 0) == 0) {
      arc = true;
      ++arcon;
      continue;
    }
    if (line.rfind("ARCOF", 0) == 0) arc = false;
    std::smatch m;
    if (arc && std::regex_search(line, m, v)) got.push_back(std::stod(m[1].str()));
  }
  EXPECT_EQ(arcon, 6);
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t i = 0; i < got.size(); ++i) EXPECT_NEAR(got[i], want[i], 0.05 + 1e-9) << "move " << i;  // V=0.1 mm/s
}

TEST_F(VGrooveCli, TheSeed003Preset) {
  const CliRun r = cli("vgroove " + p("groove.pcd") + " --preset paper003 --max-opening-deg 70 --json -");
  ASSERT_EQ(r.code, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["method"], "paper003");
  EXPECT_EQ(j["preset"], "paper003");
  EXPECT_EQ(j["beads_per_layer"], json::array({1, 2, 3}));
}

TEST_F(VGrooveCli, BadInputsExit2WithOneLine) {
  // No groove: a T-joint's plates.
  ASSERT_EQ(cli("simulate tjoint --seed 1 --spacing-mm 0.8 -o " + p("tjoint.pcd") + " --truth " + p("tj.json")).code,
            0);
  expectBadInput(cli("vgroove " + p("tjoint.pcd") + " --plan " + p("bad1.json")), p("tjoint.pcd"), p("bad1.json"));
  // A groove outside the rules: 45 deg against at most 40.
  expectBadInput(
      cli("vgroove " + p("groove.pcd") + " --min-opening-deg 20 --max-opening-deg 40 --plan " + p("bad2.json")),
      "opening angle", p("bad2.json"));
  // A bead area <= 0.
  expectBadInput(cli("vgroove " + p("groove.pcd") + " --bead-area-mm2 0 --plan " + p("bad3.json")), "--bead-area-mm2",
                 p("bad3.json"));
  expectBadInput(cli("vgroove " + p("groove.pcd") + " --bead-area-mm2 -5"), "--bead-area-mm2", "");
  expectBadInput(cli("vgroove " + p("groove.pcd") + " --beads-per-layer 1,x,3"), "beads_per_layer", "");
  expectBadInput(cli("vgroove " + p("groove.pcd") + " --beads-per-layer 1,2 --layers 3"), "layers", "");
  expectBadInput(cli("vgroove " + p("groove.pcd") + " --preset paper004"), "--preset", "");
  expectBadInput(cli("vgroove " + p("groove.pcd") + " --min-depth-mm 20 --max-depth-mm 10"), "--min-depth-mm", "");
  expectBadInput(cli("vgroove " + p("missing.pcd")), p("missing.pcd"), "");
}

}  // namespace
