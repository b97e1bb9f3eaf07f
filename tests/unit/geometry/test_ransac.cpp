// The RANSAC engine (algorithms/geometry/ransac.h) on synthetic planes whose
// inliers are known from how the points were made.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <vector>

#include "algorithms/core/error.h"
#include "algorithms/core/math_constants.h"
#include "algorithms/geometry/plane_model.h"
#include "algorithms/geometry/ransac.h"

using Eigen::Vector3d;
using namespace wb::geometry;

namespace {

struct Scene {
  std::vector<Vector3d> pts;
  std::size_t inliers = 0;       // made on the plane z = 0 (within the noise)
  std::size_t bandOutliers = 0;  // outliers that happen to lie within the threshold of it
};

// `in` points on z = 0 (x, y in [-50, 50], z noise uniform in +-noise), then
// `out` points uniform in [-50, 50]^3.
Scene planeScene(std::size_t in, std::size_t out, double noise, double threshold, unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(-50, 50), e(-noise, noise);
  Scene s;
  for (std::size_t k = 0; k < in; ++k) s.pts.push_back({u(gen), u(gen), e(gen)});
  s.inliers = in;
  for (std::size_t k = 0; k < out; ++k) {
    const Vector3d p(u(gen), u(gen), u(gen));
    s.bandOutliers += std::abs(p.z()) <= threshold;
    s.pts.push_back(p);
  }
  return s;
}

RansacSearch<PlaneModel> searchPlanes(const std::vector<Vector3d>& pts, const RansacOptions& o, double t,
                                      std::uint64_t seed) {
  RansacRng rng(seed);
  const std::size_t m = pts.size();
  return Ransac<PlaneModel>(o).search(
      rng, m,
      [&](RansacRng& r, auto&& emit) {
        std::uint32_t i[3];
        PlaneModel pl;
        if (drawSample(r, m, 3, i) && planeFromPoints(pts[i[0]], pts[i[1]], pts[i[2]], pl)) emit(pl);
      },
      [&](const PlaneModel& pl, double) {
        std::size_t c = 0;
        for (const auto& p : pts) c += std::abs(pl.distance(p)) <= t;
        return RansacScore{double(c), c};
      });
}

}  // namespace

TEST(Ransac, FindsThePlaneAndItsInliers) {
  const double t = 0.2;
  const Scene s = planeScene(1000, 500, 0.05, t, 7);
  RansacOptions o;
  o.candidates = 3;
  const auto r = searchPlanes(s.pts, o, t, 1);
  ASSERT_FALSE(r.empty());
  ASSERT_LE(r.best.size(), 3u);
  // Every made inlier lies within 0.05 of z = 0; the plane through three of
  // them is within a degree of it, so it holds nearly all of them, and no
  // outlier beyond the band's own.
  const PlaneModel& pl = r.best[0].model;
  EXPECT_GT(std::abs(pl.n.z()), std::cos(1.0 * wb::kPi / 180));
  EXPECT_GE(r.best[0].score.inliers, s.inliers * 95 / 100);
  EXPECT_LE(r.best[0].score.inliers, s.inliers + s.bandOutliers);
  // Candidates come by descending score.
  for (std::size_t k = 1; k < r.best.size(); ++k) EXPECT_GE(r.best[k - 1].score.value, r.best[k].score.value);
  // Adaptive stop: w = 2/3 gives ceil(log(0.001) / log(1 - w^3)) = 20 at 0.999, far below the 1000 allowed.
  EXPECT_LT(r.iterations, 100);
}

TEST(Ransac, SameSeedSameModelOtherSeedSamePlane) {
  const double t = 0.2;
  const Scene s = planeScene(600, 400, 0.05, t, 11);
  RansacOptions o;
  const auto a = searchPlanes(s.pts, o, t, 5), b = searchPlanes(s.pts, o, t, 5), c = searchPlanes(s.pts, o, t, 6);
  ASSERT_FALSE(a.empty());
  EXPECT_EQ(a.iterations, b.iterations);
  EXPECT_EQ(a.best[0].model.n, b.best[0].model.n);
  EXPECT_EQ(a.best[0].model.d, b.best[0].model.d);
  EXPECT_GT(std::abs(c.best[0].model.n.dot(a.best[0].model.n)), std::cos(1.0 * wb::kPi / 180));
}

TEST(Ransac, StoppingRule) {
  // All points on the plane: the first hypothesis holds all (w = 1), one iteration is enough.
  const Scene clean = planeScene(200, 0, 0, 0.1, 3);
  RansacOptions o;
  EXPECT_EQ(searchPlanes(clean.pts, o, 0.1, 1).iterations, 1);
  // ... unless a minimum is asked for.
  o.minIterations = 40;
  EXPECT_EQ(searchPlanes(clean.pts, o, 0.1, 1).iterations, 40);
  // No early stop: every iteration runs.
  o.minIterations = 0;
  o.confidence = 0;
  o.maxIterations = 77;
  EXPECT_EQ(searchPlanes(clean.pts, o, 0.1, 1).iterations, 77);
  // Half inliers: the final best (the true plane, w about 1/2) bounds the loop at
  // ceil(log(0.01) / log(1 - w^3)) iterations for 99 %.
  const Scene half = planeScene(500, 500, 0.01, 0.1, 4);
  RansacOptions h;
  h.confidence = 0.99;
  const auto r = searchPlanes(half.pts, h, 0.1, 2);
  const double w = double(r.best[0].score.inliers) / double(half.pts.size());
  EXPECT_GE(r.best[0].score.inliers, half.inliers);
  EXPECT_LE(r.iterations, int(std::ceil(std::log(1 - 0.99) / std::log1p(-std::pow(w, 3)))));
}

TEST(Ransac, BoundIsTheWorstKeptCandidate) {
  // Scores 1, 2, 3, ... in turn with two candidates kept: the bound is -inf
  // until two are kept, then the second best's score.
  RansacOptions o;
  o.confidence = 0;
  o.maxIterations = 6;
  o.candidates = 2;
  RansacRng rng(1);
  std::vector<double> bounds;
  int next = 0;
  const auto r = Ransac<int>(o).search(
      rng, 10, [&](RansacRng&, auto&& emit) { emit(++next); },
      [&](const int& v, double bound) {
        bounds.push_back(bound);
        return RansacScore{double(v), std::size_t(v)};
      });
  ASSERT_EQ(bounds.size(), 6u);
  EXPECT_EQ(bounds[0], -std::numeric_limits<double>::infinity());
  EXPECT_EQ(bounds[1], -std::numeric_limits<double>::infinity());
  EXPECT_EQ(bounds[2], 1);
  EXPECT_EQ(bounds[5], 4);
  ASSERT_EQ(r.best.size(), 2u);
  EXPECT_EQ(r.best[0].model, 6);
  EXPECT_EQ(r.best[1].model, 5);
  EXPECT_EQ(bestOf(std::vector<int>{3, 7, 7, 1}), 1u);  // the first of equal ones
}

TEST(Ransac, SamplesAndSubsets) {
  RansacRng rng(9);
  std::uint32_t idx[4];
  EXPECT_FALSE(drawSample(rng, 1, 2, idx));  // one point cannot give two distinct
  const auto all = drawSubset(rng, 5, 5);
  EXPECT_EQ(all, (std::vector<std::uint32_t>{0, 1, 2, 3, 4}));
  for (std::uint32_t j : drawSubset(rng, 1000, 50)) EXPECT_LT(j, 1000u);
  // The generator is splitmix64 (fixed constants): the same seed gives the same draws.
  RansacRng a(42), b(42);
  for (int k = 0; k < 10; ++k) EXPECT_EQ(a.next(), b.next());
}

TEST(Ransac, SeveralPlanesInARow) {
  // 600 points on z = 0 (x > 0) and 400 on x = -10 (z > 5): two planes, taken in that order.
  std::mt19937 gen(5);
  std::uniform_real_distribution<double> u(0, 50);
  std::vector<Vector3d> pts;
  for (int k = 0; k < 600; ++k) pts.push_back({u(gen), u(gen) - 25, 0});
  for (int k = 0; k < 400; ++k) pts.push_back({-10, u(gen) - 25, 5 + u(gen)});
  std::vector<std::size_t> taken;
  std::vector<Vector3d> rest = pts;
  const int models = fitInRow(5, [&](int) {
    if (rest.size() < 50) return false;
    const auto r = searchPlanes(rest, RansacOptions{}, 0.1, 3);
    if (r.empty()) throw wb::InputError("no plane");
    std::vector<Vector3d> left;
    std::size_t in = 0;
    for (const auto& p : rest) {
      if (std::abs(r.best[0].model.distance(p)) <= 0.1)
        ++in;
      else
        left.push_back(p);
    }
    taken.push_back(in);
    rest.swap(left);
    return true;
  });
  EXPECT_EQ(models, 2);
  ASSERT_EQ(taken.size(), 2u);
  EXPECT_EQ(taken[0], 600u);
  EXPECT_EQ(taken[1], 400u);
  // The first model's error reaches the caller; a later one's ends the search.
  EXPECT_THROW(fitInRow(3, [](int) -> bool { throw wb::InputError("none"); }), wb::InputError);
  EXPECT_EQ(fitInRow(3,
                     [](int q) -> bool {
                       if (q == 1) throw wb::InputError("none");
                       return true;
                     }),
            1);
}

TEST(Ransac, RefineRounds) {
  // Halves the value until it is below 1 (converged), or stops on a negative one.
  double x = 8;
  EXPECT_EQ(refine(x, 10,
                   [](const double& v, double& next) {
                     next = v / 2;
                     return next < 1 ? RefitStep::Converged : RefitStep::Continue;
                   }),
            4);
  EXPECT_EQ(x, 0.5);
  double y = 3;
  EXPECT_EQ(refine(y, 10, [](const double&, double&) { return RefitStep::Stop; }), 0);
  EXPECT_EQ(y, 3);
}
