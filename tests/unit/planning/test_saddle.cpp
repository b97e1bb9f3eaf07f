// Pipe intersections: the general curve against seed 001's Eqs. 4-7 (by
// hand: the paper's formula), the kinds, the refusals, and the planner on
// simulated scans against the simulator's truth.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "algorithms/core/error.h"
#include "algorithms/core/math_constants.h"
#include "algorithms/planning/pipe_intersection.h"
#include "algorithms/planning/saddle_planner.h"
#include "algorithms/planning/torch_frame.h"
#include "algorithms/planning/trajectory/saddle_curve.h"
#include "tests/unit/planning/saddle_test_util.h"

using Eigen::Vector3d;
using nlohmann::json;
using wb::PipeAxis;
using wb::PipeIntersection;
using wb::PipeKind;

namespace {

PipeAxis pipe(const Vector3d& p, const Vector3d& a, double r) { return {p, a.normalized(), r}; }

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const wb::InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(PipeIntersection, GeneralCurveIsSeed001OnTheOrthogonalCase) {
  // Eqs. 4-7 in the paper's frame (main pipe along y, branch along z), and
  // the same pipes moved by a rigid transform: the curve moves with them.
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(0.7, Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  T.translation() = Vector3d(120, -40, 600);
  for (const double r : {10.0, 30.0, 49.0, 50.0})
    for (const bool moved : {false, true}) {
      const Eigen::Isometry3d M = moved ? T : Eigen::Isometry3d::Identity();
      const PipeIntersection c(pipe(M * Vector3d(0, -30, 0), M.linear() * Vector3d::UnitY(), 50),
                               pipe(M * Vector3d(0, 0, 80), M.linear() * Vector3d::UnitZ(), r), M * Vector3d(0, 0, 100),
                               "test");
      EXPECT_EQ(c.kind(), PipeKind::Orthogonal);
      const wb::traj::SaddleModel paper{r, 50};
      const Eigen::Isometry3d F = c.frameTPaper();
      for (int k = 0; k < 360; ++k) {
        const double a = k * wb::kDegToRad;
        // The paper's point by hand: (r cos a, r sin a, sqrt(R^2 - r^2 cos^2 a)).
        const Vector3d eq(r * std::cos(a), r * std::sin(a), std::sqrt(50 * 50 - std::pow(r * std::cos(a), 2)));
        EXPECT_LT((F * wb::traj::saddlePoint(paper, a) - F * eq).norm(), 1e-9);
        // Moved or not, the paper's frame is the pipes' frame: x = the
        // common perpendicular, y = the main axis, z = the branch axis.
        // Equal radii touch at a = 0 and 180 deg, where the root's square
        // root turns rounding (1e-13 mm^2) into 1e-6 mm.
        const double tol = r < 50 ? 1e-9 : 1e-5;
        EXPECT_LT((c.point(a) - F * eq).norm(), tol) << "r " << r << " a " << k << " moved " << moved;
      }
      EXPECT_LT((F.linear().col(1).cross(M.linear() * Vector3d::UnitY())).norm(), 1e-12);
      EXPECT_LT((F.linear().col(2) - M.linear() * Vector3d::UnitZ()).norm(), 1e-12);
    }
}

TEST(PipeIntersection, EveryPointLiesOnBothPipesForEveryKind) {
  for (const double angle : {90.0, 60.0})
    for (const double e : {0.0, 12.0}) {
      const double t = angle * wb::kDegToRad;
      const Vector3d b(0, std::cos(t), std::sin(t));
      const PipeIntersection c(pipe(Vector3d(0, 5, 0), Vector3d::UnitY(), 50), pipe(Vector3d(e, 0, 0), b, 25),
                               Vector3d(e, 0, 0) + 100 * b, "test");
      EXPECT_NEAR(c.axisAngleDeg(), angle, 1e-9);
      EXPECT_NEAR(c.offsetMm(), e, 1e-9);
      const PipeKind want = angle == 90 ? (e == 0 ? PipeKind::Orthogonal : PipeKind::Offset)
                                        : (e == 0 ? PipeKind::Oblique : PipeKind::ObliqueOffset);
      EXPECT_EQ(c.kind(), want) << angle << " " << e;
      for (int k = 0; k < 720; ++k) {
        const Vector3d x = c.point(k * wb::kPi / 360);
        const Vector3d wm = x - Vector3d(0, 5, 0), wb_ = x - Vector3d(e, 0, 0);
        EXPECT_NEAR((wm - wm.dot(Vector3d::UnitY()) * Vector3d::UnitY()).norm(), 50, 1e-9);
        EXPECT_NEAR((wb_ - wb_.dot(b) * b).norm(), 25, 1e-9);
        EXPECT_GT(wb_.dot(b), 0);  // the outer sheet, where the branch leaves the main pipe
      }
    }
  // The tolerances decide the kind: 0.4 deg / 0.4 mm off stay orthogonal.
  const double t = 89.6 * wb::kDegToRad;
  const PipeIntersection near(pipe(Vector3d::Zero(), Vector3d::UnitY(), 50),
                              pipe(Vector3d(0.4, 0, 0), Vector3d(0, std::cos(t), std::sin(t)), 25), Vector3d(0, 0, 90),
                              "test");
  EXPECT_EQ(near.kind(), PipeKind::Orthogonal);
  EXPECT_EQ(near.kind({0.1, 0.5}), PipeKind::Oblique);
  EXPECT_EQ(near.kind({0.5, 0.1}), PipeKind::Offset);
  EXPECT_STREQ(wb::pipeKindName(PipeKind::ObliqueOffset), "oblique_offset");
}

TEST(PipeIntersection, EqualArcLengthAndClosestAngle) {
  const PipeIntersection c(pipe(Vector3d::Zero(), Vector3d::UnitY(), 50), pipe(Vector3d::Zero(), Vector3d::UnitZ(), 30),
                           Vector3d(0, 0, 90), "test");
  const auto phis = c.equalArcLengthAngles(400);
  const double step = c.length() / 400;
  for (std::size_t i = 0; i < phis.size(); ++i) {
    const double chord = (c.point(phis[(i + 1) % phis.size()]) - c.point(phis[i])).norm();
    EXPECT_NEAR(chord, step, 1e-3 * step);
  }
  for (int k = 0; k < 36; ++k) {
    const double a = (10 * k + 3) * wb::kDegToRad;
    const Vector3d off = 0.8 * (c.mainNormal(a) + c.branchNormal(a)).normalized();  // off the curve, across it
    EXPECT_NEAR(c.closestAngle(c.point(a) + off), a, 1e-6);
  }
}

TEST(PipeIntersection, RefusesWhatHasNoSaddle) {
  EXPECT_NE(errorOf([] {
              PipeIntersection(pipe(Vector3d::Zero(), Vector3d::UnitY(), 50),
                               pipe(Vector3d(0, 0, 10), Vector3d(0, 1, 0.01), 30), Vector3d(0, 0, 90), "a.pcd");
            }).find("parallel"),
            std::string::npos);
  const std::string larger = errorOf([] {
    PipeIntersection(pipe(Vector3d::Zero(), Vector3d::UnitY(), 30), pipe(Vector3d::Zero(), Vector3d::UnitZ(), 50),
                     Vector3d(0, 0, 90), "a.pcd");
  });
  EXPECT_NE(larger.find("a.pcd"), std::string::npos) << larger;
  EXPECT_NE(larger.find("smaller or equal"), std::string::npos) << larger;
  EXPECT_NE(errorOf([] {
              PipeIntersection(pipe(Vector3d::Zero(), Vector3d::UnitY(), 50),
                               pipe(Vector3d(25, 0, 0), Vector3d::UnitZ(), 30), Vector3d(25, 0, 90), "a.pcd");
            }).find("overhangs"),
            std::string::npos);
}

TEST(TorchFrame, BisectorOfASquareCornerAndTheFrameIsOrthonormal) {
  wb::SeamCorner c;
  ASSERT_TRUE(wb::seamCorner(Vector3d::UnitY(), Vector3d::UnitZ(), Vector3d::UnitX(), c));
  EXPECT_NEAR(c.opening_rad, wb::kPi / 2, 1e-12);
  const Vector3d a = wb::torchAxis(c, Vector3d::UnitY(), wb::kPi / 4, 0);
  EXPECT_LT((a - Vector3d(1, 0, 1).normalized()).norm(), 1e-12);
  const Eigen::Matrix3d R = wb::toolOrientation(a, Vector3d::UnitY()).toRotationMatrix();
  EXPECT_LT((R.transpose() * R - Eigen::Matrix3d::Identity()).norm(), 1e-12);
  EXPECT_LT((R.col(2) + a).norm(), 1e-12);
  EXPECT_LT((R.col(0) - Vector3d::UnitY()).norm(), 1e-12);
  EXPECT_FALSE(wb::seamCorner(Vector3d::UnitY(), Vector3d::UnitZ(), Vector3d::UnitZ(), c));  // parallel surfaces
}

// ---- the planner on simulated scans -------------------------------------------------------------------------------

TEST(SaddlePlanner, OrthogonalScanAgainstTruth) {
  const auto sc = wbtest::simulatePipe(90, 0, 50, 30, 0.03, 0.3, 1);
  wb::Progress progress;
  const auto r = wb::planSaddle(*sc.cloud, json::object(), {}, "pipe.pcd", progress);
  const auto e = wbtest::saddleErrors(r, sc.truth, json::object());
  wbtest::expectWithinIssue16Bounds(r, e, sc.truth);
  // Every pose: an orthonormal tool frame whose body stays outside both pipes.
  for (const auto& sp : r.poses) {
    const Eigen::Matrix3d R = sp.pose.q.toRotationMatrix();
    EXPECT_LT((R.transpose() * R - Eigen::Matrix3d::Identity()).norm(), 1e-9);
    EXPECT_LT((R.col(2) + sp.axis).norm(), 1e-9);
    for (double s = 0.5; s <= 30; s += 0.5) {
      const Vector3d x = sp.seam + s * sp.axis;
      EXPECT_GT(wbtest::truthDistance(sc.truth["pipes"][0], x), 0);
      EXPECT_GT(wbtest::truthDistance(sc.truth["pipes"][1], x), 0);
    }
  }
  // The weld closes on itself and runs on by the overlap (10 deg of the loop).
  const std::size_t loop = r.loop_poses;
  EXPECT_NEAR(double(r.poses.size() - loop) / double(loop), 10.0 / 360.0, 0.002);
  EXPECT_GT(r.poses.size(), loop);
  EXPECT_LT((r.poses[loop].pose.p - r.poses[0].pose.p).norm(), 1.0);
}

TEST(SaddlePlanner, Paper001OnlyOnTheOrthogonalKind) {
  const auto sc = wbtest::simulatePipe(70, 0, 50, 30, 0.03, 0.5, 2);
  wb::Progress progress;
  const std::string err = errorOf([&] { wb::planSaddle(*sc.cloud, {{"method", "paper001"}}, {}, "p.pcd", progress); });
  EXPECT_NE(err.find("orthogonal"), std::string::npos) << err;
  EXPECT_NE(err.find("oblique"), std::string::npos) << err;
  const auto ortho = wbtest::simulatePipe(90, 0, 50, 30, 0.03, 0.5, 2);
  const auto r = wb::planSaddle(*ortho.cloud, {{"method", "paper001"}}, {}, "p.pcd", progress);
  EXPECT_EQ(r.method, "paper001");
  EXPECT_LE(wbtest::saddleErrors(r, ortho.truth, {{"method", "paper001"}}).curve_rms_mm, 0.05);
}

TEST(SaddlePlanner, RefusesAScanWithOnePipe) {
  // One pipe: only the main pipe's points of a saddle scan.
  const auto sc = wbtest::simulatePipe(90, 0, 50, 30, 0.03, 0.5, 3);
  wb::Cloud main_only;
  for (std::size_t i = 0; i < sc.cloud->size(); ++i)
    if (sc.labels[i] == 0) main_only.points->push_back(sc.cloud->points->points[i]);
  wb::Progress progress;
  const std::string err = errorOf([&] { wb::planSaddle(main_only, json::object(), {}, "one.pcd", progress); });
  EXPECT_NE(err.find("one.pcd"), std::string::npos) << err;
  EXPECT_TRUE(err.find("one pipe") != std::string::npos || err.find("too few points") != std::string::npos) << err;
}

TEST(SaddlePlanner, RefusesABranchLargerThanTheMainPipe) {
  // By hand: a 30 mm pipe along y, and a 50 mm pipe along z ending on it.
  wb::Cloud c;
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(0, 1);
  for (int i = 0; i < 200000; ++i) {
    const double a = 2 * wb::kPi * u(rng);
    const Vector3d m(30 * std::cos(a), -100 + 200 * u(rng), 30 * std::sin(a));
    if (m.z() > 0 && m.x() * m.x() + m.y() * m.y() > 50 * 50)
      c.points->push_back({float(m.x()), float(m.y()), float(m.z())});
    const Vector3d b(50 * std::cos(a), 50 * std::sin(a), 100 * u(rng));
    if (b.x() * b.x() + b.z() * b.z() > 30 * 30 || b.z() > 30)
      c.points->push_back({float(b.x()), float(b.y()), float(b.z())});
  }
  wb::Progress progress;
  const std::string err = errorOf([&] { wb::planSaddle(c, json::object(), {}, "big.pcd", progress); });
  EXPECT_NE(err.find("big.pcd"), std::string::npos) << err;
  EXPECT_NE(err.find("smaller or equal"), std::string::npos) << err;
}
