// Seam matching against the truth (label "accuracy", issue 18): seed 004's S
// seam and the pipe saddles observed over 30-100 % of their length, moved by
// up to 50 mm and 20 degrees, with noise and 5 % outliers, matched against a
// library of twelve models with near-duplicates. The truth is the motion the
// observation was made with; the matched path is the chosen model's points
// moved by the estimate, compared with the same points moved by the truth.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>

#include "algorithms/planning/seam_matcher.h"
#include "tests/unit/planning/seam_match_test_util.h"

namespace wb {
namespace {

unsigned seedBase() {
  const char* s = std::getenv("WB_MATCH_SEED");
  return s ? unsigned(std::strtoul(s, nullptr, 10)) : 1u;
}

struct Case {
  const char* model;
  double start, fraction;
};

TEST(SeamMatchAccuracy, RightModelAndPathWithinTheNoiseFloor) {
  const SeamModelLibrary lib = test::testLibrary();
  const Case cases[] = {{"S150-A12", 0.0, 1.0},       {"S150-A12", 0.2, 0.6},       {"S150-A12", 0.05, 0.3},
                        {"S150-A10", 0.35, 0.5},      {"spatial-S150", 0.3, 0.4},   {"saddle-R50-r25", 0, 1.0},
                        {"saddle-R50-r25", 0.1, 0.5}, {"saddle-R50-r30", 0.6, 0.3}, {"saddle-R50-r25-e10", 0.3, 0.4},
                        {"corner-60", 0.2, 0.6}};
  const double sigma = 0.1;
  int wrong = 0;
  for (const Case& c : cases) {
    for (unsigned k = 0; k < 3; ++k) {
      const unsigned seed = seedBase() * 100 + k;
      const SeamModel& truth = *lib.find(c.model);
      const test::Observed o = test::observe(truth, c.start, c.fraction, 2000, 20, 50, sigma, 0.05, seed);
      const SeamMatchResult r = matchSeam(o.points, lib, nullptr, "observed", Progress::none());
      const test::PathError e = test::pathError(truth, r.model_T_observed.inverse(), o.observed_T_model);
      std::printf("%-20s %3.0f%% seed %u -> %-20s rms %.4f max %.4f axes %.4f %.4f %.4f  fit %.4f in %.3f %s\n",
                  c.model, 100 * c.fraction, seed, r.model.c_str(), e.rms, e.max, e.rmse_axis.x(), e.rmse_axis.y(),
                  e.rmse_axis.z(), r.rms_mm, double(r.inliers) / 2000, r.warnings.empty() ? "" : "(warn)");
      if (r.model != c.model) {
        ++wrong;
        ADD_FAILURE() << c.model << " " << c.fraction << " seed " << seed << " chose " << r.model;
        continue;
      }
      EXPECT_LT(e.rms, 0.1) << c.model << " " << c.fraction << " seed " << seed;
    }
  }
  EXPECT_EQ(wrong, 0);
}

}  // namespace
}  // namespace wb
