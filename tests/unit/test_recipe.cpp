#include <gtest/gtest.h>

#include "algorithms/core/error.h"
#include "algorithms/recipe/builtin_stages.h"
#include "algorithms/recipe/recipe.h"

namespace {
std::string errorOf(const std::string& text) {
  try {
    wb::parseRecipe(text, "r.json", wb::builtinStages());
  } catch (const wb::InputError& e) {
    return e.what();
  }
  return "";
}
std::shared_ptr<wb::Cloud> line(int n) {
  auto c = std::make_shared<wb::Cloud>();
  for (int i = 0; i < n; ++i) c->points->push_back(pcl::PointXYZ(float(i), 0, float(i % 10)));
  return c;
}
}  // namespace

TEST(Recipe, ParsesAndFillsDefaults) {
  auto r = wb::parseRecipe(R"({"version":1,"stages":[{"type":"pass_through","field":"x","min":2,"max":5}]})", "r.json",
                           wb::builtinStages());
  ASSERT_EQ(r.stages.size(), 1u);
  EXPECT_EQ(r.stages[0].params["negative"], false);
  // Round trip through JSON gives the same recipe.
  auto again = wb::parseRecipe(wb::recipeToJson(r).dump(), "r2.json", wb::builtinStages());
  EXPECT_EQ(wb::recipeToJson(again), wb::recipeToJson(r));
}

TEST(Recipe, BadRecipesNameTheProblem) {
  EXPECT_NE(errorOf("{").find("r.json: not valid JSON"), std::string::npos);
  EXPECT_NE(errorOf(R"({"version":2,"stages":[]})").find("unsupported recipe version 2"), std::string::npos);
  EXPECT_NE(errorOf(R"({"version":1})").find("missing \"stages\""), std::string::npos);
  const auto unknown = errorOf(R"({"version":1,"stages":[{"type":"smooth"}]})");
  EXPECT_NE(unknown.find("r.json: stage 1: unknown stage type 'smooth'"), std::string::npos);
  EXPECT_NE(unknown.find("pass_through"), std::string::npos);
  EXPECT_NE(errorOf(R"({"version":1,"stages":[{"type":"pass_through","min":"a"}]})").find("key 'min'"),
            std::string::npos);
  // Issue 20 §3: 1,001 stages (a 2 M stage file ran 16 minutes to an abort at 2.7 GB) and a file beyond 16 MiB
  // are refused before any stage is read; 1,000 stages are a recipe.
  auto stages = [](std::size_t n) {
    std::string t = R"({"version":1,"stages":[)";
    for (std::size_t i = 0; i < n; ++i) t += std::string(i ? "," : "") + R"({"type":"voxel_grid"})";
    return t + "]}";
  };
  EXPECT_NE(errorOf(stages(1001)).find("r.json: has 1001 stages; a recipe holds at most 1000"), std::string::npos);
  EXPECT_EQ(wb::parseRecipe(stages(1000), "r.json", wb::builtinStages()).stages.size(), 1000u);
  EXPECT_NE(errorOf(std::string(17u << 20, ' ')).find("r.json: is 17 MiB; a recipe is at most 16 MiB"),
            std::string::npos);
}

TEST(Recipe, RunNarrowsByMasks) {
  // x in [0, 99], z = x mod 10. Keep x in [10, 59] (50 points), then z outside [0, 4] (25 points).
  auto r = wb::parseRecipe(R"({"version":1,"stages":[
      {"type":"pass_through","field":"x","min":10,"max":59},
      {"type":"pass_through","field":"z","min":0,"max":4,"negative":true}]})",
                           "r.json", wb::builtinStages());
  auto run = wb::runRecipe(r, line(100), wb::builtinStages());
  ASSERT_EQ(run.stages.size(), 2u);
  EXPECT_EQ(run.stages[0].points_in, 100u);
  EXPECT_EQ(run.stages[0].points_out, 50u);
  EXPECT_EQ(run.stages[1].points_out, 25u);
  ASSERT_EQ(run.cloud->size(), 25u);
  for (const auto& p : *run.cloud->points) {
    EXPECT_GE(p.z, 5.0f);
    EXPECT_GE(p.x, 10.0f);
    EXPECT_LE(p.x, 59.0f);
  }
}

// What the stages found goes into the result (issue 20 §7): clusters as
// labels 1..n in the order of the stage's JSON list, a plane's signed
// distance; a label field of the input survives mask stages.
TEST(Recipe, ResultCarriesLabelsAndDistances) {
  // Two blobs of 50 points 100 mm apart (x = 0..4.9 and 100..104.9), on z = 0.01 * i.
  auto c = std::make_shared<wb::Cloud>();
  for (int i = 0; i < 100; ++i)
    c->points->push_back(pcl::PointXYZ(float((i < 50 ? 0 : 100) + 0.1 * (i % 50)), 0, float(0.001 * (i % 7))));
  c->label.assign(100, 9u);
  auto clusters = wb::parseRecipe(R"({"version":1,"stages":[
      {"type":"euclidean_clusters","tolerance_mm":1,"min_size":10,"max_size":1000}]})",
                                  "r.json", wb::builtinStages());
  auto run = wb::runRecipe(clusters, c, wb::builtinStages());
  ASSERT_EQ(run.cloud->size(), 100u);
  ASSERT_EQ(run.cloud->label.size(), 100u);
  const auto& list = run.stages[0].model["clusters"];
  ASSERT_EQ(list.size(), 2u);
  for (std::size_t i = 0; i < 100; ++i) {
    const std::uint32_t l = run.cloud->label[i];
    ASSERT_TRUE(l == 1u || l == 2u) << l;
    // The cluster it names holds it: its centroid is on the point's side.
    const double cx = list[l - 1]["centroid"][0].get<double>();
    EXPECT_EQ((*run.cloud->points)[i].x > 50, cx > 50) << i;
  }
  // A mask stage alone keeps the input's labels.
  auto mask = wb::parseRecipe(R"({"version":1,"stages":[{"type":"pass_through","field":"x","min":50,"max":200}]})",
                              "r.json", wb::builtinStages());
  run = wb::runRecipe(mask, c, wb::builtinStages());
  ASSERT_EQ(run.cloud->size(), 50u);
  EXPECT_EQ(run.cloud->label, std::vector<std::uint32_t>(50, 9u));
  // A plane z = 0 of 100 points and 5 points 0.004 mm above it, kept as the outliers of a 0.002 mm band:
  // each one's distance to the plane is 0.004 mm.
  auto flat = std::make_shared<wb::Cloud>();
  for (int i = 0; i < 100; ++i) flat->points->push_back(pcl::PointXYZ(float(i % 10), float(i / 10), 0));
  for (int i = 0; i < 5; ++i) flat->points->push_back(pcl::PointXYZ(float(2 * i) + 0.5f, 4.5f, 0.004f));
  auto plane =
      wb::parseRecipe(R"({"version":1,"stages":[{"type":"ransac_plane","distance_mm":0.002,"keep":"outliers"}]})",
                      "r.json", wb::builtinStages());
  run = wb::runRecipe(plane, flat, wb::builtinStages());
  ASSERT_EQ(run.cloud->size(), 5u);
  ASSERT_EQ(run.cloud->distance.size(), 5u);
  for (float d : run.cloud->distance) EXPECT_NEAR(std::abs(d), 0.004, 1e-5);
}

TEST(Recipe, MissingFieldIsInputError) {
  auto r = wb::parseRecipe(R"({"version":1,"stages":[{"type":"pass_through","field":"intensity"}]})", "r.json",
                           wb::builtinStages());
  auto c = line(3);
  c->source = "scan.pcd";
  try {
    wb::runRecipe(r, c, wb::builtinStages());
    FAIL() << "expected InputError";
  } catch (const wb::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("scan.pcd: pass_through: the cloud has no field 'intensity'"),
              std::string::npos);
  }
}

// Every shipped preset parses against the declarations (a renamed key would break it).
TEST(Recipe, PresetsParse) {
  const std::string dir = std::string(WB_SOURCE_DIR) + "/resources/presets/";
  for (const char* name : {"seed000_steel_mesh.json", "seed002_tjoint.json", "seed003_cone_blocks.json",
                           "seed004_narrow_weld.json", "tjoint_crop.json"}) {
    SCOPED_TRACE(name);
    EXPECT_NO_THROW(wb::loadRecipe(dir + name, wb::builtinStages()));
  }
}

// The paper presets carry the papers' numbers (seed 002 §2, seed 000 §3).
TEST(Recipe, PaperPresetsHoldThePapersValues) {
  const std::string dir = std::string(WB_SOURCE_DIR) + "/resources/presets/";
  const auto t = wb::loadRecipe(dir + "seed002_tjoint.json", wb::builtinStages());
  ASSERT_EQ(t.stages.size(), 5u);
  EXPECT_EQ(t.stages[0].params["field"], "x");
  EXPECT_EQ(t.stages[0].params["min"], -90.0);
  EXPECT_EQ(t.stages[0].params["max"], 90.0);
  EXPECT_EQ(t.stages[1].params["min"], -5.0);
  EXPECT_EQ(t.stages[1].params["max"], 15.0);
  EXPECT_EQ(t.stages[2].params["max"], 33.0);
  EXPECT_EQ(t.stages[3].params["leaf_mm"], 1.0);
  EXPECT_EQ(t.stages[4].params["neighbours"], 30);
  EXPECT_EQ(t.stages[4].params["smoothness_deg"], 3.0);
  const auto m = wb::loadRecipe(dir + "seed000_steel_mesh.json", wb::builtinStages());
  ASSERT_EQ(m.stages.size(), 3u);
  EXPECT_EQ(m.stages[0].params["min"], -10.0);
  EXPECT_EQ(m.stages[0].params["max"], 140.0);
  EXPECT_EQ(m.stages[1].params["distance_mm"], 6.0);
  EXPECT_EQ(m.stages[1].params["keep"], "outliers");
  EXPECT_EQ(m.stages[2].params["radius_mm"], 2.5);
  EXPECT_EQ(m.stages[2].params["min_neighbors"], 12);
}

TEST(Recipe, OverflowingNumberIsInputError) {
  EXPECT_NE(errorOf(R"({"version":1,"stages":[{"type":"voxel_grid","leaf_mm":1e999}]})").find("r.json: not valid JSON"),
            std::string::npos);
}
