// Pose conventions (DESIGN §3): hand-computed known values for every
// convention, round trips on the awkward orientations (identity, 180° turns,
// gimbal lock and its neighbourhood, quaternion sign flips), and refusals.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "algorithms/core/error.h"
#include "algorithms/core/math_constants.h"
#include "algorithms/core/pose_convention.h"

namespace {

using wb::kPi;
using wb::PoseConvention;

Eigen::Isometry3d pose(const Eigen::Matrix3d& R, const Eigen::Vector3d& t = {12.5, -300.25, 1024.125}) {
  Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
  p.linear() = R;
  p.translation() = t;
  return p;
}

Eigen::Matrix3d aa(double deg, Eigen::Vector3d axis) {
  return Eigen::AngleAxisd(deg * kPi / 180, axis.normalized()).toRotationMatrix();
}

void expectSameRotation(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b, double tol = 1e-12) {
  EXPECT_LT((a - b).cwiseAbs().maxCoeff(), tol) << "a=\n" << a << "\nb=\n" << b;
}

const PoseConvention kAll[] = {PoseConvention::Quaternion, PoseConvention::Kuka, PoseConvention::Rpy,
                               PoseConvention::UR, PoseConvention::Matrix};

// The awkward cases: identity, exact and near half turns, gimbal lock and near it.
std::vector<Eigen::Matrix3d> awkwardRotations() {
  std::vector<Eigen::Matrix3d> r = {Eigen::Matrix3d::Identity()};
  for (const Eigen::Vector3d& axis : {Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 1, 0), Eigen::Vector3d(0, 0, 1),
                                      Eigen::Vector3d(1, 1, 0), Eigen::Vector3d(1, -2, 3), Eigen::Vector3d(-1, 1, 1)}) {
    for (double deg : {180.0, -180.0, 179.9999, 179.999999999, 180.000001, 1e-9, 90.0, -90.0, 37.0})
      r.push_back(aa(deg, axis));
  }
  // Pitch (the y angle of Rz·Ry·Rx) at and around ±90°, with yaw and roll.
  for (double pitch : {90.0, -90.0, 89.9999, -89.9999, 89.999999999, -89.999999999, 90.0 - 1e-6})
    for (double z : {0.0, 30.0, -150.0, 180.0})
      for (double x : {0.0, 45.0, -120.0, 180.0})
        r.push_back((Eigen::AngleAxisd(z * kPi / 180, Eigen::Vector3d::UnitZ()) *
                     Eigen::AngleAxisd(pitch * kPi / 180, Eigen::Vector3d::UnitY()) *
                     Eigen::AngleAxisd(x * kPi / 180, Eigen::Vector3d::UnitX()))
                        .toRotationMatrix());
  std::mt19937 rng(8);
  std::normal_distribution<double> n;
  for (int i = 0; i < 200; ++i)
    r.push_back(Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)).normalized().toRotationMatrix());
  return r;
}

TEST(PoseConvention, NamesParseCaseInsensitivelyAndUnknownListsTheKnown) {
  EXPECT_EQ(wb::parsePoseConvention("quat", "x"), PoseConvention::Quaternion);
  EXPECT_EQ(wb::parsePoseConvention("ABB", "x"), PoseConvention::Quaternion);
  EXPECT_EQ(wb::parsePoseConvention("kuka", "x"), PoseConvention::Kuka);
  EXPECT_EQ(wb::parsePoseConvention("Fanuc", "x"), PoseConvention::Rpy);
  EXPECT_EQ(wb::parsePoseConvention("yaskawa", "x"), PoseConvention::Rpy);
  EXPECT_EQ(wb::parsePoseConvention("rpy", "x"), PoseConvention::Rpy);
  EXPECT_EQ(wb::parsePoseConvention("UR", "x"), PoseConvention::UR);
  EXPECT_EQ(wb::parsePoseConvention("matrix", "x"), PoseConvention::Matrix);
  try {
    wb::parsePoseConvention("euler", "poses.csv");
    FAIL();
  } catch (const wb::InputError& e) {
    EXPECT_STREQ(
        e.what(),
        "poses.csv: unknown pose convention 'euler' (known: quat, abb, kuka, fanuc, yaskawa, rpy, ur, matrix)");
  }
  EXPECT_EQ(wb::poseValueNames(PoseConvention::Kuka), (std::vector<std::string>{"x", "y", "z", "a", "b", "c"}));
  EXPECT_EQ(wb::poseValueNames(PoseConvention::Matrix).size(), 16u);
  EXPECT_EQ(wb::poseValueNames(PoseConvention::Matrix)[7], "m13");
  for (auto c : kAll) EXPECT_EQ(wb::poseValueNames(c).size(), wb::poseValueCount(c));
}

// Hand-computed: a +90° turn about Z sends X to Y and Y to -X.
TEST(PoseConvention, KukaA90IsPlus90AboutZ) {
  const auto p = wb::poseFromValues({1, 2, 3, 90, 0, 0}, PoseConvention::Kuka, "t");
  EXPECT_TRUE((p.linear() * Eigen::Vector3d::UnitX()).isApprox(Eigen::Vector3d::UnitY(), 1e-12));
  EXPECT_TRUE((p.linear() * Eigen::Vector3d::UnitY()).isApprox(-Eigen::Vector3d::UnitX(), 1e-12));
  EXPECT_EQ(p.translation(), Eigen::Vector3d(1, 2, 3));
}

TEST(PoseConvention, KukaBIsAboutYAndCAboutX) {
  // B = 90: Ry(90) sends Z to X.
  auto p = wb::poseFromValues({0, 0, 0, 0, 90, 0}, PoseConvention::Kuka, "t");
  EXPECT_TRUE((p.linear() * Eigen::Vector3d::UnitZ()).isApprox(Eigen::Vector3d::UnitX(), 1e-12));
  // C = 90: Rx(90) sends Y to Z.
  p = wb::poseFromValues({0, 0, 0, 0, 0, 90}, PoseConvention::Kuka, "t");
  EXPECT_TRUE((p.linear() * Eigen::Vector3d::UnitY()).isApprox(Eigen::Vector3d::UnitZ(), 1e-12));
}

// The order: A=90, C=90 is Rz(90)·Rx(90): Z -> Rx -> -Y -> Rz -> +X.
// (The other order, Rx(90)·Rz(90), would send Z to -Y.)
TEST(PoseConvention, KukaOrderIsRzRyRx) {
  const auto p = wb::poseFromValues({0, 0, 0, 90, 0, 90}, PoseConvention::Kuka, "t");
  EXPECT_TRUE((p.linear() * Eigen::Vector3d::UnitZ()).isApprox(Eigen::Vector3d::UnitX(), 1e-12));
  const auto v = wb::poseToValues(p, PoseConvention::Kuka);
  EXPECT_NEAR(v[3], 90, 1e-9);
  EXPECT_NEAR(v[4], 0, 1e-9);
  EXPECT_NEAR(v[5], 90, 1e-9);
}

TEST(PoseConvention, FanucW90IsPlus90AboutXAndColumnsAreXYZAngles) {
  const auto p = wb::poseFromValues({0, 0, 0, 90, 0, 0}, PoseConvention::Rpy, "t");
  EXPECT_TRUE((p.linear() * Eigen::Vector3d::UnitY()).isApprox(Eigen::Vector3d::UnitZ(), 1e-12));
  // W=90, R=90 is the same rotation as KUKA A=90, C=90 (R = Rz(R)·Ry(P)·Rx(W)).
  const auto q = wb::poseFromValues({0, 0, 0, 90, 0, 90}, PoseConvention::Rpy, "t");
  EXPECT_TRUE((q.linear() * Eigen::Vector3d::UnitZ()).isApprox(Eigen::Vector3d::UnitX(), 1e-12));
  const auto v = wb::poseToValues(q, PoseConvention::Rpy);
  EXPECT_NEAR(v[3], 90, 1e-9);
  EXPECT_NEAR(v[4], 0, 1e-9);
  EXPECT_NEAR(v[5], 90, 1e-9);
  // P = 30 alone: Ry(30) sends X to (cos 30, 0, -sin 30).
  const auto r = wb::poseFromValues({0, 0, 0, 0, 30, 0}, PoseConvention::Rpy, "t");
  EXPECT_TRUE((r.linear() * Eigen::Vector3d::UnitX()).isApprox(Eigen::Vector3d(std::sqrt(3) / 2, 0, -0.5), 1e-12));
}

TEST(PoseConvention, UrRotationVectorIsRadiansAndPositionMetres) {
  const auto p = wb::poseFromValues({0.1, -0.2, 0.3, 0, 0, kPi / 2}, PoseConvention::UR, "t");
  EXPECT_TRUE((p.linear() * Eigen::Vector3d::UnitX()).isApprox(Eigen::Vector3d::UnitY(), 1e-12));
  EXPECT_TRUE(p.translation().isApprox(Eigen::Vector3d(100, -200, 300), 1e-12));
  // Torch straight down: 180° about X is the rotation vector (π, 0, 0) up to sign.
  const auto v = wb::poseToValues(pose(aa(180, {1, 0, 0}), {500, 0, 250}), PoseConvention::UR);
  EXPECT_NEAR(std::abs(v[3]), kPi, 1e-12);
  EXPECT_NEAR(v[4], 0, 1e-12);
  EXPECT_NEAR(v[5], 0, 1e-12);
  EXPECT_NEAR(v[0], 0.5, 1e-15);
  EXPECT_NEAR(v[2], 0.25, 1e-15);
}

TEST(PoseConvention, QuaternionIsWxyzWithNonNegativeW) {
  const double h = std::sqrt(0.5);
  const auto p = wb::poseFromValues({0, 0, 0, h, 0, 0, h}, PoseConvention::Quaternion, "t");  // 90° about Z
  EXPECT_TRUE((p.linear() * Eigen::Vector3d::UnitX()).isApprox(Eigen::Vector3d::UnitY(), 1e-12));
  // The sign-flipped quaternion is the same rotation; values come back with qw >= 0.
  const auto m = wb::poseFromValues({0, 0, 0, -h, 0, 0, -h}, PoseConvention::Quaternion, "t");
  expectSameRotation(p.linear(), m.linear());
  const auto v = wb::poseToValues(m, PoseConvention::Quaternion);
  EXPECT_NEAR(v[3], h, 1e-12);
  EXPECT_NEAR(v[6], h, 1e-12);
  // At w = 0 (a half turn) the first non-zero of x, y, z is positive.
  const auto half = wb::poseToValues(pose(aa(180, {0, -1, 1})), PoseConvention::Quaternion);
  EXPECT_NEAR(half[3], 0, 1e-12);
  EXPECT_NEAR(half[4], 0, 1e-12);
  EXPECT_NEAR(half[5], h, 1e-12);
  EXPECT_NEAR(half[6], -h, 1e-12);
}

TEST(PoseConvention, MatrixIsRowMajorInMm) {
  std::vector<double> m = {0, -1, 0, 10, 1, 0, 0, 20, 0, 0, 1, 30, 0, 0, 0, 1};
  const auto p = wb::poseFromValues(m, PoseConvention::Matrix, "t");
  EXPECT_TRUE((p.linear() * Eigen::Vector3d::UnitX()).isApprox(Eigen::Vector3d::UnitY(), 1e-12));
  EXPECT_EQ(p.translation(), Eigen::Vector3d(10, 20, 30));
  EXPECT_EQ(wb::poseToValues(p, PoseConvention::Matrix), m);
}

TEST(PoseConvention, EveryConventionRoundTripsTheAwkwardRotations) {
  for (const auto& R : awkwardRotations()) {
    const auto p = pose(R);
    for (auto c : kAll) {
      const auto values = wb::poseToValues(p, c);
      const auto back = wb::poseFromValues(values, c, "t");
      EXPECT_LT(wb::rotationAngleBetweenDeg(R, back.linear()), 1e-9) << wb::poseConventionName(c) << "\n" << R;
      EXPECT_LT((back.translation() - p.translation()).norm(), 1e-9) << wb::poseConventionName(c);
    }
  }
}

TEST(PoseConvention, EulerAnglesStayInRangeAndGimbalLockPutsAllInX) {
  for (const auto& R : awkwardRotations()) {
    const auto k = wb::poseToValues(pose(R), PoseConvention::Kuka);
    EXPECT_GE(k[3], -180);
    EXPECT_LE(k[3], 180);
    EXPECT_GE(k[4], -90);
    EXPECT_LE(k[4], 90);
    EXPECT_GE(k[5], -180);
    EXPECT_LE(k[5], 180);
    const auto f = wb::poseToValues(pose(R), PoseConvention::Rpy);
    EXPECT_EQ(f[3], k[5]);  // W is the x angle, C in KUKA's order
    EXPECT_EQ(f[4], k[4]);
    EXPECT_EQ(f[5], k[3]);
  }
  // Exact lock: Rz(30)·Ry(90)·Rx(45) = Ry(90)·Rx(15); the z angle is 0 and x takes 15°.
  const Eigen::Matrix3d lock = (Eigen::AngleAxisd(30 * kPi / 180, Eigen::Vector3d::UnitZ()) *
                                Eigen::AngleAxisd(kPi / 2, Eigen::Vector3d::UnitY()) *
                                Eigen::AngleAxisd(45 * kPi / 180, Eigen::Vector3d::UnitX()))
                                   .toRotationMatrix();
  const auto k = wb::poseToValues(pose(lock), PoseConvention::Kuka);
  EXPECT_EQ(k[3], 0);
  EXPECT_NEAR(k[4], 90, 1e-6);
  EXPECT_NEAR(k[5], 15, 1e-6);
  // Near lock the angles are exact to rounding: B = 89.9999 comes back as given.
  const auto n = wb::poseToValues(wb::poseFromValues({0, 0, 0, 20, 89.9999, -35}, PoseConvention::Kuka, "t"),
                                  PoseConvention::Kuka);
  EXPECT_NEAR(n[3], 20, 1e-7);
  EXPECT_NEAR(n[4], 89.9999, 1e-9);
  EXPECT_NEAR(n[5], -35, 1e-7);
}

TEST(PoseConvention, RotationVectorAngleIsAtMostPiAndStableNear180) {
  for (const auto& R : awkwardRotations()) {
    const Eigen::Vector3d v = wb::rotationVectorRad(R);
    EXPECT_LE(v.norm(), kPi + 1e-12);
  }
  // 179.9999° about a skew axis: the vector is the axis times the angle.
  const Eigen::Vector3d axis = Eigen::Vector3d(1, -2, 3).normalized();
  const Eigen::Vector3d v = wb::rotationVectorRad(aa(179.9999, axis));
  EXPECT_NEAR(v.norm(), 179.9999 * kPi / 180, 1e-12);
  EXPECT_LT((v.normalized() - axis).norm(), 1e-9);
}

TEST(PoseConvention, BadValuesAreRefusedWithTheSource) {
  auto message = [](const std::vector<double>& v, PoseConvention c) {
    try {
      wb::poseFromValues(v, c, "robot.csv: line 4");
    } catch (const wb::InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message({1, 2, 3}, PoseConvention::Kuka), "robot.csv: line 4: a kuka pose has 6 values, got 3");
  EXPECT_EQ(message({0, 0, 0, 0, 0, 0, 0}, PoseConvention::Quaternion), "robot.csv: line 4: zero quaternion");
  EXPECT_NE(message({0, 0, 0, 2, 0, 0, 0}, PoseConvention::Quaternion).find("not unit length (norm 2"),
            std::string::npos);
  EXPECT_NE(message({0, 0, NAN, 0, 0, 0}, PoseConvention::Rpy).find("value 3 (z) is not a finite number"),
            std::string::npos);
  EXPECT_NE(message({1, 0, 0, 0, 0, 2, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}, PoseConvention::Matrix).find("not a rotation"),
            std::string::npos);
  EXPECT_NE(message({1, 0, 0, 0, 0, 1, 0, 0, 0, 0, -1, 0, 0, 0, 0, 1}, PoseConvention::Matrix).find("det -1"),
            std::string::npos);  // a mirror
  EXPECT_NE(message({1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 1, 1}, PoseConvention::Matrix).find("0 0 0 1"),
            std::string::npos);
}

// A hand-eye matrix printed with 4 decimals (seed 000, Eq. 19) is accepted and
// made exactly orthonormal.
TEST(PoseConvention, SlightlyOffMatricesAreReorthonormalised) {
  const std::vector<double> m = {0.9997, 0.0221,  -0.0051, -40.7215,  -0.0221, 0.9996, 0.0147, 115.4470,
                                 0.0054, -0.0146, 0.9999,  -126.3277, 0,       0,      0,      1};
  const auto p = wb::poseFromValues(m, PoseConvention::Matrix, "t");
  EXPECT_LT((p.linear().transpose() * p.linear() - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_NEAR(p.linear()(0, 1), 0.0221, 1e-3);
  EXPECT_NEAR(p.translation().y(), 115.4470, 1e-12);
}

}  // namespace
