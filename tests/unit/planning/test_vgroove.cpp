// The V-groove planner's parts by hand: the equal-area layout of known
// sections, the affine map of four known points, speed compensation by the
// formula, the smoothers on exact polynomials, and the rules refusing a 30 deg
// groove with its reason.
#include <gtest/gtest.h>

#include <cmath>
#include <regex>

#include "algorithms/core/error.h"
#include "algorithms/planning/bead_layout.h"
#include "algorithms/planning/vgroove_planner.h"
#include "tests/unit/planning/vgroove_test_util.h"

namespace {

using Eigen::Vector2d;
using Eigen::Vector3d;

// A symmetric trapezoid: bottom 2 mm at z = -10, top 10 mm at z = 0; area
// (2 + 10) / 2 * 10 = 60 mm^2.
const wb::GrooveQuad kTrapezoid{Vector2d(-5, 0), Vector2d(-1, -10), Vector2d(1, -10), Vector2d(5, 0)};

TEST(BeadLayout, EqualAreasOfAKnownTrapezoid) {
  const wb::BeadLayout l = wb::layoutBeads(kTrapezoid, {1, 2, 3});
  EXPECT_NEAR(l.area_mm2, 60, 1e-12);
  ASSERT_EQ(l.beads.size(), 6u);
  double sum = 0;
  for (const auto& b : l.beads) {
    EXPECT_NEAR(b.area_mm2, 10, 1e-9) << "layer " << b.layer << " bead " << b.bead;
    sum += b.area_mm2;
  }
  EXPECT_NEAR(sum, 60, 1e-9);
  // Layer 1 holds one bead's share, 10 mm^2: width 2 + 0.8 h at height h
  // above the root, 2 h + 0.4 h^2 = 10, h = (-2 + sqrt(20)) / 0.8.
  const double h = (-2 + std::sqrt(20.0)) / 0.8;
  const wb::Bead& root = l.beads[0];
  EXPECT_EQ(root.layer, 1);
  EXPECT_NEAR(root.corner[3].y(), -10 + h, 1e-9);
  EXPECT_NEAR(root.corner[2].x(), 1 + 0.4 * h, 1e-9);
  // Its centroid: on the axis, at h (b + 2B) / (3 (b + B)) above the root (b, B the parallel sides).
  const double b = 2, B = 2 + 0.8 * h;
  EXPECT_NEAR(root.centre.x(), 0, 1e-9);
  EXPECT_NEAR(root.centre.y(), -10 + h * (b + 2 * B) / (3 * (b + B)), 1e-9);
  // A trapezoid: the torch on its centroid line, here the vertical.
  EXPECT_FALSE(root.parallelogram);
  EXPECT_NEAR(root.axis.x(), 0, 1e-9);
  EXPECT_NEAR(root.axis.y(), 1, 1e-9);
  // Welding order: layer by layer, left to right.
  EXPECT_EQ(l.beads[1].layer, 2);
  EXPECT_LT(l.beads[1].centre.x(), l.beads[2].centre.x());
  EXPECT_EQ(l.beads[5].layer, 3);
  EXPECT_EQ(l.beads[5].bead, 3);
  // The beads tile the section: the cap's top corners are Pt1 and Pt4.
  EXPECT_NEAR((l.beads[3].corner[3] - kTrapezoid[0]).norm(), 0, 1e-9);
  EXPECT_NEAR((l.beads[5].corner[2] - kTrapezoid[3]).norm(), 0, 1e-9);
}

TEST(BeadLayout, NoRootGapStartsFromAPoint) {
  const wb::GrooveQuad v{Vector2d(-4, 0), Vector2d(0, -8), Vector2d(0, -8), Vector2d(4, 0)};  // area 32
  const wb::BeadLayout l = wb::layoutBeads(v, {1, 3});
  ASSERT_EQ(l.beads.size(), 4u);
  for (const auto& b : l.beads) EXPECT_NEAR(b.area_mm2, 8, 1e-9);
  // The root triangle of a quarter of the area: similar, sides scaled by 1/2.
  EXPECT_NEAR(l.beads[0].corner[3].y(), -4, 1e-9);
}

TEST(BeadLayout, ParallelogramTorchIsPerpendicularToTheLongDiagonal) {
  // Pt1 (4, 0), Pt2 (0, -4), Pt3 (4, -4), Pt4 (8, 0): sides (4, 4) and (4, 0) pairwise parallel.
  const wb::GrooveQuad p{Vector2d(4, 0), Vector2d(0, -4), Vector2d(4, -4), Vector2d(8, 0)};
  const wb::BeadLayout l = wb::layoutBeads(p, {1});
  ASSERT_EQ(l.beads.size(), 1u);
  EXPECT_TRUE(l.beads[0].parallelogram);
  EXPECT_NEAR((l.beads[0].centre - Vector2d(4, -2)).norm(), 0, 1e-9);
  // Long diagonal Pt2 -> Pt4 = (8, 4); perpendicular, pointing up: (-4, 8) / |(-4, 8)|.
  const Vector2d want = Vector2d(-4, 8).normalized();
  EXPECT_NEAR((l.beads[0].axis - want).norm(), 0, 1e-9);
}

TEST(BeadLayout, BeadsPerLayerFromTheArea) {
  // 60 / 13 = 4.6 -> 5 beads; the triangular number nearest 5 is 6 (3 layers):
  // cumulative shares 5 * {1, 3, 6} / 6 = 0.83, 2.5, 5 -> 1, 3, 5 -> 1, 2, 2.
  EXPECT_EQ(wb::beadsPerLayer(60, 13, 0), (std::vector<int>{1, 2, 2}));
  EXPECT_EQ(wb::beadsPerLayer(78, 13, 3), (std::vector<int>{1, 2, 3}));  // seed 003's 3 layers, 6 passes
  EXPECT_EQ(wb::beadsPerLayer(13, 13, 0), (std::vector<int>{1}));
  EXPECT_EQ(wb::beadsPerLayer(5, 13, 2), (std::vector<int>{1, 1}));  // at least one bead a layer
  EXPECT_THROW(wb::beadsPerLayer(60, 0, 0), std::invalid_argument);
  EXPECT_THROW(wb::layoutBeads(kTrapezoid, {}), std::invalid_argument);
  EXPECT_THROW(wb::layoutBeads(kTrapezoid, {1, 0}), std::invalid_argument);
  // Pt1..Pt4 out of order (clockwise): no area.
  const wb::GrooveQuad flipped{kTrapezoid[3], kTrapezoid[2], kTrapezoid[1], kTrapezoid[0]};
  EXPECT_THROW(wb::layoutBeads(flipped, {1}), std::invalid_argument);
}

TEST(AffineMap, FourKnownPoints) {
  // x = (1 + 2u, 2, 3 + 2v): A = [[2, 0], [0, 0], [0, 2]], b = (1, 2, 3).
  const std::vector<Vector2d> from{{0, 0}, {1, 0}, {0, 1}, {1, 1}};
  const std::vector<Vector3d> to{{1, 2, 3}, {3, 2, 3}, {1, 2, 5}, {3, 2, 5}};
  wb::AffineMap2To3 m;
  double rms = -1;
  ASSERT_TRUE(wb::fitAffineMap(from, to, m, &rms));
  EXPECT_NEAR(rms, 0, 1e-12);
  EXPECT_NEAR((m.point(Vector2d(0.5, 0.5)) - Vector3d(2, 2, 4)).norm(), 0, 1e-12);
  EXPECT_NEAR((m.direction(Vector2d(1, 1)) - Vector3d(1, 0, 1).normalized()).norm(), 0, 1e-12);
  // Least squares: one corner moved by 0.4 along z leaves residuals 0.1 at every corner (RMS 0.1).
  std::vector<Vector3d> moved = to;
  moved[3].z() += 0.4;
  ASSERT_TRUE(wb::fitAffineMap(from, moved, m, &rms));
  EXPECT_NEAR(rms, 0.1, 1e-12);
  // Collinear points fix no plane.
  EXPECT_FALSE(wb::fitAffineMap({{0, 0}, {1, 1}, {2, 2}}, {{0, 0, 0}, {1, 1, 1}, {2, 2, 2}}, m));
}

TEST(SpeedCompensation, TheFormula) {
  bool clamped = true;
  // 20 % more area: v = 6.0 * 13 / 15.6 = 5.0.
  EXPECT_NEAR(wb::compensatedSpeed(6.0, 13.0, 15.6, 0.05, 1, 20, &clamped), 5.0, 1e-12);
  EXPECT_FALSE(clamped);
  // Within the threshold: the standard speed.
  EXPECT_DOUBLE_EQ(wb::compensatedSpeed(6.0, 13.0, 13.3, 0.05, 1, 20, &clamped), 6.0);
  // 10.4 mm^2: 6 * 13 / 10.4 = 7.5.
  EXPECT_NEAR(wb::compensatedSpeed(6.0, 13.0, 10.4, 0.05, 1, 20, &clamped), 7.5, 1e-12);
  // 6 * 13 / 50 = 1.56 is below the slowest 2 mm/s: clamped.
  EXPECT_DOUBLE_EQ(wb::compensatedSpeed(6.0, 13.0, 50, 0.05, 2, 20, &clamped), 2.0);
  EXPECT_TRUE(clamped);
}

TEST(SeamSmoothers, ExactOnPolynomialsAndFillGaps) {
  std::vector<double> s, quad, cubic;
  std::vector<bool> mask;
  for (int k = 0; k < 60; ++k) {
    const double x = 2.0 * k;
    s.push_back(x);
    quad.push_back(2 + 0.5 * x + 0.01 * x * x);
    cubic.push_back(1 - 0.2 * x + 0.003 * x * x - 1e-5 * x * x * x);
    mask.push_back(k != 20 && k != 21);  // two missing sections
  }
  quad[20] = quad[21] = 1e6;  // whatever a rejected section held
  cubic[20] = cubic[21] = -1e6;
  for (int h : {0, 3, 8}) {
    int chosen = 0;
    const auto out = wb::smoothLocalQuadratic(s, quad, mask, h, &chosen);
    for (int k = 0; k < 60; ++k) {
      const double x = 2.0 * k;
      EXPECT_NEAR(out[std::size_t(k)], 2 + 0.5 * x + 0.01 * x * x, 1e-8) << "h " << h << " k " << k;
    }
    if (h > 0) {
      EXPECT_EQ(chosen, h);
    }
  }
  const auto poly = wb::smoothPolynomial(s, cubic, mask, 7);
  for (int k = 0; k < 60; ++k) {
    const double x = 2.0 * k;
    EXPECT_NEAR(poly[std::size_t(k)], 1 - 0.2 * x + 0.003 * x * x - 1e-5 * x * x * x, 1e-8) << k;
  }
}

TEST(VGroovePlanner, RulesRejectA30DegreeGrooveWithItsReason) {
  wbtest::GrooveCase c;
  c.opening_deg = 30;
  c.length_mm = 60;
  c.amplitude_mm = 0;  // straight: the cutting planes see the 30 deg the part has
  c.spacing_mm = 0.1;
  const auto sc = wbtest::simulateGroove(c);
  wb::Progress progress;
  try {
    wb::planVGroove(*sc.cloud, nlohmann::json::object(), "groove30.pcd", progress);
    FAIL() << "a 30 deg groove passed the 40-70 deg rule";
  } catch (const wb::InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("groove30.pcd"), std::string::npos) << m;
    EXPECT_NE(m.find("no groove within the rules"), std::string::npos) << m;
    std::smatch hit;
    ASSERT_TRUE(std::regex_search(m, hit, std::regex("opening angle ([0-9.]+) deg outside 40-70 deg"))) << m;
    EXPECT_NEAR(std::stod(hit[1].str()), 30, 1.0) << m;
  }
  // The same groove with the rule opened to it is planned.
  const auto r = wb::planVGroove(*sc.cloud, {{"min_opening_deg", 25}}, "groove30.pcd", progress);
  EXPECT_LE(r.rejected * 5, r.sections.size());  // a 30 deg bevel seen from above is sparse: a few sections lack points
  for (const auto& g : r.sections) EXPECT_NEAR(g.groove_angle_deg, 30, 1.0);
}

TEST(VGroovePlanner, AScanWithoutAGrooveIsRefused) {
  // A T-joint: plates, no groove below a top surface.
  const auto sc = wb::simulate("tjoint", {{"spacing_mm", 0.4}});
  wb::Progress progress;
  EXPECT_THROW(wb::planVGroove(*sc.cloud, nlohmann::json::object(), "tjoint.pcd", progress), wb::InputError);
}

TEST(VGroovePlanner, ThePlanCarriesLayersBeadsAndSpeeds) {
  wbtest::GrooveCase c;
  c.length_mm = 60;
  c.amplitude_mm = 4;
  c.spacing_mm = 0.2;
  const auto sc = wbtest::simulateGroove(c);
  wb::Progress progress;
  const nlohmann::json params = {{"beads_per_layer", "1,2,3"}, {"bead_area_mm2", 10.0}, {"speed_mm_s", 6.0}};
  const auto r = wb::planVGroove(*sc.cloud, params, "groove.pcd", progress);
  const wb::Plan plan = wb::vgroovePlan(r, params, wb::PlanFrame{});
  ASSERT_EQ(plan.welds.size(), 6u);
  EXPECT_EQ(plan.welds[0].id, "L1B1");
  EXPECT_EQ(plan.welds[5].layer, 3);
  EXPECT_EQ(plan.welds[5].bead, 3);
  for (const auto& w : plan.welds) {
    EXPECT_EQ(w.poses.size(), r.sections.size());
    EXPECT_DOUBLE_EQ(w.speed_mm_s, 6.0);
    for (std::size_t k = 0; k < w.poses.size(); ++k) {
      // The speed by the formula from the section's own area (beads of equal area).
      const double bead = r.sections[k].area_mm2 / 6;
      const double want = std::abs(bead - 10) > 0.05 * 10 ? std::clamp(6.0 * 10 / bead, 2.0, 15.0) : 6.0;
      const double got = w.poses[k].v > 0 ? w.poses[k].v : w.speed_mm_s;
      EXPECT_NEAR(got, want, 1e-9) << w.id << " pose " << k;
    }
  }
}

}  // namespace
