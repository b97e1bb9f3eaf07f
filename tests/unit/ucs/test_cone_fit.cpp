// The cone fit: hand-computed point coordinates, exact recovery from
// noise-free points, and the apex accuracy of issue 5 against the
// simulator's truth (0.05 mm at 0.05 mm noise, 0.08 mm at 0.1 mm, half-angles
// 30-60 deg), with the half-angle free and fixed.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <tuple>

#include "algorithms/core/error.h"
#include "algorithms/core/math_constants.h"
#include "calibration/ucs/cone_fit.h"
#include "calibration/ucs/ucs_calibration.h"
#include "ucs_test_util.h"

namespace {

using wb::kPi;
using wb::ucs::Cone;
using wb::ucs::ConeFitOptions;
using wb::ucs::Points3d;

// Points on the cone's surface at slants s in [s0, s1], all round, plus the
// block's flat top (an annulus at the rim, outside the cone) and a few
// outliers, as a block's cluster holds them.
Points3d syntheticBlock(const Cone& c, double s0, double s1, int n, std::uint64_t seed, double noise = 0,
                        bool with_top = true) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u01(0, 1);
  std::normal_distribution<double> gauss(0, 1);
  const Eigen::Vector3d u = c.axis.normalized();
  const Eigen::Vector3d e1 = u.unitOrthogonal(), e2 = u.cross(e1);
  const double t = c.half_angle_deg * kPi / 180;
  Points3d pts;
  for (int i = 0; i < n; ++i) {
    // Uniform over the surface: density grows with s.
    const double s = std::sqrt(s0 * s0 + (s1 * s1 - s0 * s0) * u01(rng));
    const double phi = 2 * kPi * u01(rng);
    const Eigen::Vector3d radial = std::cos(phi) * e1 + std::sin(phi) * e2;
    const Eigen::Vector3d normal = std::cos(t) * radial - std::sin(t) * u;
    pts.push_back(c.apex + s * (std::cos(t) * u + std::sin(t) * radial) + noise * gauss(rng) * normal);
  }
  if (with_top) {
    const double h = s1 * std::cos(t), r0 = s1 * std::sin(t);
    for (int i = 0; i < n / 2; ++i) {
      const double r = r0 + 6 * u01(rng), phi = 2 * kPi * u01(rng);
      pts.push_back(c.apex + h * u + r * (std::cos(phi) * e1 + std::sin(phi) * e2));
    }
    for (int i = 0; i < n / 50; ++i)
      pts.push_back(c.apex + Eigen::Vector3d(u01(rng), u01(rng), u01(rng)) * 2 * (r0 + 6) -
                    Eigen::Vector3d::Constant(r0 + 6));
  }
  return pts;
}

Cone tiltedCone(double half_angle_deg) {
  Cone c;
  c.apex = Eigen::Vector3d(112.5, -77.25, 431.0);  // far from the origin, as in a camera frame
  c.axis = Eigen::Vector3d(0.2, -0.3, 1.0).normalized();
  c.half_angle_deg = half_angle_deg;
  return c;
}

TEST(ConeCoordinates, HandComputedPoints) {
  Cone c;  // apex at the origin, axis +z, 45 deg
  const double r = std::sqrt(0.5);
  auto on = wb::ucs::coneCoordinates(c, {1, 0, 1});
  EXPECT_NEAR(on.distance_mm, 0, 1e-12);
  EXPECT_NEAR(on.slant_mm, std::sqrt(2.0), 1e-12);
  auto out = wb::ucs::coneCoordinates(c, {2, 0, 1});  // rho cos - h sin = (2 - 1) r
  EXPECT_NEAR(out.distance_mm, r, 1e-12);
  EXPECT_NEAR(out.slant_mm, 3 * r, 1e-12);
  auto in = wb::ucs::coneCoordinates(c, {0, 1, 3});  // (1 - 3) r: inside, towards the axis
  EXPECT_NEAR(in.distance_mm, -2 * r, 1e-12);
  auto behind = wb::ucs::coneCoordinates(c, {0, 0, -1});  // behind the apex: the distance to it
  EXPECT_LT(behind.slant_mm, 0);
  EXPECT_NEAR(behind.distance_mm, 1.0, 1e-12);
}

TEST(ConeFit, NoiseFreePointsGiveTheExactCone) {
  for (double angle : {30.0, 45.0, 60.0}) {
    const Cone truth = tiltedCone(angle);
    const Points3d pts = syntheticBlock(truth, 0.2, 14, 6000, 11);
    ConeFitOptions o;
    o.source = "noise-free cone";
    const auto fit = wb::ucs::fitCone(pts, o);
    EXPECT_LT((fit.cone.apex - truth.apex).norm(), 1e-6) << angle;
    EXPECT_LT(std::acos(std::min(1.0, fit.cone.axis.dot(truth.axis))), 1e-8) << angle;
    EXPECT_NEAR(fit.cone.half_angle_deg, angle, 1e-6);
    EXPECT_LT(fit.rms_mm, 1e-6);
    // The top and the outliers are not fitted; the tip and the rim are trimmed.
    EXPECT_LT(fit.points, 6000u);
    EXPECT_GT(fit.points, 4000u);
    EXPECT_GE(fit.slant_min_mm, o.trim_tip_mm);
    EXPECT_LE(fit.slant_max_mm, 14 - o.trim_rim_mm + 1e-6);
  }
}

TEST(ConeFit, RansacStartIsNearTheCone) {
  const Cone truth = tiltedCone(50);
  const Points3d pts = syntheticBlock(truth, 0.5, 12, 4000, 5, 0.05);
  ConeFitOptions o;
  std::size_t inliers = 0;
  const auto start = wb::ucs::ransacCone(pts, o, &inliers);
  ASSERT_TRUE(start);
  EXPECT_LT((start->apex - truth.apex).norm(), 1.0);
  EXPECT_NEAR(start->half_angle_deg, 50, 3);
  EXPECT_GT(inliers, 3000u);  // the cone's points, not the top's
}

TEST(ConeFit, FixedHalfAngleIsKeptAndNarrowsTheApex) {
  const Cone truth = tiltedCone(40);
  const Points3d pts = syntheticBlock(truth, 0.5, 10, 3000, 9, 0.1);
  ConeFitOptions o;
  const auto free_fit = wb::ucs::fitCone(pts, o);
  o.fixed_half_angle_deg = 40;
  const auto fixed_fit = wb::ucs::fitCone(pts, o);
  EXPECT_DOUBLE_EQ(fixed_fit.cone.half_angle_deg, 40);
  EXPECT_EQ(fixed_fit.half_angle_std_deg, 0);
  EXPECT_GT(free_fit.half_angle_std_deg, 0);
  // Knowing the angle removes the apex's trade-off with it along the axis.
  EXPECT_LT(fixed_fit.apex_std_mm.norm(), free_fit.apex_std_mm.norm());
  EXPECT_LT((fixed_fit.cone.apex - truth.apex).norm(), 0.05);
}

TEST(ConeFit, ApexStdFromTheCovarianceMatchesTheScatter) {
  // 20 noisy draws of one cone: the RMS apex error should be what the
  // covariance says (within a factor of two either way).
  const Cone truth = tiltedCone(45);
  double err2 = 0, std2 = 0;
  const int n = 20;
  for (int s = 0; s < n; ++s) {
    const Points3d pts = syntheticBlock(truth, 0.5, 10, 1500, 100 + std::uint64_t(s), 0.1, false);
    ConeFitOptions o;
    const auto fit = wb::ucs::fitCone(pts, o);
    err2 += (fit.cone.apex - truth.apex).squaredNorm();
    std2 += fit.apex_std_mm.squaredNorm();
  }
  const double ratio = std::sqrt(err2 / std2);
  EXPECT_GT(ratio, 0.5);
  EXPECT_LT(ratio, 2.0);
}

TEST(ConeFit, TooFewPointsOrNoConeAreInputErrors) {
  ConeFitOptions o;
  o.source = "block 2";
  Points3d few = syntheticBlock(tiltedCone(45), 1, 5, 20, 3, 0, false);
  try {
    wb::ucs::fitCone(few, o);
    FAIL() << "no error";
  } catch (const wb::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("block 2: cone fit: 20 points, at least 50"), std::string::npos) << e.what();
  }
  // A flat patch is no cone.
  Points3d flat;
  for (int i = 0; i < 40; ++i)
    for (int j = 0; j < 40; ++j) flat.emplace_back(i * 0.3, j * 0.3, 0);
  EXPECT_THROW(wb::ucs::fitCone(flat, o), wb::InputError);
}

// ---- against the simulator's truth, through the whole chain ----

struct AccuracyCase {
  double half_angle_deg, noise_mm, bound_mm;
  std::uint64_t seed;
};

TEST(ConeFitSimulated, ApexWithinTheIssueBounds) {
  // Three blocks per scene, a seed per scene.
  const AccuracyCase cases[] = {{30, 0.05, 0.05, 1}, {45, 0.05, 0.05, 2}, {60, 0.05, 0.05, 3},
                                {30, 0.1, 0.08, 4},  {45, 0.1, 0.08, 5},  {60, 0.1, 0.08, 6}};
  for (const auto& c : cases) {
    const std::uint64_t seed = c.seed;
    const auto scan = wb::simulate("cones", wbtest::smallConeScene(seed, c.noise_mm, c.half_angle_deg));
    scan.cloud->source = "sim.pcd";
    wb::ucs::UcsInput in;
    in.scan = scan.cloud;
    const auto r = wb::ucs::calibrateUcs(in);
    const auto truth = wbtest::truthApexes(scan.truth);
    ASSERT_EQ(r.cones.size(), 3u);
    for (const auto& cone : r.cones) {
      const double err = wbtest::nearestDistance(cone.fit.cone.apex, truth);
      EXPECT_LT(err, c.bound_mm) << "half-angle " << c.half_angle_deg << " noise " << c.noise_mm << " seed " << seed
                                 << " " << cone.label;
      EXPECT_NEAR(cone.fit.cone.half_angle_deg, c.half_angle_deg, 0.5);
      // The range noise is along the viewing ray; across the surface it is
      // that times cos(incidence), about sin(half-angle) for a view down the axis.
      const double across = c.noise_mm * std::sin(c.half_angle_deg * kPi / 180);
      EXPECT_NEAR(cone.fit.noise_mm, across, 0.25 * across);
      std::printf("angle %4.0f noise %.2f seed %d %s: apex error %.4f mm (std %.4f), angle %.3f, rms %.4f, %zu pts\n",
                  c.half_angle_deg, c.noise_mm, int(seed), cone.label.c_str(), err, cone.fit.apex_std_mm.norm(),
                  cone.fit.cone.half_angle_deg, cone.fit.rms_mm, cone.fit.points);
    }
  }
}

TEST(ConeFitSimulated, SteepViewsShowTheSideWalls) {
  // Seen from 45-55 deg off the axis the near wall of the cone is hidden
  // and the blocks' sides (a strip of which fits a plane better than the
  // top face) hold many points; the apex must still be found. A 30 deg cone
  // seen 35 deg off its axis shows only its far half: its apex is less
  // certain (bound 0.1 mm, and the reported std says so).
  for (const auto& [tilt, azimuth, angle, seed, bound] : std::vector<std::tuple<double, double, double, int, double>>{
           {45, 60, 45, 7, 0.05}, {55, 30, 45, 8, 0.05}, {35, 200, 30, 9, 0.1}}) {
    nlohmann::json p = wbtest::smallConeScene(std::uint64_t(seed), 0.05, angle);
    p["view_tilt_deg"] = tilt;
    p["view_azimuth_deg"] = azimuth;
    p["fov_width_mm"] = 230;  // the camera's roll is random: room for the blocks at any roll
    p["fov_height_mm"] = 230;
    const auto scan = wb::simulate("cones", p);
    wb::ucs::UcsInput in;
    in.scan = scan.cloud;
    const auto r = wb::ucs::calibrateUcs(in);
    const auto truth = wbtest::truthApexes(scan.truth);
    ASSERT_EQ(r.cones.size(), 3u) << tilt;
    for (const auto& cone : r.cones) {
      const double err = wbtest::nearestDistance(cone.fit.cone.apex, truth);
      EXPECT_LT(err, bound) << "tilt " << tilt << " " << cone.label;
      EXPECT_LT(err, 4 * cone.fit.apex_std_mm.norm() + 0.005) << "tilt " << tilt << " " << cone.label;
      std::printf("tilt %2.0f, half-angle %2.0f, %s: apex error %.4f mm (std %.4f)\n", tilt, angle, cone.label.c_str(),
                  err, cone.fit.apex_std_mm.norm());
    }
  }
}

TEST(ConeFitSimulated, FixedHalfAngle) {
  const auto scan = wb::simulate("cones", wbtest::smallConeScene(4, 0.1, 35));
  wb::ucs::UcsInput in;
  in.scan = scan.cloud;
  in.params = {{"half_angle_deg", 35}};
  const auto r = wb::ucs::calibrateUcs(in);
  const auto truth = wbtest::truthApexes(scan.truth);
  for (const auto& cone : r.cones) {
    EXPECT_DOUBLE_EQ(cone.fit.cone.half_angle_deg, 35);
    EXPECT_LT(wbtest::nearestDistance(cone.fit.cone.apex, truth), 0.08);
  }
}

}  // namespace
