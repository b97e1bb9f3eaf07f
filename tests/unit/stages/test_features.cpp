// Normals of analytic surfaces (a tilted plane and a sphere) and the eigen solver behind them.
#include <Eigen/Geometry>

#include "algorithms/features/normals_stage.h"
#include "stage_test_util.h"

using namespace wbtest;
using nlohmann::json;

namespace {

// A 30 x 30 patch at spacing 0.5 of the plane through (0, 0, 100) with unit
// normal n0 = (1, 2, 5)/sqrt(30).
std::shared_ptr<wb::Cloud> tiltedPlane(Eigen::Vector3d& n0) {
  n0 = Eigen::Vector3d(1, 2, 5).normalized();
  const Eigen::Vector3d u = n0.unitOrthogonal(), v = n0.cross(u);
  std::vector<Eigen::Vector3f> pts;
  for (int i = 0; i < 30; ++i)
    for (int j = 0; j < 30; ++j)
      pts.push_back((Eigen::Vector3d(0, 0, 100) + 0.5 * (i - 15) * u + 0.5 * (j - 15) * v).cast<float>());
  return cloudOf(pts);
}

// 20000 points spread evenly (Fibonacci, about 0.5 mm apart) over a sphere of radius 20 about `centre`.
std::shared_ptr<wb::Cloud> sphere(const Eigen::Vector3d& centre) {
  std::vector<Eigen::Vector3f> pts;
  const int n = 20000;
  const double golden = M_PI * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < n; ++i) {
    const double z = 1.0 - 2.0 * (i + 0.5) / n, r = std::sqrt(1 - z * z), phi = golden * i;
    pts.push_back((centre + 20.0 * Eigen::Vector3d(r * std::cos(phi), r * std::sin(phi), z)).cast<float>());
  }
  return cloudOf(pts);
}

}  // namespace

class NormalMethods : public ::testing::TestWithParam<const char*> {};

TEST_P(NormalMethods, PlaneNormalsFaceTheViewpoint) {
  Eigen::Vector3d n0;
  auto c = tiltedPlane(n0);
  // The viewpoint (origin) is on the -n0 side: (0 - p0) . n0 = -100 * 5/sqrt30 < 0.
  for (const json& extra : {json{{"k", 10}}, json{{"radius_mm", 1.2}}}) {
    json params = {{"method", GetParam()}, {"viewpoint", {0, 0, 0}}};
    params.update(extra);
    const auto r = runStage("normals", params, *c);
    ASSERT_TRUE(r.produced);
    ASSERT_EQ(r.produced->size(), c->size());
    ASSERT_EQ(r.produced->normals.size(), c->size());
    ASSERT_EQ(r.scalar.size(), c->size());
    double worst = 0;
    for (std::size_t i = 0; i < c->size(); ++i) {
      EXPECT_EQ((*r.produced->points)[i].getVector3fMap(), (*c->points)[i].getVector3fMap());
      worst = std::max(worst, angleDeg(r.produced->normals[i].cast<double>(), -n0));
      EXPECT_LT(r.scalar[i], 1e-4);  // a plane has no curvature
    }
    EXPECT_LT(worst, 1.0) << extra.dump();
    // From the other side the normals flip.
    params["viewpoint"] = {0, 0, 1000};
    const auto flipped = runStage("normals", params, *c);
    EXPECT_LT(angleDeg(flipped.produced->normals[100].cast<double>(), n0), 1.0);
  }
}

TEST_P(NormalMethods, SphereNormalsAreRadial) {
  const Eigen::Vector3d centre(10, -5, 50);
  auto c = sphere(centre);
  // Viewpoint at the centre: every normal points inwards, -(p - centre)/20.
  const auto r = runStage("normals", {{"k", 12}, {"viewpoint", {10, -5, 50}}, {"method", GetParam()}}, *c);
  double worst = 0;
  for (std::size_t i = 0; i < c->size(); ++i) {
    const Eigen::Vector3d radial = ((*c->points)[i].getVector3fMap().cast<double>() - centre).normalized();
    worst = std::max(worst, angleDeg(r.produced->normals[i].cast<double>(), -radial));
  }
  EXPECT_LT(worst, 1.0);
  // Only the upper half as input: the produced cloud holds just those points.
  // Seen from high above, normals face outwards, except near the equator
  // where the viewpoint is below the tangent plane; and the rim's one-sided
  // neighbourhoods tilt. So compare above z = 54 (radial elevation > 11 deg).
  wb::Indices upper;
  for (std::size_t i = 0; i < c->size(); ++i)
    if ((*c->points)[i].z > 50) upper.push_back(int(i));
  const auto half = runStage("normals", {{"k", 12}, {"viewpoint", {10, -5, 1000}}, {"method", GetParam()}}, *c, &upper);
  ASSERT_EQ(half.produced->size(), upper.size());
  worst = 0;
  for (std::size_t k = 0; k < upper.size(); ++k) {
    if ((*c->points)[upper[k]].z < 54) continue;
    const Eigen::Vector3d radial = ((*c->points)[upper[k]].getVector3fMap().cast<double>() - centre).normalized();
    worst = std::max(worst, angleDeg(half.produced->normals[k].cast<double>(), radial));  // outwards, to the viewpoint
  }
  EXPECT_LT(worst, 1.0);
}

INSTANTIATE_TEST_SUITE_P(Both, NormalMethods, ::testing::Values("fast", "pcl"));

TEST(Normals, TooFewPointsIsInputError) {
  auto c = cloudOf(grid(4, 4, 1, 1.0f, Eigen::Vector3f::Zero()));
  EXPECT_NE(inputErrorOf("normals", {{"k", 30}}, *c)
                .find("test.pcd: normals: k = 30 needs at least 30 points, the "
                      "input has 16"),
            std::string::npos);
}

// The eigen solver behind the normals, on matrices built from known
// eigenpairs: R diag(l) R^T has eigenvalue l0 with eigenvector R e0.
TEST(Normals, SmallestEigenpairOfKnownMatrices) {
  const Eigen::Matrix3d R = (Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()) *
                             Eigen::AngleAxisd(-1.9, Eigen::Vector3d(-2, 0.5, 1).normalized()))
                                .toRotationMatrix();
  // A plane's neighbourhood (noise 0.03 mm across a patch 0.5 mm wide), a
  // curved one (the two smallest close), a spread one and one far from 1 in scale.
  const Eigen::Vector3d cases[] = {{9e-4, 0.021, 0.025}, {0.020, 0.0201, 0.5}, {0.2, 0.7, 1.0}, {3e-9, 2e-7, 5e-7}};
  for (const auto& l : cases) {
    SCOPED_TRACE(l.transpose());
    const Eigen::Matrix3d A = R * l.asDiagonal() * R.transpose();
    double value = -1;
    Eigen::Vector3d v;
    ASSERT_TRUE(wb::smallestEigenpair(A, value, v));
    EXPECT_NEAR(value, l[0], 1e-12 * l[2]);
    EXPECT_NEAR(v.norm(), 1.0, 1e-12);
    EXPECT_GT(std::abs(v.dot(R.col(0))), std::cos(1e-6));  // within 1e-6 rad, either sign
  }
  // A line (two smallest equal, 0): any unit vector across the line answers.
  const Eigen::Vector3d d = R.col(2);
  double value = -1;
  Eigen::Vector3d v;
  ASSERT_TRUE(wb::smallestEigenpair(d * d.transpose(), value, v));
  EXPECT_NEAR(value, 0.0, 1e-12);
  EXPECT_NEAR(v.dot(d), 0.0, 1e-9);
  EXPECT_NEAR(v.norm(), 1.0, 1e-12);
  // All neighbours at one place: no normal.
  EXPECT_FALSE(wb::smallestEigenpair(Eigen::Matrix3d::Zero(), value, v));
}
