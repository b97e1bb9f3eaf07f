// The models of algorithms/geometry on cases computed by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "algorithms/core/math_constants.h"
#include "algorithms/geometry/circle_model.h"
#include "algorithms/geometry/cone_model.h"
#include "algorithms/geometry/cylinder_model.h"
#include "algorithms/geometry/line_model.h"
#include "algorithms/geometry/plane_model.h"
#include "algorithms/geometry/sphere_model.h"

using Eigen::Vector2d;
using Eigen::Vector3d;
using namespace wb::geometry;

TEST(PlaneModel, ThroughThreePoints) {
  // (1,0,0), (0,1,0), (0,0,1): (b - a) x (c - a) = (1, 1, 1), so n = (1,1,1)/sqrt(3), d = -1/sqrt(3).
  PlaneModel pl;
  ASSERT_TRUE(planeFromPoints({1, 0, 0}, {0, 1, 0}, {0, 0, 1}, pl));
  const double s = 1 / std::sqrt(3.0);
  EXPECT_NEAR(pl.n.x(), s, 1e-15);
  EXPECT_NEAR(pl.n.y(), s, 1e-15);
  EXPECT_NEAR(pl.n.z(), s, 1e-15);
  EXPECT_NEAR(pl.d, -s, 1e-15);
  EXPECT_NEAR(pl.distance({0, 0, 0}), -s, 1e-15);
  EXPECT_NEAR(pl.distance({1, 1, 1}), 2 * s, 1e-15);
  EXPECT_FALSE(planeFromPoints({0, 0, 0}, {1, 1, 1}, {2, 2, 2}, pl));  // collinear
  EXPECT_FALSE(planeFromPoints({1, 2, 3}, {1, 2, 3}, {0, 0, 1}, pl));  // coincident
}

TEST(PlaneModel, LeastSquaresOfMoments) {
  // A 5 x 5 grid on z = 2 and on z = 2 +- 0.1 alternately: the plane z = 2,
  // every point 0.1 from it but the unshifted ones (half of them, rounded down).
  PlaneMoments m;
  int shifted = 0;
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j) {
      const double dz = (i + j) % 2 == 0 ? 0.0 : ((i % 2) ? 0.1 : -0.1);
      shifted += dz != 0;
      m.add({double(i), double(j), 2 + dz});
    }
  PlaneModel pl;
  double sigma = 0;
  ASSERT_TRUE(planeFromMoments(m, pl, &sigma));
  EXPECT_NEAR(std::abs(pl.n.z()), 1, 1e-12);
  EXPECT_NEAR(pl.distance({7, -3, 2}), 0, 1e-12);
  EXPECT_NEAR(sigma, 0.1 * std::sqrt(shifted / 25.0), 1e-12);
  PlaneMoments line;
  for (int i = 0; i < 5; ++i) line.add({double(i), 2.0 * i, 0});
  EXPECT_FALSE(planeFromMoments(line, pl));  // collinear
}

TEST(LineModel, ThroughTwoPointsAndRefit) {
  LineModel l;
  ASSERT_TRUE(lineFromPoints({1, 1, 1}, {1, 1, 4}, l));
  EXPECT_NEAR(l.direction.z(), 1, 1e-15);
  EXPECT_NEAR(l.distance({4, 5, -7}), 5, 1e-12);  // 3-4-5 across the axis
  EXPECT_FALSE(lineFromPoints({1, 1, 1}, {1, 1, 1}, l));
  // Pairs of points 0.5 either side of x = y, z = 0: the refit is that line, its direction kept on l's side.
  std::vector<Vector3d> pts;
  for (int k = 0; k < 20; ++k) {
    pts.push_back({2.0 * k + 0.5, 2.0 * k - 0.5, 0});
    pts.push_back({2.0 * k - 0.5, 2.0 * k + 0.5, 0});
  }
  l.direction = Vector3d(-1, -1, 0).normalized();
  ASSERT_TRUE(refitLine(pts, l));
  EXPECT_NEAR(l.direction.dot(Vector3d(-1, -1, 0).normalized()), 1, 1e-12);
  EXPECT_NEAR(l.distance({100, 100, 0}), 0, 1e-9);
}

TEST(CircleModel, ThroughThreePoints) {
  const Vector3d p[3] = {{1, 0, 5}, {0, 1, 5}, {-1, 0, 5}};
  CircleModel c;
  ASSERT_TRUE(circleFromPoints(p, c));
  EXPECT_LT((c.centre - Vector3d(0, 0, 5)).norm(), 1e-12);
  EXPECT_NEAR(c.radius, 1, 1e-12);
  EXPECT_NEAR(std::abs(c.normal.z()), 1, 1e-12);
  EXPECT_NEAR(c.distance({0, 0, 5}), 1, 1e-12);                // the centre is 1 from the rim
  EXPECT_NEAR(c.distance({2, 0, 8}), std::sqrt(10.0), 1e-12);  // 1 out, 3 up
  const Vector3d line[3] = {{0, 0, 0}, {1, 1, 1}, {3, 3, 3}};
  EXPECT_FALSE(circleFromPoints(line, c));
}

TEST(CircleModel, RefitRecoversTheCircle) {
  // 36 points of the circle centre (10, -4, 2), radius 7, normal z, started off by 0.3 mm and 2 degrees.
  std::vector<Vector3d> pts;
  for (int k = 0; k < 36; ++k) {
    const double a = k * 10 * wb::kDegToRad;
    pts.push_back(Vector3d(10, -4, 2) + 7 * Vector3d(std::cos(a), std::sin(a), 0));
  }
  CircleModel c{{10.3, -4.2, 2.1}, Vector3d(std::sin(2 * wb::kDegToRad), 0, std::cos(2 * wb::kDegToRad)), 6.5};
  ASSERT_TRUE(refitCircle(pts, c));
  EXPECT_LT((c.centre - Vector3d(10, -4, 2)).norm(), 1e-6);
  EXPECT_NEAR(c.radius, 7, 1e-6);
  EXPECT_NEAR(c.normal.z(), 1, 1e-9);
}

TEST(CircleModel, InAPlane) {
  Vector2d c;
  double r = 0;
  ASSERT_TRUE(circleFromPoints2({3, 0}, {0, 3}, {-3, 0}, c, r));
  EXPECT_LT(c.norm(), 1e-12);
  EXPECT_NEAR(r, 3, 1e-12);
  EXPECT_FALSE(circleFromPoints2({0, 0}, {1, 1}, {2, 2}, c, r));
  // Radius sqrt(2) through (-1, 0) and (1, 0): centres (0, 1) and (0, -1).
  Vector2d two[2];
  ASSERT_TRUE(circlesFromChord2({-1, 0}, {1, 0}, std::sqrt(2.0), 0.1, two));
  EXPECT_NEAR(std::abs(two[0].y()), 1, 1e-12);
  EXPECT_NEAR(two[0].y(), -two[1].y(), 1e-12);
  EXPECT_NEAR(two[0].x(), 0, 1e-12);
  EXPECT_FALSE(circlesFromChord2({-1, 0}, {1, 0}, 1.0, 0.1, two));   // chord = diameter
  EXPECT_FALSE(circlesFromChord2({-1, 0}, {1, 0}, 50.0, 2.5, two));  // chord below the minimum
}

TEST(SphereModel, ThroughFourPointsAndRefit) {
  const Vector3d c0(1, 2, 3);
  const Vector3d p[4] = {c0 + Vector3d(2, 0, 0), c0 + Vector3d(0, 2, 0), c0 + Vector3d(0, 0, 2),
                         c0 + Vector3d(-2, 0, 0)};
  SphereModel s;
  ASSERT_TRUE(sphereFromPoints(p, s));
  EXPECT_LT((s.centre - c0).norm(), 1e-12);
  EXPECT_NEAR(s.radius, 2, 1e-12);
  EXPECT_NEAR(s.distance(c0 + Vector3d(0, 0, 5)), 3, 1e-12);
  EXPECT_NEAR(s.distance(c0), -2, 1e-12);
  const Vector3d flat[4] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};
  EXPECT_FALSE(sphereFromPoints(flat, s));
  std::vector<Vector3d> pts;
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j) {
      const double th = (i + 0.5) * wb::kPi / 10, ph = j * 2 * wb::kPi / 10;
      pts.push_back(c0 + 2 * Vector3d(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th)));
    }
  s = {c0 + Vector3d(0.2, -0.1, 0.3), 1.7};
  ASSERT_TRUE(refitSphere(pts, s));
  EXPECT_LT((s.centre - c0).norm(), 1e-6);
  EXPECT_NEAR(s.radius, 2, 1e-6);
}

TEST(CylinderModel, FromTwoOrientedPointsAndRefit) {
  // Axis z through (1, 1, .), radius 2: (3, 1, 5) with normal x and (1, 3, -3) with normal y.
  const Vector3d p[2] = {{3, 1, 5}, {1, 3, -3}}, n[2] = {{1, 0, 0}, {0, 1, 0}};
  CylinderModel c;
  ASSERT_TRUE(cylinderFromOrientedPair(p, n, c));
  EXPECT_NEAR(std::abs(c.direction.z()), 1, 1e-12);
  EXPECT_NEAR(c.radius, 2, 1e-12);
  EXPECT_NEAR(c.distance({1, 1, 100}), -2, 1e-12);
  EXPECT_NEAR(c.distance({1, 6, 0}), 3, 1e-12);
  const Vector3d parallel[2] = {{1, 0, 0}, {1, 0, 0}};
  EXPECT_FALSE(cylinderFromOrientedPair(p, parallel, c));
  // Refit on the near half of the surface from a start 0.2 mm and 1 degree off.
  std::vector<Vector3d> pts;
  for (int i = 0; i < 20; ++i)
    for (int j = 0; j <= 18; ++j) {
      const double a = j * 10 * wb::kDegToRad;
      pts.push_back({1 + 2 * std::cos(a), 1 + 2 * std::sin(a), i * 2.0});
    }
  c = {{1.2, 0.9, 0}, Vector3d(std::sin(wb::kDegToRad), 0, std::cos(wb::kDegToRad)), 2.3};
  const double rms = refitCylinder(pts, c, false);
  EXPECT_LT(rms, 1e-6);
  EXPECT_NEAR(c.radius, 2, 1e-6);
  EXPECT_NEAR(std::abs(c.direction.z()), 1, 1e-9);
  EXPECT_NEAR(c.distance({1, 1, 7}), -2, 1e-6);
}

TEST(ConeModel, DistanceTripleAndRefit) {
  // Apex 0, axis z, half-angle 45: (1, 0, 1) lies on it; (2, 0, 0) is sqrt(2) outside.
  Cone c{Vector3d::Zero(), Vector3d::UnitZ(), 45};
  EXPECT_NEAR(c.distance({1, 0, 1}), 0, 1e-12);
  EXPECT_NEAR(c.distance({2, 0, 0}), std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(c.distance({0, 0, -3}), 3, 1e-12);  // behind the apex: the distance to the apex
  // Three points of the 30-degree cone at apex (1, 2, 3) with their outward normals.
  const double h = 30 * wb::kDegToRad;
  const Vector3d apex(1, 2, 3);
  Vector3d p[3], n[3];
  for (int k = 0; k < 3; ++k) {
    const double a = k * 120 * wb::kDegToRad;
    const Vector3d radial(std::cos(a), std::sin(a), 0);
    p[k] = apex + 5 * (std::sin(h) * radial + std::cos(h) * Vector3d::UnitZ());
    n[k] = std::cos(h) * radial - std::sin(h) * Vector3d::UnitZ();
  }
  Cone t;
  ASSERT_TRUE(coneFromOrientedTriple(p, n, t));
  EXPECT_LT((t.apex - apex).norm(), 1e-9);
  EXPECT_NEAR(t.axis.z(), 1, 1e-9);
  EXPECT_NEAR(t.half_angle_deg, 30, 1e-9);
  std::vector<Vector3d> pts;
  for (int i = 1; i <= 10; ++i)
    for (int j = 0; j < 12; ++j) {
      const double a = j * 30 * wb::kDegToRad;
      pts.push_back(apex + i * (std::sin(h) * Vector3d(std::cos(a), std::sin(a), 0) + std::cos(h) * Vector3d::UnitZ()));
    }
  Cone start{apex + Vector3d(0.1, -0.1, 0.2), Vector3d(0.02, 0, 1).normalized(), 28};
  ASSERT_TRUE(refitCone(pts, start));
  EXPECT_LT((start.apex - apex).norm(), 1e-5);
  EXPECT_NEAR(start.half_angle_deg, 30, 1e-5);
}
