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

// The RMS distance of the observation's inliers (within 1 mm) to the model
// placed by observed_T_model: at the truth it is the noise; an estimate that
// fits no worse than the truth is at the observation's floor, and what error
// its path has comes from the noise, not from the matcher.
double fitAt(const SeamModel& m, const std::vector<Eigen::Vector3d>& obs, const Eigen::Isometry3d& observed_T_model) {
  std::vector<Eigen::Vector3d> c;
  for (const auto& p : m.points) c.push_back(observed_T_model * p);
  const std::size_t n = c.size(), segs = m.closed ? n : n - 1;
  double sum = 0;
  std::size_t k = 0;
  for (const auto& x : obs) {
    double best = 1e30;
    for (std::size_t j = 0; j < segs; ++j) {
      const Eigen::Vector3d a = c[j], d = c[(j + 1) % n] - a;
      const double u = std::clamp((x - a).dot(d) / d.squaredNorm(), 0.0, 1.0);
      best = std::min(best, (a + u * d - x).squaredNorm());
    }
    if (best <= 1.0) {
      sum += best;
      ++k;
    }
  }
  return std::sqrt(sum / double(std::max<std::size_t>(1, k)));
}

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
      // Within 0.1 mm, or at the floor: a 30 % stretch of the S (45 mm) carries a 150 mm path, and the
      // noise's tilt of the stretch moves its far end by up to 0.2 mm however well it is fitted.
      const double ours = fitAt(truth, o.points, r.model_T_observed.inverse());
      const double at_truth = fitAt(truth, o.points, o.observed_T_model);
      if (e.rms >= 0.1) {
        EXPECT_LE(ours, at_truth + 1e-4) << "not at the floor: " << c.model << " " << c.fraction << " seed " << seed;
        EXPECT_LT(e.rms, 0.25) << c.model << " " << c.fraction << " seed " << seed;
      }
    }
  }
  EXPECT_EQ(wrong, 0);
}

// Seed 004's Tables 1-2 end to end (S: RMSE 0.42 / 0.35 / 0.67 mm per axis;
// saddle: 0.55 / 0.49 / 0.98 mm): halved, against a seam as noisy as a
// stereo seam (0.3 mm per axis, 5 % outliers), 60 % of the S and 40 % of the
// saddle seen, 20 deg and 50 mm away.
TEST(SeamMatchAccuracy, TwiceBetterThanSeed004sTablesWithAStereoLikeSeam) {
  const SeamModelLibrary lib = test::testLibrary();
  struct Goal {
    const char* model;
    double start, fraction;
    Eigen::Vector3d rmse;
  };
  const Goal goals[] = {{"S150-A12", 0.1, 0.6, {0.21, 0.175, 0.335}},
                        {"saddle-R50-r25", 0.2, 0.4, {0.275, 0.245, 0.49}}};
  for (const Goal& g : goals) {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    const int runs = 5;
    for (int k = 0; k < runs; ++k) {
      const SeamModel& truth = *lib.find(g.model);
      const test::Observed o = test::observe(truth, g.start, g.fraction, 1000, 20, 50, 0.3, 0.05, seedBase() * 50 + k);
      const SeamMatchResult r = matchSeam(o.points, lib, nullptr, "observed", Progress::none());
      ASSERT_EQ(r.model, g.model) << "seed " << seedBase() * 50 + k;
      sum += test::pathError(truth, r.model_T_observed.inverse(), o.observed_T_model).rmse_axis.cwiseAbs2();
    }
    const Eigen::Vector3d rmse = (sum / runs).cwiseSqrt();
    std::printf("%-16s RMSE per axis %.3f %.3f %.3f mm (goal %.3f %.3f %.3f)\n", g.model, rmse.x(), rmse.y(), rmse.z(),
                g.rmse.x(), g.rmse.y(), g.rmse.z());
    for (int a = 0; a < 3; ++a) EXPECT_LE(rmse[a], g.rmse[a]) << g.model << " axis " << a;
  }
}

}  // namespace
}  // namespace wb
