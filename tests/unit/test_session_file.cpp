// The session file without Qt (algorithms/recipe/session.h): the JSON round
// trip, the scan found beside the session or at its absolute path, the
// refusals, re-running the layers (shared steps once), and the "left no
// points" rule the CLI and the GUI share.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "algorithms/core/error.h"
#include "algorithms/recipe/builtin_stages.h"
#include "algorithms/recipe/session.h"

namespace {

namespace fs = std::filesystem;

// A fresh folder under the system's temporary one.
fs::path freshDir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("wb_session_file_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

void touch(const fs::path& path) { std::ofstream(path) << "# a scan; only its existence matters here\n"; }

wb::RecipeStep passThroughX(double lo, double hi) {
  const auto recipe = wb::parseRecipe(R"({"version":1,"stages":[{"type":"pass_through","field":"x","min":)" +
                                          std::to_string(lo) + R"(,"max":)" + std::to_string(hi) + "}]}",
                                      "step.json", wb::builtinStages());
  return recipe.stages.at(0);
}

// Points at x = 0, 1, ..., n - 1.
std::shared_ptr<wb::Cloud> line(int n) {
  auto c = std::make_shared<wb::Cloud>();
  for (int i = 0; i < n; ++i) c->points->push_back(pcl::PointXYZ(float(i), 0, 0));
  return c;
}

std::string errorOf(const std::string& text, const std::string& sessionPath) {
  try {
    wb::parseSession(text, sessionPath);
  } catch (const wb::InputError& e) {
    return e.what();
  }
  return "";
}

wb::SessionData twoLayers(const fs::path& scan) {
  wb::SessionData s;
  s.scanPath = scan.string();
  s.scanScale = 1000;
  wb::SessionLayer base;
  base.name = "Scan";
  wb::SessionLayer cut;
  cut.name = "Cut";
  cut.recipe = {passThroughX(2.5, 7.5)};
  cut.visible = false;
  cut.colouring = wb::LayerColouring::Single;
  cut.colour = "#ff8000";
  cut.pointSize = 4;
  s.layers = {base, cut};
  s.shownLayer = 1;
  s.hasCamera = true;
  s.camera.position[0] = 10;
  s.camera.viewAngleDeg = 20;
  s.camera.parallel = true;
  s.camera.parallelScale = 5;
  s.savedAt = "2026-12-24T12:00:00";
  return s;
}

}  // namespace

TEST(SessionFile, RoundTripKeepsEveryField) {
  const fs::path dir = freshDir("round_trip");
  touch(dir / "scan.pcd");
  const std::string sessionPath = (dir / "a.wbsession.json").string();
  const wb::SessionData s = twoLayers(dir / "scan.pcd");
  const nlohmann::json j = wb::sessionToJson(s, sessionPath);
  EXPECT_EQ(j["scan"], "scan.pcd");  // beside the session
  EXPECT_EQ(j["scan_absolute"], (dir / "scan.pcd").string());
  const wb::SessionData back = wb::parseSession(j.dump(2), sessionPath);
  EXPECT_EQ(back.scanPath, (dir / "scan.pcd").string());
  EXPECT_EQ(back.scanScale, 1000);
  ASSERT_EQ(back.layers.size(), 2u);
  EXPECT_EQ(back.layers[0].name, "Scan");
  EXPECT_TRUE(back.layers[0].recipe.empty());
  EXPECT_EQ(back.layers[1].name, "Cut");
  ASSERT_EQ(back.layers[1].recipe.size(), 1u);
  EXPECT_EQ(back.layers[1].recipe[0].type, "pass_through");
  EXPECT_EQ(back.layers[1].recipe[0].params, s.layers[1].recipe[0].params);
  EXPECT_FALSE(back.layers[1].visible);
  EXPECT_EQ(back.layers[1].colouring, wb::LayerColouring::Single);
  EXPECT_EQ(back.layers[1].colour, "#ff8000");
  EXPECT_EQ(back.layers[1].pointSize, 4.0f);
  EXPECT_EQ(back.shownLayer, 1);
  ASSERT_TRUE(back.hasCamera);
  EXPECT_EQ(back.camera.position[0], 10);
  EXPECT_EQ(back.camera.viewAngleDeg, 20);
  EXPECT_TRUE(back.camera.parallel);
  EXPECT_EQ(back.camera.parallelScale, 5);
  EXPECT_EQ(back.savedAt, "2026-12-24T12:00:00");
}

TEST(SessionFile, ScanBesideTheSessionFirstThenTheAbsolutePath) {
  const fs::path moved = freshDir("moved");
  const fs::path elsewhere = freshDir("elsewhere");
  touch(moved / "scan.pcd");
  touch(elsewhere / "scan.pcd");
  // The folder moved: the relative path wins over the old absolute one.
  const std::string text = R"({"weldbench_session":1,"scan":"scan.pcd","scan_absolute":")" +
                           (elsewhere / "scan.pcd").string() +
                           R"(","layers":[{"name":"Scan","recipe":{"version":1,"stages":[]}}]})";
  EXPECT_EQ(wb::parseSession(text, (moved / "s.json").string()).scanPath, (moved / "scan.pcd").string());
  // Nothing beside it: the absolute path.
  const fs::path empty = freshDir("empty");
  EXPECT_EQ(wb::parseSession(text, (empty / "s.json").string()).scanPath, (elsewhere / "scan.pcd").string());
  // A scan up one folder is written as such.
  fs::create_directories(moved / "sessions");
  wb::SessionData s = twoLayers(moved / "scan.pcd");
  EXPECT_EQ(wb::sessionToJson(s, (moved / "sessions" / "s.json").string())["scan"], "../scan.pcd");
}

TEST(SessionFile, RefusalsNameTheFileAndTheProblem) {
  const fs::path dir = freshDir("refusals");
  touch(dir / "scan.pcd");
  const std::string path = (dir / "s.json").string();
  const std::string scanLayer = R"({"name":"Scan","recipe":{"version":1,"stages":[]}})";
  const std::string cutLayer =
      R"({"name":"Cut","recipe":{"version":1,"stages":[{"type":"pass_through","field":"x","min":0,"max":1}]}})";
  auto session = [&](const std::string& layers, const std::string& extra = "") {
    return R"({"weldbench_session":1,"scan":"scan.pcd","layers":[)" + layers + "]" + extra + "}";
  };
  EXPECT_EQ(errorOf("{}", path), path + ": not a WeldBench session (no \"weldbench_session\" key)");
  EXPECT_EQ(errorOf(R"({"weldbench_session":2})", path), path + ": unsupported session version 2 (expected 1)");
  EXPECT_EQ(errorOf(R"({"weldbench_session":1,"scan":"gone.pcd","layers":[]})", path),
            path + ": the scan " + (dir / "gone.pcd").string() + " does not exist");
  EXPECT_EQ(errorOf(session(cutLayer), path), path + ": layer 1: must be the scan itself (a recipe with no stages)");
  EXPECT_EQ(errorOf(session(scanLayer + "," + scanLayer), path),
            path + ": layer 2: has an empty recipe (only the first layer is the scan)");
  EXPECT_EQ(errorOf(session(R"({"name":"Scan","recipe":{"version":1,"stages":[]},"colour":"red"})"), path),
            path + ": layer 1: \"colour\" must be a colour such as \"#e0e0e0\"");
  EXPECT_EQ(errorOf(session(R"({"name":"Scan","recipe":{"version":1,"stages":[]},"colouring":"rainbow"})"), path),
            path + ": layer 1: \"colouring\" must be one of preview, height, single");
  EXPECT_EQ(errorOf(session(scanLayer + "," + cutLayer, R"(,"shown_layer":2)"), path),
            path + ": \"shown_layer\" must be a layer index in [0, 1]");
  EXPECT_EQ(
      errorOf(session(scanLayer, R"(,"camera":{"position":[1,2,3],"focal_point":[1,2,3],"view_up":[0,0,1]})"), path),
      path + ": camera: the position equals the focal point");
  // A recipe's own error names the layer.
  EXPECT_NE(errorOf(session(scanLayer + R"(,{"name":"X","recipe":{"version":1,"stages":[{"type":"smooth"}]}})"), path)
                .find(path + ": layer 2: stage 1: unknown stage type 'smooth'"),
            std::string::npos);
  // Short colours are read as the long ones.
  const auto s =
      wb::parseSession(session(R"({"name":"Scan","recipe":{"version":1,"stages":[]},"colour":"#AbC"})"), path);
  EXPECT_EQ(s.layers[0].colour, "#aabbcc");
}

TEST(SessionFile, RunRecipeStepsMakesOneCloudPerStep) {
  // x = 0..9; x in [2.5, 7.5] keeps 3..7 (5 points), then x in [4.5, 100] keeps 5, 6, 7.
  const auto clouds = wb::runRecipeSteps(line(10), {passThroughX(2.5, 7.5), passThroughX(4.5, 100)}, "r.json");
  ASSERT_EQ(clouds.size(), 2u);
  EXPECT_EQ(clouds[0]->size(), 5u);
  EXPECT_EQ(clouds[1]->size(), 3u);
  EXPECT_EQ((*clouds[1]->points)[0].x, 5.0f);
}

TEST(SessionFile, AStepThatLeavesNoPointIsRefused) {
  try {
    wb::runRecipeSteps(line(10), {passThroughX(2.5, 7.5), passThroughX(50, 60)}, "r.json");
    FAIL() << "no error";
  } catch (const wb::InputError& e) {
    EXPECT_STREQ(e.what(), "r.json: stage 2 (pass_through) left no points; nothing changed");
  }
}

TEST(SessionFile, RequirePointsLeftIsTheCliRuleToo) {
  wb::StageRun run;
  run.type = "voxel_grid";
  run.points_in = 10;
  run.points_out = 1;
  EXPECT_NO_THROW(wb::requirePointsLeft(run, 3, "r.json", "; nothing written"));
  run.points_out = 0;
  try {
    wb::requirePointsLeft(run, 3, "r.json", "; nothing written");
    FAIL() << "no error";
  } catch (const wb::InputError& e) {
    EXPECT_STREQ(e.what(), "r.json: stage 3 (voxel_grid) left no points; nothing written");
  }
}

TEST(SessionFile, RerunningTheLayersRunsSharedStepsOnce) {
  wb::SessionData s;
  s.layers.resize(4);
  s.layers[1].recipe = {passThroughX(2.5, 7.5)};
  s.layers[2].recipe = {passThroughX(2.5, 7.5), passThroughX(4.5, 100)};
  s.layers[3].recipe = {passThroughX(2.5, 7.5)};  // the same recipe as layer 2 (index 1)
  const auto scan = line(10);
  const auto clouds = wb::rerunSessionLayers(scan, s, "s.json");
  ASSERT_EQ(clouds.size(), 4u);
  EXPECT_EQ(clouds[0], scan);
  EXPECT_EQ(clouds[1]->size(), 5u);
  EXPECT_EQ(clouds[2]->size(), 3u);
  // Nothing left to run for layer 4: it is layer 2's cloud, not a second run.
  EXPECT_EQ(clouds[3], clouds[1]);
  // An error names the session and the layer.
  s.layers[2].recipe = {passThroughX(2.5, 7.5), passThroughX(50, 60)};
  try {
    wb::rerunSessionLayers(scan, s, "s.json");
    FAIL() << "no error";
  } catch (const wb::InputError& e) {
    EXPECT_STREQ(e.what(), "s.json: layer 3: stage 1 (pass_through) left no points; nothing changed");
  }
}
