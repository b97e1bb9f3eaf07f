// Drives the real weldbench-cli binary as a script or a production line would.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "tests/cli/cli_fixture.h"

namespace fs = std::filesystem;

namespace {

using wb::test::CliRun;
using wb::test::CliTest;
using wb::test::slurp;

const char* kSmallTjoint = "simulate tjoint --seed 7 --spacing-mm 0.5";

TEST_F(CliTest, SimulateInfoFilter) {
  // simulate
  auto sim =
      json(cli(std::string(kSmallTjoint) + " -o " + p("scan.pcd") + " --truth " + p("truth.json") + " --json -"));
  ASSERT_TRUE(fs::exists(p("scan.pcd")));
  const auto truth = nlohmann::json::parse(slurp(p("truth.json")));
  for (const char* k : {"angle_deg", "leg_height_mm", "leg_width_mm", "throat_mm", "convexity_mm", "rib_plane",
                        "base_plane", "joint_line"})
    EXPECT_TRUE(truth.contains(k)) << k;
  const std::size_t n = sim["points"].get<std::size_t>();
  ASSERT_GT(n, 1000u);

  // info: the count simulate reported; no NaNs in a simulated scan; spacing near the requested 0.5 mm.
  auto info = json(cli("info " + p("scan.pcd") + " --json -"));
  for (const char* k : {"points", "bounds_min", "bounds_max", "spacing_mm", "dropped"})
    EXPECT_TRUE(info.contains(k)) << k;
  EXPECT_EQ(info["points"].get<std::size_t>(), n);
  EXPECT_EQ(info["dropped"].get<std::size_t>(), 0u);
  EXPECT_GT(info["spacing_mm"].get<double>(), 0.2);
  EXPECT_LT(info["spacing_mm"].get<double>(), 1.0);
  EXPECT_EQ(info["unit_guess"], "mm");
  for (int a = 0; a < 3; ++a) EXPECT_LT(info["bounds_min"][a].get<double>(), info["bounds_max"][a].get<double>());

  // filter: keep the lower half of the z range, then thin with a 2 mm voxel grid.
  const double zmid = 0.5 * (info["bounds_min"][2].get<double>() + info["bounds_max"][2].get<double>());
  write("r.json", R"({"version": 1, "stages": [{"type": "pass_through", "field": "z", "max": )" + std::to_string(zmid) +
                      R"(}, {"type": "voxel_grid", "leaf_mm": 2}]})");
  const auto f =
      cli("filter " + p("scan.pcd") + " --recipe " + p("r.json") + " -o " + p("out.pcd") + " --json " + p("f.json"));
  ASSERT_EQ(f.code, 0) << f.err;
  EXPECT_TRUE(f.out.empty()) << "with --json FILE nothing goes to stdout";
  const auto fj = nlohmann::json::parse(slurp(p("f.json")));
  EXPECT_EQ(fj["points_in"].get<std::size_t>(), n);
  ASSERT_EQ(fj["stages"].size(), 2u);
  for (const auto& s : fj["stages"]) {
    EXPECT_TRUE(s.contains("type") && s.contains("points_out") && s.contains("ms"));
  }
  EXPECT_EQ(fj["stages"][0]["type"], "pass_through");
  EXPECT_LT(fj["stages"][0]["points_out"].get<std::size_t>(), n);
  EXPECT_LT(fj["stages"][1]["points_out"].get<std::size_t>(), fj["stages"][0]["points_out"].get<std::size_t>());
  EXPECT_EQ(fj["points_out"], fj["stages"][1]["points_out"]);
  auto info2 = json(cli("info " + p("out.pcd") + " --json -"));
  EXPECT_EQ(info2["points"], fj["points_out"]);
  EXPECT_LE(info2["bounds_max"][2].get<double>(), zmid + 2.0);  // voxel centroids of points with z <= zmid
}

TEST_F(CliTest, FilterFindsASimulatedConeAndReportsIt) {
  // A cone-block scan (camera above, 0.03 mm noise); the recipe crops around
  // the first block (a box on its true axis, as a person would draw it) and
  // runs ransac_cone keeping the cone's points.
  json(cli("simulate cones --seed 4 --spacing-mm 0.4 -o " + p("cones.pcd") + " --truth " + p("truth.json")));
  const auto truth = nlohmann::json::parse(slurp(p("truth.json")));
  const auto& c = truth["cones"][0];
  auto v3 = [](const nlohmann::json& j) { return std::array<double, 3>{j[0], j[1], j[2]}; };
  const auto apex = v3(c["apex"]), z = v3(c["axis"]);
  // x normal to the axis, y = z x x: the box's frame in the scan.
  std::array<double, 3> x =
      std::fabs(z[0]) < 0.9 ? std::array<double, 3>{0, -z[2], z[1]} : std::array<double, 3>{-z[2], 0, z[0]};
  const double xn = std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
  for (double& e : x) e /= xn;
  const std::array<double, 3> y = {z[1] * x[2] - z[2] * x[1], z[2] * x[0] - z[0] * x[2], z[0] * x[1] - z[1] * x[0]};
  nlohmann::json pose = nlohmann::json::array();
  for (int r = 0; r < 3; ++r) pose.push_back({x[r], y[r], z[r], apex[r]});
  pose.push_back({0, 0, 0, 1});
  const double half = c["radius_mm"].get<double>() - 1, top = c["depth_mm"].get<double>() + 2;
  const nlohmann::json recipe = {
      {"version", 1},
      {"stages",
       {{{"type", "crop_box"}, {"min", {-half, -half, -2.0}}, {"max", {half, half, top}}, {"pose", pose}},
        {{"type", "ransac_cone"}, {"distance_mm", 0.15}, {"keep", "inliers"}}}}};
  write("cone.json", recipe.dump());
  const auto fj =
      json(cli("filter " + p("cones.pcd") + " --recipe " + p("cone.json") + " -o " + p("cone.pcd") + " --json -"));
  ASSERT_EQ(fj["stages"].size(), 2u);
  const auto& st = fj["stages"][1];
  EXPECT_EQ(st["type"], "ransac_cone");
  for (const char* k : {"type", "points_out", "ms", "model"}) EXPECT_TRUE(st.contains(k)) << k;
  ASSERT_EQ(st["model"]["models"].size(), 1u);
  const auto& m = st["model"]["models"][0];
  for (const char* k : {"type", "apex", "axis", "half_angle_deg", "height_mm", "inliers", "rms_mm"})
    EXPECT_TRUE(m.contains(k)) << k;
  EXPECT_EQ(m["type"], "cone");
  // Within 3 sigma of the noise (0.03 mm) of the truth; the axis the same way up.
  double d2 = 0, dot = 0;
  for (int a = 0; a < 3; ++a) {
    d2 += std::pow(m["apex"][a].get<double>() - apex[a], 2);
    dot += m["axis"][a].get<double>() * z[a];
  }
  EXPECT_LT(std::sqrt(d2), 0.09);
  EXPECT_GT(dot, std::cos(0.43 * M_PI / 180));
  EXPECT_NEAR(m["half_angle_deg"].get<double>(), c["half_angle_deg"].get<double>(), 0.43);
  EXPECT_EQ(st["points_out"], m["inliers"]);
  EXPECT_EQ(fj["points_out"], m["inliers"]);
  EXPECT_EQ(json(cli("info " + p("cone.pcd") + " --json -"))["points"], m["inliers"]);
}

TEST_F(CliTest, SimulateIsDeterministic) {
  json(cli(std::string(kSmallTjoint) + " -o " + p("a.pcd") + " --truth " + p("a.json")));
  json(cli(std::string(kSmallTjoint) + " -o " + p("b.pcd") + " --truth " + p("b.json")));
  EXPECT_EQ(slurp(p("a.pcd")), slurp(p("b.pcd")));
  EXPECT_EQ(slurp(p("a.json")), slurp(p("b.json")));
}

TEST_F(CliTest, MissingFile) {
  expectBadInput(cli("info " + p("nope.pcd")), p("nope.pcd"), "");
  expectBadInput(cli("filter " + p("nope.pcd") + " --recipe " + p("nope.json") + " -o " + p("o.pcd")), p("nope.json"),
                 p("o.pcd"));
}

TEST_F(CliTest, TruncatedPcd) {
  json(cli(std::string(kSmallTjoint) + " -o " + p("scan.pcd") + " --truth " + p("t.json")));
  const std::string bytes = slurp(p("scan.pcd"));
  write("cut.pcd", bytes.substr(0, bytes.size() / 2));
  const auto r = cli("info " + p("cut.pcd"));
  expectBadInput(r, p("cut.pcd"), "");
  EXPECT_NE(r.err.find("truncated"), std::string::npos) << r.err;
  write("r.json", R"({"version": 1, "stages": [{"type": "voxel_grid", "leaf_mm": 1}]})");
  expectBadInput(cli("filter " + p("cut.pcd") + " --recipe " + p("r.json") + " -o " + p("o.pcd")), p("cut.pcd"),
                 p("o.pcd"));
}

// Issue 20 §5: numbers on the command line are read as the cloud files read them: hex refused (one line naming
// the flag), an underflowing value read as strtod gives it (0 or the denormal), never "not a number".
TEST_F(CliTest, CommandLineNumbersReadAsFilesReadThem) {
  expectBadInput(cli(std::string(kSmallTjoint) + " --angle-deg 0x58 -o " + p("hex.pcd") + " --truth " + p("hex.json")),
                 "simulate: --angle-deg '0x58' is not a number", p("hex.pcd"));
  json(cli(std::string(kSmallTjoint) + " -o " + p("scan.pcd") + " --truth " + p("t.json")));
  expectBadInput(cli("info " + p("scan.pcd") + " --max-coordinate 0x10 --json " + p("i.json")),
                 "--max-coordinate '0x10' is not a positive number", p("i.json"));
  expectBadInput(cli("transform --points " + p("none.csv") + " --hand-eye " + p("none.json") +
                     " --pose 0x10,0,0,0,0,0 -o " + p("b.csv")),
                 "'0x10' is not a number", p("b.csv"));
  // 1e-400 is 0: out of the slice step's range, and the message says so.
  auto r = cli("tjoint " + p("scan.pcd") + " --slice-step-mm 1e-400 --json " + p("tj.json"));
  expectBadInput(r, "tjoint: --slice-step-mm = 0 is out of range", p("tj.json"));
  EXPECT_EQ(r.err.find("not a number"), std::string::npos) << r.err;
  // Where 0 is in range, the command runs with it.
  const auto sim = json(
      cli(std::string(kSmallTjoint) + " --noise-mm 1e-400 -o " + p("z.pcd") + " --truth " + p("z.json") + " --json -"));
  EXPECT_EQ(sim["params"]["noise_mm"].get<double>(), 0.0);
}

// Issue 20 §5: a message about an option's value names the option as it is typed (--slice-step-mm, not
// slice_step_mm); a recipe's value is still named by its JSON key.
TEST_F(CliTest, MessagesNameOptionsAsTyped) {
  json(cli(std::string(kSmallTjoint) + " -o " + p("scan.pcd") + " --truth " + p("t.json")));
  auto r = cli("tjoint " + p("scan.pcd") + " --slice-step-mm 0 --json " + p("tj.json"));
  expectBadInput(r, "weldbench-cli tjoint: tjoint: --slice-step-mm = 0 is out of range [0.05, 1000] mm", p("tj.json"));
  EXPECT_EQ(r.err.find("slice_step_mm"), std::string::npos) << r.err;
  r = cli("simulate tjoint --angle-deg 200 -o " + p("s.pcd") + " --truth " + p("s.json"));
  expectBadInput(r, "--angle-deg = 200 is out of range [60, 120] deg", p("s.pcd"));
  EXPECT_EQ(r.err.find("angle_deg"), std::string::npos) << r.err;
  r = cli("simulate tjoint --light-offset-mm 3 -o " + p("s.pcd") + " --truth " + p("s.json"));
  expectBadInput(r, "--light-offset-mm applies to --frame and --stereo only", p("s.pcd"));
  r = cli("tjoint " + p("scan.pcd") + " --slice-step-mm 1.5mm --json " + p("tj.json"));
  expectBadInput(r, "--slice-step-mm '1.5mm' is not a number", p("tj.json"));
  // The simulator's own checks of its values together name the flags too.
  r = cli("simulate cones --block-height-mm 10 --cone-depth-mm 9.8 -o " + p("c.pcd") + " --truth " + p("c.json"));
  expectBadInput(r, "simulate cones: --cone-depth-mm = 9.8 must be at least 0.5 mm less than --block-height-mm = 10",
                 p("c.pcd"));
  r = cli("simulate mesh --gaps-mm 1,0x2 -o " + p("m.pcd") + " --truth " + p("m.json"));
  expectBadInput(r, "--gaps-mm '1,0x2' at character 3: expected a number, got '0x2'", p("m.pcd"));
  // The recipe path keeps the JSON keys, and a flag over a recipe is still named as a flag.
  write("r.json", R"({"version": 1, "stages": [{"type": "tjoint", "slice_step_mm": 0}]})");
  r = cli("tjoint " + p("scan.pcd") + " --recipe " + p("r.json") + " --json " + p("tj.json"));
  expectBadInput(r, p("r.json") + ": stage 'tjoint': key 'slice_step_mm' = 0 is out of range", p("tj.json"));
  write("ok.json", R"({"version": 1, "stages": [{"type": "tjoint", "slice_step_mm": 2}]})");
  r = cli("tjoint " + p("scan.pcd") + " --recipe " + p("ok.json") + " --slice-step-mm 0 --json " + p("tj.json"));
  expectBadInput(r, "tjoint: --slice-step-mm = 0 is out of range", p("tj.json"));
}

// Issue 20 §5: stderr is ours alone. PCL's RANSAC prints "[pcl::SampleConsensusModelPlane::isSampleGood] Sample
// points too similar or collinear!" for every sample that draws two copies of one point (12 lines on this
// cloud: five plane points, each 400 times, over 2000 points above the plane); on success nothing is printed.
TEST_F(CliTest, PclMethodsPrintNothingOnStderr) {
  {
    std::ofstream f(p("dup.xyz"));
    const int corners[5][2] = {{0, 0}, {40, 0}, {0, 40}, {40, 40}, {20, 10}};
    for (int i = 0; i < 2000; ++i) f << corners[i % 5][0] << " " << corners[i % 5][1] << " 0\n";
    for (int i = 0; i < 2000; ++i) f << (i * 13) % 50 << " " << (i * 29) % 50 << " " << 5 + (i * 37) % 45 << "\n";
  }
  write("pcl.json", R"({"version": 1, "stages": [{"type": "ransac_plane", "method": "pcl", "distance_mm": 0.5}]})");
  const auto r = cli("filter " + p("dup.xyz") + " --recipe " + p("pcl.json") + " -o " + p("plane.pcd") + " --json -");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_EQ(nlohmann::json::parse(r.out)["points_out"].get<std::size_t>(), 2000u);  // the plane's points
}

// Issue 20 §7: a cloud in metres, centimetres or inches is read with --unit, scaled to mm on reading, and the JSON
// says so; info then gives the mm cloud's extents.
TEST_F(CliTest, UnitScalesACloudToMillimetres) {
  const std::vector<std::pair<std::string, double>> units = {{"mm", 1.0}, {"m", 1000.0}, {"cm", 10.0}, {"in", 25.4}};
  for (const auto& [unit, mm] : units) {
    std::ofstream f(p(unit + ".xyz"));
    f.precision(17);
    for (int a = 0; a < 10; ++a)
      for (int b = 0; b < 6; ++b) f << 2.0 * a / mm << " " << 1.5 * b / mm << " " << 0.5 * (a + b) / mm << "\n";
  }
  const auto ref = json(cli("info " + p("mm.xyz") + " --json -"));
  EXPECT_EQ(ref["unit"], "mm");
  EXPECT_EQ(ref["unit_scale"], 1.0);
  const double kMax[3] = {18, 7.5, 7};
  for (int k = 0; k < 3; ++k) EXPECT_DOUBLE_EQ(ref["bounds_max"][k].get<double>(), kMax[k]);
  for (const auto& [unit, mm] : units) {
    const auto j = json(cli("info " + p(unit + ".xyz") + " --unit " + unit + " --json -"));
    EXPECT_EQ(j["unit"], unit);
    EXPECT_DOUBLE_EQ(j["unit_scale"].get<double>(), mm);
    EXPECT_EQ(j["unit_guess"], "mm") << unit;
    EXPECT_EQ(j["points"], ref["points"]);
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(j["bounds_min"][k].get<double>(), ref["bounds_min"][k].get<double>(), 1e-4) << unit;
      EXPECT_NEAR(j["bounds_max"][k].get<double>(), ref["bounds_max"][k].get<double>(), 1e-4) << unit;
    }
    EXPECT_NEAR(j["extent_mm"].get<double>(), ref["extent_mm"].get<double>(), 1e-4) << unit;
    EXPECT_NEAR(j["spacing_mm"].get<double>(), ref["spacing_mm"].get<double>(), 1e-4) << unit;
  }
  // Without --unit the metre cloud is read as it is, and the guess says metres.
  const auto raw = json(cli("info " + p("m.xyz") + " --json -"));
  EXPECT_EQ(raw["unit"], "mm");
  EXPECT_EQ(raw["unit_guess"], "m");
  EXPECT_NEAR(raw["extent_mm"].get<double>(), 0.018, 1e-9);
  // A recipe in mm runs on the scaled cloud: the same points kept from the metre file as from the mm file.
  write("z.json", R"({"version": 1, "stages": [{"type": "pass_through", "field": "z", "min": 3, "max": 100}]})");
  const auto fmm = json(cli("filter " + p("mm.xyz") + " --recipe " + p("z.json") + " -o " + p("a.pcd") + " --json -"));
  const auto fm =
      json(cli("filter " + p("m.xyz") + " --unit m --recipe " + p("z.json") + " -o " + p("b.pcd") + " --json -"));
  EXPECT_EQ(fm["points_out"], fmm["points_out"]);
  EXPECT_EQ(fm["unit"], "m");
  EXPECT_EQ(fm["unit_scale"], 1000.0);
  // Every command that reads a cloud offers it; another unit is refused with one line naming the option.
  for (const char* command : {"info", "filter", "tjoint", "mesh", "ucs"})
    EXPECT_NE(cli(std::string(command) + " --help").out.find("--unit <m|cm|mm|in>"), std::string::npos) << command;
  expectBadInput(cli("info " + p("m.xyz") + " --unit km --json " + p("k.json")),
                 "info: --unit 'km' is not a length unit (expected m, cm, mm or in)", p("k.json"));
  expectBadInput(cli("filter " + p("m.xyz") + " --unit feet --recipe " + p("z.json") + " -o " + p("c.pcd")),
                 "--unit 'feet'", p("c.pcd"));
}

TEST_F(CliTest, RecipeErrors) {
  json(cli(std::string(kSmallTjoint) + " -o " + p("scan.pcd") + " --truth " + p("t.json")));
  write("unknown.json", R"({"version": 1, "stages": [{"type": "smooth_everything"}]})");
  auto r = cli("filter " + p("scan.pcd") + " --recipe " + p("unknown.json") + " -o " + p("o.pcd"));
  expectBadInput(r, p("unknown.json"), p("o.pcd"));
  EXPECT_NE(r.err.find("unknown stage type 'smooth_everything'"), std::string::npos) << r.err;

  write("range.json", R"({"version": 1, "stages": [{"type": "voxel_grid", "leaf_mm": -1}]})");
  r = cli("filter " + p("scan.pcd") + " --recipe " + p("range.json") + " -o " + p("o.pcd"));
  expectBadInput(r, p("range.json"), p("o.pcd"));
  EXPECT_NE(r.err.find("'leaf_mm' = -1 is out of range"), std::string::npos) << r.err;

  write("empty.json", R"({"version": 1, "stages": [{"type": "pass_through", "field": "z", "min": 1e5, "max": 1e6}]})");
  r = cli("filter " + p("scan.pcd") + " --recipe " + p("empty.json") + " -o " + p("o.pcd"));
  expectBadInput(r, "left no points", p("o.pcd"));
}

// A PNG's size from its IHDR chunk (big-endian width and height at bytes 16-23).
std::pair<int, int> pngSize(const std::string& bytes) {
  if (bytes.size() < 24 || bytes.compare(1, 3, "PNG") != 0) return {0, 0};
  auto be = [&](std::size_t o) {
    return (static_cast<unsigned char>(bytes[o]) << 24) | (static_cast<unsigned char>(bytes[o + 1]) << 16) |
           (static_cast<unsigned char>(bytes[o + 2]) << 8) | static_cast<unsigned char>(bytes[o + 3]);
  };
  return {static_cast<int>(be(16)), static_cast<int>(be(20))};
}

TEST_F(CliTest, SimulatePipeFrame) {
  const auto j =
      json(cli("simulate pipe --seed 3 --spacing-mm 0.5 --axis-angle-deg 70 --offset-mm 5 --exposure 1.5 "
               "--frame " +
               p("pipe") + " --json -"));
  for (const char* f : {"pipe.png", "pipe.pcd", "pipe.yaml", "pipe_labels.png", "pipe_truth.json"})
    EXPECT_TRUE(fs::exists(p(f))) << f;
  // The camera as the scan's: 2 (R + r) + 60 = 220 mm at 0.5 mm a pixel.
  const int W = 440, H = 440;
  EXPECT_EQ(j["image_size"], nlohmann::json::array({W, H}));
  EXPECT_EQ(pngSize(slurp(p("pipe.png"))), std::make_pair(W, H));
  EXPECT_EQ(pngSize(slurp(p("pipe_labels.png"))), std::make_pair(W, H));
  const std::string pcd = slurp(p("pipe.pcd"));
  EXPECT_NE(pcd.find("WIDTH 440\n"), std::string::npos);
  EXPECT_NE(pcd.find("HEIGHT 440\n"), std::string::npos);
  const std::string yaml = slurp(p("pipe.yaml"));
  for (const char* k : {"camera_matrix", "distortion_coefficients", "image_width: 440", "image_height: 440"})
    EXPECT_NE(yaml.find(k), std::string::npos) << k;
  const auto truth = nlohmann::json::parse(slurp(p("pipe_truth.json")));
  EXPECT_EQ(truth["kind"], "oblique_offset");
  EXPECT_EQ(truth["image"], "pipe.png");
  EXPECT_DOUBLE_EQ(truth["render"]["exposure"].get<double>(), 1.5);
  EXPECT_DOUBLE_EQ(truth["camera_matrix"][0][0].get<double>(), 400 / 0.5);  // distance / spacing
  ASSERT_EQ(truth["seams"].size(), 1u);
  EXPECT_EQ(truth["seams"][0]["points"].size(), truth["seams"][0]["pixels"].size());
  // info reads the organised cloud: the frame's points, the unseen pixels dropped as NaN.
  const auto info = json(cli("info " + p("pipe.pcd") + " --json -"));
  EXPECT_EQ(info["points"], truth["points"]);
  EXPECT_EQ(info["dropped"].get<int>() + info["points"].get<int>(), W * H);
  // The same seed gives the same bytes.
  json(cli("simulate pipe --seed 3 --spacing-mm 0.5 --axis-angle-deg 70 --offset-mm 5 --exposure 1.5 --frame " +
           p("again")));
  EXPECT_EQ(slurp(p("again.png")), slurp(p("pipe.png")));
  EXPECT_EQ(slurp(p("again.pcd")), slurp(p("pipe.pcd")));
}

TEST_F(CliTest, SimulateNarrowSeamStereo) {
  fs::create_directories(dir_ / "pair");
  const auto j = json(cli("simulate narrow-seam --path s_curve --seed 2 --spacing-mm 0.3 --baseline-mm 60 --stereo " +
                          p("pair") + "/ --json -"));
  for (const char* f : {"left.png", "right.png", "stereo.yaml", "left_labels.png", "right_labels.png", "truth.json"})
    EXPECT_TRUE(fs::exists(dir_ / "pair" / f)) << f;
  const auto size = pngSize(slurp(dir_ / "pair" / "left.png"));
  EXPECT_EQ(size, pngSize(slurp(dir_ / "pair" / "right.png")));
  EXPECT_EQ(nlohmann::json::array({size.first, size.second}), j["image_size"]);
  const std::string yaml = slurp(dir_ / "pair" / "stereo.yaml");
  for (const char* k : {"K1:", "D1:", "K2:", "D2:", "R:", "T:"}) EXPECT_NE(yaml.find(k), std::string::npos) << k;
  const auto truth = nlohmann::json::parse(slurp(dir_ / "pair" / "truth.json"));
  EXPECT_EQ(truth["path"], "s_curve");
  EXPECT_DOUBLE_EQ(truth["baseline_mm"].get<double>(), 60);
  // |T| is the baseline (the right camera's centre is -R^T T, and R is a rotation).
  double t2 = 0;
  for (int i = 0; i < 3; ++i) t2 += std::pow(truth["T"][i].get<double>(), 2);
  EXPECT_NEAR(std::sqrt(t2), 60, 1e-9);
  const auto& seam = truth["seams"][0];
  EXPECT_EQ(seam["pixels_left"].size(), seam["points"].size());
  EXPECT_EQ(seam["pixels_right"].size(), seam["points"].size());
}

TEST_F(CliTest, SimulateFrameBadInputWritesNothing) {
  expectBadInput(cli("simulate pipe --spacing-mm 2 --frame " + p("missing/pipe")), "does not exist", "");
  EXPECT_FALSE(fs::exists(p("missing")));
  expectBadInput(cli("simulate pipe --spacing-mm 2 --exposure -1 --frame " + p("pipe")), "exposure", p("pipe.png"));
  expectBadInput(cli("simulate pipe --spacing-mm 2 --kind oblique --frame " + p("pipe")), "kind", p("pipe.png"));
  expectBadInput(cli("simulate pipe --spacing-mm 2 --exposure 2 -o " + p("s.pcd") + " --truth " + p("t.json")),
                 "--exposure", p("s.pcd"));
  expectBadInput(cli("simulate pipe --spacing-mm 2 --frame " + p("a") + " --stereo " + p("b")), "one of", p("a.png"));
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()), 2);  // stdout.txt, stderr.txt
}

TEST_F(CliTest, SeamFromAFrame) {
  json(cli("simulate pipe --seed 1 --frame " + p("pipe")));
  const auto truth = nlohmann::json::parse(slurp(p("pipe_truth.json")));
  // The ROI round the visible seam's true pixels, as an operator would draw it.
  const auto& seam = truth["seams"][0];
  double x0 = 1e9, y0 = 1e9, x1 = -1, y1 = -1;
  for (std::size_t i = 0; i < seam["pixels"].size(); ++i) {
    if (!seam["visible"][i].get<int>()) continue;
    x0 = std::min(x0, seam["pixels"][i][0].get<double>()), x1 = std::max(x1, seam["pixels"][i][0].get<double>());
    y0 = std::min(y0, seam["pixels"][i][1].get<double>()), y1 = std::max(y1, seam["pixels"][i][1].get<double>());
  }
  const std::string roi = std::to_string(int(x0) - 25) + "," + std::to_string(int(y0) - 25) + "," +
                          std::to_string(int(x1 - x0) + 50) + "," + std::to_string(int(y1 - y0) + 50);
  const std::string frame =
      " --image " + p("pipe.png") + " --cloud " + p("pipe.pcd") + " --intrinsics " + p("pipe.yaml");
  const auto j = json(cli("seam" + frame + " --roi " + roi + " -o " + p("seam.csv") + " --json -"));
  for (const char* k : {"points", "chains", "curve", "fit_rms_mm", "length_mm", "timing_ms"})
    EXPECT_TRUE(j.contains(k)) << k;
  ASSERT_FALSE(j["chains"].empty());
  EXPECT_EQ(j["chains"][0]["pixels"].size(), j["chains"][0]["length_px"].get<std::size_t>());
  EXPECT_EQ(j["curve"]["degree"], 3);
  EXPECT_EQ(j["curve"]["control_points"].size(), 10u);  // seed 001
  // CSV x,y,z in order along the seam, 1 mm apart (the default spacing), each on the true curve.
  std::istringstream csv(slurp(p("seam.csv")));
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line, "x,y,z");
  std::vector<std::array<double, 3>> pts;
  while (std::getline(csv, line)) {
    std::array<double, 3> q{};
    ASSERT_EQ(std::sscanf(line.c_str(), "%lf,%lf,%lf", &q[0], &q[1], &q[2]), 3) << line;
    pts.push_back(q);
  }
  EXPECT_EQ(pts.size(), j["points"].get<std::size_t>());
  for (std::size_t i = 1; i < pts.size(); ++i) {
    const double d = std::hypot(pts[i][0] - pts[i - 1][0], pts[i][1] - pts[i - 1][1], pts[i][2] - pts[i - 1][2]);
    EXPECT_NEAR(d, 1.0, 0.05) << i;
  }
  for (const auto& q : pts) {
    double best = 1e9;
    for (const auto& c : seam["points"])
      best =
          std::min(best, std::hypot(q[0] - c[0].get<double>(), q[1] - c[1].get<double>(), q[2] - c[2].get<double>()));
    EXPECT_LT(best, 0.5);  // the true curve's points are 0.05 mm apart; the accuracy itself is test_seam's
  }

  // Bad inputs: exit 2, one line, no output.
  expectBadInput(cli("seam" + frame + " --roi 1400,1400,200,200 -o " + p("a.csv")), "not inside", p("a.csv"));
  expectBadInput(cli("seam" + frame + " --roi 0,0,40,40 -o " + p("a.csv")), "region of interest", p("a.csv"));
  expectBadInput(cli("seam" + frame + " --roi 1,2,3 -o " + p("a.csv")), "--roi", p("a.csv"));
  expectBadInput(cli("seam --image " + p("none.png") + " --cloud " + p("pipe.pcd") + " --intrinsics " + p("pipe.yaml") +
                     " -o " + p("a.csv")),
                 "none.png", p("a.csv"));
  expectBadInput(cli("seam" + frame), "-o", "");
  expectBadInput(cli("seam" + frame + " --method paper002 -o " + p("a.csv")), "method", p("a.csv"));
}

TEST_F(CliTest, BadOptions) {
  expectBadInput(cli("simulate tjoint --seed x -o " + p("s.pcd") + " --truth " + p("t.json")), "--seed", p("s.pcd"));
  expectBadInput(cli("simulate tjoint --no-such-option 1 -o " + p("s.pcd") + " --truth " + p("t.json")),
                 "unknown option --no-such-option", p("s.pcd"));
  expectBadInput(cli("simulate teapot -o " + p("s.pcd") + " --truth " + p("t.json")), "teapot", p("s.pcd"));
  EXPECT_EQ(cli("frobnicate").code, 2);
}

TEST_F(CliTest, HelpListsDeclaredParameters) {
  auto r = cli("filter --help");
  EXPECT_EQ(r.code, 0);
  for (const char* k :
       {"pass_through", "\"leaf_mm\": <number>", "voxel_grid", "(0,", "mm", "ransac_plane", "\"distance_mm\": <number>",
        "statistical_outlier", "\"std_mul\"", "radius_outlier", "euclidean_clusters", "crop_box"})
    EXPECT_NE(r.out.find(k), std::string::npos) << k;
  // The recipe's keys are not offered as flags that filter would refuse.
  for (const char* flag : {"--leaf-mm", "--distance-mm", "--std-mul"}) {
    EXPECT_EQ(r.out.find(flag), std::string::npos) << flag;
    EXPECT_EQ(cli(std::string("filter a.pcd --recipe r.json -o b.pcd ") + flag + " 1").code, 2) << flag;
  }
  r = cli("simulate --help");
  EXPECT_EQ(r.code, 0);
  for (const char* k : {"tjoint", "mesh", "cones", "saddle", "vgroove", "pipe", "narrow-seam", "--noise-mm", "--seed",
                        "--frame", "--stereo", "--exposure", "--baseline-mm"})
    EXPECT_NE(r.out.find(k), std::string::npos) << k;
  EXPECT_EQ(cli("info --help").code, 0);
}

// DESIGN §2: the CLI must not link VTK or Qt Widgets.
TEST_F(CliTest, LinksNoVtkOrQtWidgets) {
  const std::string cmd = std::string("ldd ") + WB_CLI + " > " + p("ldd.txt");
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  const std::string libs = slurp(p("ldd.txt"));
  EXPECT_EQ(libs.find("libvtk"), std::string::npos) << libs;
  EXPECT_EQ(libs.find("libQt5Widgets"), std::string::npos) << libs;
  EXPECT_NE(libs.find("libpcl_common"), std::string::npos) << libs;
}

}  // namespace
