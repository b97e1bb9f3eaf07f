// The pipe-saddle planner's accuracy against the simulator's truth: every
// kind, three radius ratios, noise 0.03 and 0.1 mm (issue 16's bounds, 2x
// better than seed 001 Table 4). Prints the table in
// algorithms/planning/README.md. Label "accuracy": run in the release build.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>

#include "tests/unit/planning/saddle_test_util.h"

namespace {

// WB_SADDLE_SEED=N runs the sweep on other scans (the table is seed 7's).
const int kSeed = std::getenv("WB_SADDLE_SEED") ? std::atoi(std::getenv("WB_SADDLE_SEED")) : 7;

struct Case {
  double angle_deg, offset_mm, r;
};

class SaddleAccuracy : public ::testing::TestWithParam<std::tuple<Case, double>> {};

TEST_P(SaddleAccuracy, WithinTheBounds) {
  const auto [c, noise] = GetParam();
  const auto sc = wbtest::simulatePipe(c.angle_deg, c.offset_mm, 50, c.r, noise, 0.3, kSeed);
  wb::Progress progress;
  const auto r = wb::planSaddle(*sc.cloud, nlohmann::json::object(), {}, "pipe.pcd", progress);
  const auto e = wbtest::saddleErrors(r, sc.truth, nlohmann::json::object());
  std::printf("| %s | %g/50 | %.2f | %.4f | %.4f | %.4f | %.4f | %.4f (sd %.4f) | %.4f | %.4f | %.3f | %.0f %% |\n",
              sc.truth["kind"].get<std::string>().c_str(), c.r, noise, e.radius_mm, e.axis_angle_deg, e.offset_mm,
              e.curve_rms_mm, e.path_rms_mm, e.path_sd_mm, e.attitude_rms_rad, e.attitude_max_rad, r.max_step_deg,
              100 * r.seen_fraction);
  wbtest::expectWithinIssue16Bounds(r, e, sc.truth);
}

// Every kind x three radius ratios x two noise levels.
std::vector<std::tuple<Case, double>> cases() {
  std::vector<std::tuple<Case, double>> out;
  for (const double angle : {90.0, 70.0})
    for (const double offset : {0.0, 8.0})
      for (const double r : {20.0, 30.0, 40.0})
        for (const double noise : {0.03, 0.1}) out.emplace_back(Case{angle, offset, r}, noise);
  return out;
}

INSTANTIATE_TEST_SUITE_P(KindsRatiosNoise, SaddleAccuracy, ::testing::ValuesIn(cases()));

}  // namespace
