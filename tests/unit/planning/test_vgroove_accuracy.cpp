// The V-groove planner against the simulator's truth: curved grooves whose
// root gap widens (1 -> 3 mm) and depth falls (10 -> 8 mm), 45 and 60 deg,
// with and without a root gap, noise 0.03 and 0.1 mm, in the camera frame.
// Bounds of issue 17 (2x better than seed 003 Fig. 19 and §3.1): feature
// points MAE <= 0.1 mm (vertices), <= 0.12 mm (bottom); bead centres within
// 0.25 mm RMS of the true layout; every section's area within 2 %. Prints the
// table in algorithms/planning/README.md, paper003 beside the default.
// Label "accuracy": run in the release build.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>

#include "tests/unit/planning/vgroove_test_util.h"

namespace {

const int kSeed = std::getenv("WB_VGROOVE_SEED") ? std::atoi(std::getenv("WB_VGROOVE_SEED")) : 7;

struct Case {
  double opening_deg, gap0, gap1, noise;
};

class VGrooveAccuracy : public ::testing::TestWithParam<Case> {};

TEST_P(VGrooveAccuracy, WithinTheBounds) {
  const Case c = GetParam();
  wbtest::GrooveCase g;
  g.opening_deg = c.opening_deg;
  g.gap0_mm = c.gap0;
  g.gap1_mm = c.gap1;
  g.noise_mm = c.noise;
  g.seed = kSeed;
  const auto sc = wbtest::simulateGroove(g);
  wb::Progress progress;
  const nlohmann::json params = {{"beads_per_layer", "1,2,3"}};
  for (const char* method : {"default", "paper003"}) {
    nlohmann::json p = params;
    p["method"] = method;
    wb::VGrooveResult r;
    try {
      r = wb::planVGroove(*sc.cloud, p, "groove.pcd", progress);
    } catch (const wb::InputError& e) {
      ASSERT_STRNE(method, "default") << e.what();
      std::printf("| %g | %g-%g | %.2f | %s | refused: %s |\n", c.opening_deg, c.gap0, c.gap1, c.noise, method,
                  e.what());
      continue;
    }
    const auto e = wbtest::grooveErrors(r, sc.truth);
    std::printf(
        "| %g | %g-%g | %.2f | %s | %zu (%zu filled) | %.4f (max %.4f) | %.4f (max %.4f) | %.4f | %.2f "
        "(max %.2f) |\n",
        c.opening_deg, c.gap0, c.gap1, c.noise, method, e.sections, r.rejected, e.vertex_mae_mm, e.vertex_max_mm,
        e.bottom_mae_mm, e.bottom_max_mm, e.bead_rms_mm, 100 * e.area_mean_rel, 100 * e.area_max_rel);
    if (std::string(method) != "default") continue;
    EXPECT_GE(e.sections, 30u);
    EXPECT_LE(e.vertex_mae_mm, 0.1);
    EXPECT_LE(e.bottom_mae_mm, 0.12);
    EXPECT_LE(e.bead_rms_mm, 0.25);
    EXPECT_LE(e.area_max_rel, 0.02);
  }
}

std::vector<Case> cases() {
  std::vector<Case> out;
  for (const double angle : {45.0, 60.0})
    for (const auto& gap : {std::pair<double, double>{0, 0}, {1, 3}})
      for (const double noise : {0.03, 0.1}) out.push_back({angle, gap.first, gap.second, noise});
  return out;
}

INSTANTIATE_TEST_SUITE_P(AnglesGapsNoise, VGrooveAccuracy, ::testing::ValuesIn(cases()));

// Seed 003 §3.2: 100 cutting planes and a 3-layer, 6-pass plan give "about 600"
// torch poses.
TEST(VGroovePoses, ThreeLayersSixPassesOnAHundredSections) {
  wbtest::GrooveCase g;
  g.length_mm = 212;  // about 100 sections 2 mm apart (the ends, seen thinly, are left out)
  g.camera_frame = false;
  g.spacing_mm = 0.2;
  g.seed = kSeed;
  const auto sc = wbtest::simulateGroove(g);
  wb::Progress progress;
  const auto r = wb::planVGroove(*sc.cloud, {{"beads_per_layer", "1,2,3"}}, "groove.pcd", progress);
  EXPECT_NEAR(double(r.sections.size()), 100, 5);
  std::size_t poses = 0;
  for (const auto& b : r.beads) poses += b.poses.size();
  EXPECT_EQ(r.beads.size(), 6u);
  EXPECT_EQ(poses, 6 * r.sections.size());
  EXPECT_NEAR(double(poses), 600, 30);
}

}  // namespace
