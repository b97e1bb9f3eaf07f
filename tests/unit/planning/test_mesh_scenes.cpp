// The mesh planner across varied scenes: one to three bars per layer,
// crossing angles 60-120 deg, bar diameters 8-20 mm, spacings, part and
// camera frames, 0.05-0.15 mm noise. Every crossing the camera sees must be
// found, with the gap within 0.1 mm and P within 0.3 mm of the truth.
// MeshPlannerScenes.DISABLED_Sweep runs 200 such scenes and prints a
// summary (--gtest_also_run_disabled_tests; a few minutes).
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>

#include "algorithms/core/error.h"
#include "mesh_test_util.h"

using namespace wbtest;
using nlohmann::json;

namespace {

json variedScene(int seed) {
  const double upper_d[] = {8, 10, 12, 16}, lower_d[] = {10, 12, 14, 20};
  return {{"seed", seed},
          {"random_pose", seed % 2 == 1},
          {"upper_diameter_mm", upper_d[seed % 4]},
          {"lower_diameter_mm", lower_d[(seed / 4) % 4]},
          {"crossing_angle_deg", 60 + (seed * 7) % 61},
          {"upper_bars", 1 + seed % 3},
          {"lower_bars", 1 + (seed / 3) % 3},
          {"upper_spacing_mm", 50 + seed % 30},
          {"lower_spacing_mm", 55 + seed % 20},
          {"spacing_mm", 0.3 + 0.05 * (seed % 4)},
          {"noise_mm", 0.05 + 0.05 * ((seed / 7) % 3)}};
}

// Crossings the camera sees: both bars show surface within 20 mm of the
// crossing (a bar may leave the rolled camera's view).
int visibleCrossings(const wb::SimulatedScan& s) {
  int n = 0;
  for (const auto& c : s.truth["crossings"]) {
    bool seen = true;
    for (const char* which : {"upper", "lower"}) {
      const auto& b = s.truth["bars"][c[which].get<int>()];
      const Eigen::Vector3d p = v3(b["point"]), d = v3(b["direction"]);
      const Eigen::Vector3d foot = v3(c[std::string(which) == "upper" ? "M" : "N"]);
      const double r = 0.5 * b["diameter_mm"].get<double>(), tf = (foot - p).dot(d);
      int count = 0;
      for (const auto& q : *s.cloud->points) {
        const Eigen::Vector3d w = q.getVector3fMap().cast<double>() - p;
        const double t = w.dot(d);
        count += std::abs((w - t * d).norm() - r) < 0.5 && std::abs(t - tf) < 20;
      }
      seen = seen && count > 150;
    }
    n += seen;
  }
  return n;
}

struct SceneScore {
  std::size_t found = 0;
  int visible = 0;
  double gap = 0, P = 0;
  bool process_right = true;
};

SceneScore score(int seed, const json& params) {
  const auto s = meshScene(variedScene(seed), "scene_" + std::to_string(seed) + ".pcd");
  SceneScore sc;
  sc.visible = visibleCrossings(s);
  const wb::MeshResult r = wb::planMesh(*s.cloud, params);
  sc.found = r.crossings.size();
  for (const auto& c : r.crossings) {
    const auto e = crossingErrors(r, c, s.truth);
    sc.gap = std::max(sc.gap, std::abs(e.gap));
    sc.P = std::max(sc.P, e.P);
    // A gap within 0.1 mm of the 2 mm limit may fall either side.
    if (std::abs(nearestTruthCrossing(s.truth, c.P)["gap_mm"].get<double>() - 2) > 0.1)
      sc.process_right = sc.process_right && e.process_right;
  }
  return sc;
}

}  // namespace

class MeshPlannerScenes : public ::testing::TestWithParam<int> {};

TEST_P(MeshPlannerScenes, EveryVisibleCrossing) {
  const int seed = GetParam();
  SCOPED_TRACE(variedScene(seed).dump());
  const SceneScore sc = score(seed, json::object());
  EXPECT_GE(int(sc.found), sc.visible);
  EXPECT_GT(sc.found, 0u);
  EXPECT_LT(sc.gap, 0.1);
  EXPECT_LT(sc.P, 0.3);
  EXPECT_TRUE(sc.process_right);
}

// Noise 0.05 and 0.1 mm; 1-3 bars per layer; part and camera frames.
INSTANTIATE_TEST_SUITE_P(Varied, MeshPlannerScenes, ::testing::Values(105, 107, 108, 110, 112, 113, 114, 117));

TEST(MeshPlannerSweep, DISABLED_Sweep) {
  const int n = std::getenv("WB_SWEEP_SCENES") ? std::atoi(std::getenv("WB_SWEEP_SCENES")) : 200;
  for (const bool given : {false, true}) {
    int failed = 0;
    std::size_t crossings = 0;
    double worst_gap = 0, worst_p = 0;
    for (int seed = 100; seed < 100 + n; ++seed) {
      const json o = variedScene(seed);
      const json params =
          given ? json{{"upper_diameter_mm", o["upper_diameter_mm"]}, {"lower_diameter_mm", o["lower_diameter_mm"]}}
                : json::object();
      try {
        const SceneScore sc = score(seed, params);
        crossings += sc.found;
        worst_gap = std::max(worst_gap, sc.gap);
        worst_p = std::max(worst_p, sc.P);
        if (int(sc.found) < sc.visible || sc.gap > 0.1 || sc.P > 0.3 || !sc.process_right) {
          ++failed;
          std::printf("  %s: %zu of %d visible crossings, gap error %.3f mm, P error %.3f mm\n", o.dump().c_str(),
                      sc.found, sc.visible, sc.gap, sc.P);
        }
      } catch (const wb::InputError& e) {
        ++failed;
        std::printf("  %s: %s\n", o.dump().c_str(), e.what());
      }
    }
    std::printf(
        "%s diameters: %d of %d scenes short of the goal; %zu crossings, largest gap error %.3f mm, "
        "largest P error %.3f mm\n",
        given ? "given" : "fitted", failed, n, crossings, worst_gap, worst_p);
    EXPECT_EQ(failed, 0) << (given ? "given" : "fitted") << " diameters";
  }
}
