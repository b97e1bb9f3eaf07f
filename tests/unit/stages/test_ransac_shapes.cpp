// RANSAC line, circle, sphere and cylinder against shapes made by hand with
// Gaussian noise and uniform outliers (the truth is the shape they were made
// from), several models in a row, and degenerate inputs; RANSAC cone
// against the scan simulator's cone blocks (the truth is the simulator's).
#include "algorithms/segmentation/ransac_shape_stage.h"
#include "algorithms/simulation/scan_simulator.h"
#include "stage_test_util.h"

using namespace wbtest;
using nlohmann::json;

namespace {

Eigen::Vector3d v3(const json& j) {
  return Eigen::Vector3d(j[0].get<double>(), j[1].get<double>(), j[2].get<double>());
}

// Distance of point q from the line (p, unit d).
double lineDistance(const Eigen::Vector3d& q, const Eigen::Vector3d& p, const Eigen::Vector3d& d) {
  return (q - p).cross(d).norm();
}

// Adds `count` outliers uniform in the box centre +- half.
void addOutliers(std::vector<Eigen::Vector3f>& pts, int count, const Eigen::Vector3d& centre, double half,
                 std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-half, half);
  for (int i = 0; i < count; ++i) pts.push_back((centre + Eigen::Vector3d(u(rng), u(rng), u(rng))).cast<float>());
}

struct LineTruth {
  Eigen::Vector3d p, d;
};

// 3000 points on a segment of length 200 along d through p, noise sigma 0.1 mm normal to it.
void addLine(std::vector<Eigen::Vector3f>& pts, const LineTruth& t, std::mt19937& rng, int count = 3000) {
  std::uniform_real_distribution<double> along(-100, 100);
  std::normal_distribution<double> noise(0, 0.1);
  Eigen::Vector3d u = t.d.unitOrthogonal(), v = t.d.cross(u);
  for (int i = 0; i < count; ++i)
    pts.push_back((t.p + along(rng) * t.d + noise(rng) * u + noise(rng) * v).cast<float>());
}

}  // namespace

TEST(RansacLine, FindsANoisyLineAmongOutliers) {
  std::mt19937 rng(7);
  const LineTruth truth{Eigen::Vector3d(20, -30, 400), Eigen::Vector3d(1, 0.3, -0.2).normalized()};
  std::vector<Eigen::Vector3f> pts;
  addLine(pts, truth, rng);
  addOutliers(pts, 1500, truth.p, 120, rng);  // a third of the points
  const auto cloud = cloudOf(pts, "line.pcd");
  const auto r = runStage("ransac_line", {{"distance_mm", 0.5}}, *cloud);
  ASSERT_EQ(r.model["models"].size(), 1u);
  const json& m = r.model["models"][0];
  EXPECT_EQ(m["type"], "line");
  const Eigen::Vector3d d = v3(m["direction"]), p = v3(m["point"]);
  EXPECT_LT(std::min(angleDeg(d, truth.d), angleDeg(-d, truth.d)), 0.1);
  EXPECT_LT(lineDistance(truth.p, p, d), 0.05);
  // All 3000 line points lie within 0.5 mm (5 sigma); a few outliers fall in the 0.5 mm tube.
  const std::size_t inliers = m["inliers"].get<std::size_t>();
  EXPECT_GE(inliers, 2995u);
  EXPECT_LE(inliers, 3010u);
  EXPECT_EQ(r.kept.size(), inliers);
  // The segment spans the 200 mm the points were drawn on.
  EXPECT_NEAR(m["length_mm"].get<double>(), 200.0, 1.0);
  EXPECT_EQ(r.scalar.size(), pts.size());
  EXPECT_EQ(r.scalar_name, "distance_mm");
  EXPECT_TRUE(r.labels.empty());  // one model: the preview colours distances
  // The scalar is the distance to the fitted line.
  EXPECT_NEAR(r.scalar[0], lineDistance(pts[0].cast<double>(), p, d), 1e-3);
}

TEST(RansacLine, KeepOutliersKeepsTheRest) {
  std::mt19937 rng(8);
  const LineTruth truth{Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0, 1, 0)};
  std::vector<Eigen::Vector3f> pts;
  addLine(pts, truth, rng);
  addOutliers(pts, 1000, Eigen::Vector3d(0, 0, 50), 40, rng);  // all far from the line (z >= 10)
  const auto cloud = cloudOf(pts, "line.pcd");
  const auto r = runStage("ransac_line", {{"distance_mm", 0.5}, {"keep", "outliers"}}, *cloud);
  EXPECT_EQ(r.kept.size(), 1000u);
  EXPECT_EQ(r.kept.front(), 3000);
}

TEST(RansacLine, SeveralLinesInARowEachWithItsId) {
  // Seed 000's mesh bars as four parallel lines 50 mm apart, of 3000, 2600,
  // 2200 and 1800 points, with 800 outliers: four models, one per line.
  std::mt19937 rng(9);
  std::vector<LineTruth> truth;
  std::vector<Eigen::Vector3f> pts;
  const Eigen::Vector3d d = Eigen::Vector3d(1, 0.05, 0).normalized();
  for (int b = 0; b < 4; ++b) {
    truth.push_back({Eigen::Vector3d(0, 50.0 * b, 10), d});
    addLine(pts, truth.back(), rng, 3000 - 400 * b);
  }
  addOutliers(pts, 800, Eigen::Vector3d(0, 75, 40), 100, rng);
  const auto cloud = cloudOf(pts, "bars.pcd");
  const auto r = runStage("ransac_line", {{"distance_mm", 2.0}, {"max_models", 6}, {"min_inliers", 500}}, *cloud);
  ASSERT_EQ(r.model["models"].size(), 4u);  // the fifth would have < 500 inliers
  ASSERT_EQ(r.labels.size(), pts.size());
  std::vector<bool> matched(4, false);
  for (std::size_t k = 0; k < 4; ++k) {
    const json& m = r.model["models"][k];
    const Eigen::Vector3d p = v3(m["point"]), md = v3(m["direction"]);
    int which = -1;
    for (int b = 0; b < 4; ++b)
      if (lineDistance(truth[std::size_t(b)].p, p, md) < 0.1) which = b;
    ASSERT_GE(which, 0) << "model " << k << " matches no bar";
    EXPECT_FALSE(matched[std::size_t(which)]);
    matched[std::size_t(which)] = true;
    EXPECT_LT(std::min(angleDeg(md, d), angleDeg(-md, d)), 0.1);
    // Each bar's points carry this model's id.
    const std::size_t begin = std::size_t(which) == 0 ? 0 : std::size_t(3000 * which - 400 * (which - 1) * which / 2);
    EXPECT_EQ(r.labels[begin], int(k));
    const std::size_t size = std::size_t(3000 - 400 * which);
    EXPECT_GE(m["inliers"].get<std::size_t>(), size);
    EXPECT_LE(m["inliers"].get<std::size_t>(), size + 40);
  }
  // Largest first: the 3000-point bar is model 0.
  EXPECT_EQ(r.labels[0], 0);
  EXPECT_EQ(r.model["inliers"].get<std::size_t>(), r.kept.size());
}

TEST(RansacLine, TwoPointsGiveTheLineThroughThem) {
  const auto cloud = cloudOf({{0, 0, 0}, {3, 4, 0}}, "two.pcd");
  const auto r = runStage("ransac_line", {{"distance_mm", 0.1}, {"min_inliers", 1}}, *cloud);
  const json& m = r.model["models"][0];
  EXPECT_EQ(m["inliers"], 2);
  EXPECT_NEAR(m["length_mm"].get<double>(), 5.0, 1e-5);
  EXPECT_NEAR(std::fabs(v3(m["direction"]).dot(Eigen::Vector3d(0.6, 0.8, 0))), 1.0, 1e-6);
}

TEST(RansacSphere, CentreAndRadiusOfAVisibleCap) {
  // The upper half of a sphere of radius 25 at (100, -50, 400) (what a camera
  // above sees), noise 0.05 mm along the radius, 25 % outliers.
  std::mt19937 rng(11);
  const Eigen::Vector3d c(100, -50, 400);
  const double R = 25;
  std::normal_distribution<double> g(0, 1), noise(0, 0.05);
  std::vector<Eigen::Vector3f> pts;
  while (pts.size() < 6000) {
    Eigen::Vector3d u(g(rng), g(rng), g(rng));
    u.normalize();
    if (u.z() < 0) continue;
    pts.push_back((c + (R + noise(rng)) * u).cast<float>());
  }
  addOutliers(pts, 2000, c, 50, rng);
  const auto cloud = cloudOf(pts, "ball.pcd");
  const auto r = runStage("ransac_sphere", {{"distance_mm", 0.3}}, *cloud);
  const json& m = r.model["models"][0];
  EXPECT_EQ(m["type"], "sphere");
  EXPECT_LT((v3(m["centre"]) - c).norm(), 0.03);
  EXPECT_NEAR(m["radius_mm"].get<double>(), R, 0.03);
  EXPECT_GE(m["inliers"].get<std::size_t>(), 5990u);
  EXPECT_LE(m["inliers"].get<std::size_t>(), 6040u);
  EXPECT_LT(m["rms_mm"].get<double>(), 0.1);
}

TEST(RansacSphere, RadiusLimitsRejectOtherSpheres) {
  std::mt19937 rng(12);
  std::normal_distribution<double> g(0, 1);
  std::vector<Eigen::Vector3f> pts;
  for (int i = 0; i < 500; ++i) {
    Eigen::Vector3d u(g(rng), g(rng), g(rng));
    pts.push_back((20 * u.normalized()).cast<float>());
  }
  const auto cloud = cloudOf(pts, "ball.pcd");
  EXPECT_NE(inputErrorOf("ransac_sphere", {{"max_radius_mm", 5.0}}, *cloud)
                .find("ball.pcd: ransac_sphere: no sphere with a radius in [0, 5] mm fits the input points"),
            std::string::npos);
  EXPECT_NE(inputErrorOf("ransac_sphere", {{"min_radius_mm", 30.0}, {"max_radius_mm", 10.0}}, *cloud)
                .find("min_radius_mm 30 is greater than max_radius_mm 10"),
            std::string::npos);
}

TEST(RansacCylinder, AxisAndRadiusOfAHalfBarOverAPlate) {
  // The near half of a round bar (radius 6, axis along (1, 0.2, 0.1) through
  // (0, 0, 20)), noise 0.05 mm, lying over a plate z = 10 (a distractor) and
  // 10 % outliers. No normals in the cloud: the stage estimates them.
  std::mt19937 rng(13);
  const Eigen::Vector3d a = Eigen::Vector3d(1, 0.2, 0.1).normalized(), p0(0, 0, 20);
  const double R = 6;
  const Eigen::Vector3d u = (Eigen::Vector3d::UnitZ() - Eigen::Vector3d::UnitZ().dot(a) * a).normalized(),
                        v = a.cross(u);
  std::normal_distribution<double> noise(0, 0.05);
  std::vector<Eigen::Vector3f> pts;
  // A dense grid of the visible half (0.3 mm), as a scanner samples it.
  for (double t = -60; t <= 60; t += 0.3)
    for (double f = -90; f <= 90; f += 3) {
      const double rad = f * M_PI / 180;
      pts.push_back((p0 + t * a + (R + noise(rng)) * (std::cos(rad) * u + std::sin(rad) * v)).cast<float>());
    }
  const std::size_t bar = pts.size();
  for (double x = -60; x <= 60; x += 1.0)
    for (double y = -40; y <= 40; y += 1.0)
      if (std::fabs((Eigen::Vector3d(x, y, 10) - p0).cross(a).norm()) > R + 1) pts.emplace_back(x, y, 10);
  addOutliers(pts, int(pts.size() / 10), p0, 60, rng);
  const auto cloud = cloudOf(pts, "bar.pcd");
  const auto r =
      runStage("ransac_cylinder", {{"distance_mm", 0.3}, {"min_radius_mm", 2.0}, {"max_radius_mm", 20.0}}, *cloud);
  const json& m = r.model["models"][0];
  EXPECT_EQ(m["type"], "cylinder");
  const Eigen::Vector3d d = v3(m["direction"]);
  EXPECT_LT(std::min(angleDeg(d, a), angleDeg(-d, a)), 0.3);
  EXPECT_LT(lineDistance(p0, v3(m["point"]), d), 0.05);
  EXPECT_NEAR(m["radius_mm"].get<double>(), R, 0.03);
  EXPECT_GE(m["inliers"].get<std::size_t>(), bar - bar / 200);
  EXPECT_LE(m["inliers"].get<std::size_t>(), bar + bar / 50);
  EXPECT_NEAR(m["length_mm"].get<double>(), 120.0, 1.0);
}

TEST(RansacCircle, CentreNormalAndRadiusOfATiltedRing) {
  std::mt19937 rng(14);
  const Eigen::Vector3d c(-40, 25, 300), nrm = Eigen::Vector3d(0.3, -0.2, 1).normalized();
  const Eigen::Vector3d u = nrm.unitOrthogonal(), v = nrm.cross(u);
  const double R = 15;
  std::uniform_real_distribution<double> phi(0, 2 * M_PI);
  std::normal_distribution<double> noise(0, 0.03);
  std::vector<Eigen::Vector3f> pts;
  for (int i = 0; i < 2000; ++i) {
    const double f = phi(rng);
    pts.push_back((c + (R + noise(rng)) * (std::cos(f) * u + std::sin(f) * v) + noise(rng) * nrm).cast<float>());
  }
  addOutliers(pts, 1000, c, 30, rng);
  const auto cloud = cloudOf(pts, "ring.pcd");
  const auto r = runStage("ransac_circle", {{"distance_mm", 0.2}}, *cloud);
  const json& m = r.model["models"][0];
  EXPECT_EQ(m["type"], "circle");
  EXPECT_LT((v3(m["centre"]) - c).norm(), 0.02);
  EXPECT_NEAR(m["radius_mm"].get<double>(), R, 0.02);
  const Eigen::Vector3d mn = v3(m["normal"]);
  EXPECT_LT(std::min(angleDeg(mn, nrm), angleDeg(-mn, nrm)), 0.3);
  EXPECT_GE(m["inliers"].get<std::size_t>(), 1995u);
}

TEST(RansacShapes, DegenerateInputsSayWhy) {
  const auto two = cloudOf({{0, 0, 0}, {1, 0, 0}}, "two.pcd");
  EXPECT_NE(inputErrorOf("ransac_sphere", json::object(), *two)
                .find("two.pcd: ransac_sphere: needs at least 4 points, the input has 2"),
            std::string::npos);
  EXPECT_NE(inputErrorOf("ransac_circle", json::object(), *two)
                .find("two.pcd: ransac_circle: needs at least 3 points, the input has 2"),
            std::string::npos);
  EXPECT_NE(inputErrorOf("ransac_cylinder", json::object(), *two)
                .find("two.pcd: ransac_cylinder: needs at least 5 points, the input has 2"),
            std::string::npos);
  const auto one = cloudOf({{0, 0, 0}}, "one.pcd");
  EXPECT_NE(inputErrorOf("ransac_line", json::object(), *one).find("needs at least 2 points, the input has 1"),
            std::string::npos);
  const auto same = cloudOf({{5, 5, 5}, {5, 5, 5}, {5, 5, 5}}, "same.pcd");
  EXPECT_NE(
      inputErrorOf("ransac_line", json::object(), *same).find("same.pcd: ransac_line: the input points all coincide"),
      std::string::npos);

  std::vector<Eigen::Vector3f> line;
  for (int i = 0; i < 100; ++i) line.emplace_back(float(i), 2.0f * float(i), 0.0f);
  const auto collinear = cloudOf(line, "collinear.pcd");
  EXPECT_NE(inputErrorOf("ransac_sphere", json::object(), *collinear)
                .find("collinear.pcd: ransac_sphere: the input points are coplanar or collinear"),
            std::string::npos);
  EXPECT_NE(inputErrorOf("ransac_circle", json::object(), *collinear)
                .find("collinear.pcd: ransac_circle: the input points are collinear or coincident"),
            std::string::npos);
  const auto flat = cloudOf(grid(30, 30, 1, 1.0f, Eigen::Vector3f(0, 0, 0)), "flat.pcd");
  EXPECT_NE(inputErrorOf("ransac_sphere", json::object(), *flat)
                .find("flat.pcd: ransac_sphere: the input points are coplanar or collinear"),
            std::string::npos);
  EXPECT_NE(inputErrorOf("ransac_cylinder", json::object(), *flat)
                .find("flat.pcd: ransac_cylinder: the points' normals are parallel or undefined"),
            std::string::npos);
  // A threshold of 0 is out of the declared range (0, 1000].
  try {
    runStage("ransac_line", {{"distance_mm", 0.0}}, *collinear);
    ADD_FAILURE() << "no error for distance_mm 0";
  } catch (const wb::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("distance_mm"), std::string::npos) << e.what();
  }
}

namespace {

// Three cone blocks from the scan simulator, seen from above at 0.4 mm
// spacing with 0.03 mm range noise and 1 % outliers; the truth holds each
// cone's apex, axis (from the apex into the opening) and half-angle.
constexpr double kConeNoiseMm = 0.03;

struct ConeScan {
  std::shared_ptr<wb::Cloud> cloud;
  json truth;
};

const ConeScan& coneScan() {
  static const ConeScan scan = [] {
    wb::SimulatedScan s = wb::simulate(
        "cones", {{"seed", 4}, {"spacing_mm", 0.4}, {"noise_mm", kConeNoiseMm}, {"outlier_fraction", 0.01}});
    s.cloud->source = "cones.pcd";
    return ConeScan{s.cloud, s.truth};
  }();
  return scan;
}

// The crop a person draws around block k: within the block's radius less
// 1 mm of the true axis, from 2 mm behind the apex to 2 mm above the top
// face (the cone and the ring of the top face around it). `below_top`
// counts the points more than 0.1 mm (3 sigma) below the top face: the
// cone's own (and the odd outlier); `near_rim` those within 0.15 mm of
// the top face and 0.5 mm of the rim's circle, where the cone meets the face.
wb::Indices aroundBlock(int k, std::size_t* below_top = nullptr, std::size_t* near_rim = nullptr) {
  const json& c = coneScan().truth["cones"][std::size_t(k)];
  const Eigen::Vector3d apex = v3(c["apex"]), axis = v3(c["axis"]);
  const double r = c["radius_mm"].get<double>() - 1, depth = c["depth_mm"].get<double>();
  wb::Indices idx;
  std::size_t below = 0, rim = 0;
  const auto& pts = *coneScan().cloud->points;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const Eigen::Vector3d w = pts[i].getVector3fMap().cast<double>() - apex;
    const double h = w.dot(axis);
    if (h < -2 || h > depth + 2 || (w - h * axis).norm() > r) continue;
    idx.push_back(int(i));
    below += h < depth - 0.1;  // 3 sigma below the top face
    const double r_open = depth * std::tan(c["half_angle_deg"].get<double>() * M_PI / 180);
    rim += std::fabs(h - depth) < 0.15 && std::fabs((w - h * axis).norm() - r_open) < 0.5;
  }
  if (below_top) *below_top = below;
  if (near_rim) *near_rim = rim;
  return idx;
}

}  // namespace

TEST(RansacCone, ApexAxisAndHalfAngleOfEachSimulatedBlock) {
  // Bounds from the noise: a single point is off by 0.03 mm (1 sigma); a fit
  // over thousands of points must place the apex within 3 sigma (0.09 mm),
  // and tilt the axis and the wall by less than 3 sigma over the cone's
  // 12 mm opening radius (atan(0.09 / 12) = 0.43 deg).
  for (int k = 0; k < 3; ++k) {
    std::size_t cone_points = 0, rim_points = 0;
    const wb::Indices idx = aroundBlock(k, &cone_points, &rim_points);
    ASSERT_GT(cone_points, 1000u);
    const json& t = coneScan().truth["cones"][std::size_t(k)];
    const auto r = runStage("ransac_cone", {{"distance_mm", 5 * kConeNoiseMm}}, *coneScan().cloud, &idx);
    ASSERT_EQ(r.model["models"].size(), 1u);
    const json& m = r.model["models"][0];
    EXPECT_EQ(m["type"], "cone");
    EXPECT_LT((v3(m["apex"]) - v3(t["apex"])).norm(), 3 * kConeNoiseMm) << "block " << k;
    EXPECT_LT(angleDeg(v3(m["axis"]), v3(t["axis"])), 0.43) << "block " << k;  // same sense: into the opening
    EXPECT_NEAR(m["half_angle_deg"].get<double>(), t["half_angle_deg"].get<double>(), 0.43) << "block " << k;
    // The cone's points are its inliers: all but the few noisier than 5
    // sigma, plus at most the points at the rim (the cone's top and the top
    // face's inner edge lie within the band there).
    const std::size_t inliers = m["inliers"].get<std::size_t>();
    EXPECT_GE(inliers, cone_points * 99 / 100) << "block " << k;
    EXPECT_LE(inliers, cone_points + rim_points) << "block " << k;
    EXPECT_LT(m["rms_mm"].get<double>(), 2 * kConeNoiseMm);
    // Cut at the top face: depth_mm above the apex.
    EXPECT_NEAR(m["height_mm"].get<double>(), t["depth_mm"].get<double>(), 0.5);
    EXPECT_EQ(r.kept.size(), inliers);
    EXPECT_EQ(r.model["inliers"].get<std::size_t>(), inliers);
    EXPECT_EQ(r.scalar.size(), idx.size());
    EXPECT_EQ(r.scalar_name, "distance_mm");
  }
}

TEST(RansacCone, KeepOutliersKeepsTheTopFaceRing) {
  std::size_t cone_points = 0;
  const wb::Indices idx = aroundBlock(1, &cone_points);
  const auto in = runStage("ransac_cone", {{"distance_mm", 0.15}}, *coneScan().cloud, &idx);
  const auto out = runStage("ransac_cone", {{"distance_mm", 0.15}, {"keep", "outliers"}}, *coneScan().cloud, &idx);
  EXPECT_EQ(in.kept.size() + out.kept.size(), idx.size());
  // What is left is mostly the flat ring of the top face (and outliers).
  EXPECT_GE(out.kept.size(), (idx.size() - cone_points) * 95 / 100);
  EXPECT_LE(out.kept.size(), idx.size() - cone_points * 97 / 100);
}

TEST(RansacCone, ThreeBlocksInARowOnceTheTopFacesAreRemoved) {
  // The three top faces are one plane with more points than any cone (a wide
  // cone with a distant apex fits it as well as a plane): as with the mesh
  // bars, a RANSAC plane keeping its outliers removes it first.
  wb::Indices crops;
  for (int k = 0; k < 3; ++k) {
    const wb::Indices one = aroundBlock(k);
    crops.insert(crops.end(), one.begin(), one.end());
  }
  const wb::Indices idx =
      runStage("ransac_plane", {{"distance_mm", 0.15}, {"keep", "outliers"}}, *coneScan().cloud, &crops).kept;
  const auto r = runStage("ransac_cone", {{"distance_mm", 0.15}, {"max_models", 3}, {"max_iterations", 5000}},
                          *coneScan().cloud, &idx);
  ASSERT_EQ(r.model["models"].size(), 3u);
  ASSERT_EQ(r.labels.size(), idx.size());
  std::vector<bool> matched(3, false);
  for (const json& m : r.model["models"]) {
    int which = -1;
    for (int k = 0; k < 3; ++k)
      if ((v3(m["apex"]) - v3(coneScan().truth["cones"][std::size_t(k)]["apex"])).norm() < 3 * kConeNoiseMm) which = k;
    ASSERT_GE(which, 0) << m.dump();
    EXPECT_FALSE(matched[std::size_t(which)]);
    matched[std::size_t(which)] = true;
  }
}

TEST(RansacCone, BadInputSaysWhy) {
  const auto two = cloudOf({{0, 0, 0}, {1, 0, 0}}, "two.pcd");
  EXPECT_NE(inputErrorOf("ransac_cone", json::object(), *two)
                .find("two.pcd: ransac_cone: needs at least 6 points, the input has 2"),
            std::string::npos);
  const auto flat = cloudOf(grid(30, 30, 1, 1.0f, Eigen::Vector3f(0, 0, 0)), "flat.pcd");
  EXPECT_NE(inputErrorOf("ransac_cone", json::object(), *flat)
                .find("flat.pcd: ransac_cone: the points' normals do not meet in an apex"),
            std::string::npos);
  const std::string swapped =
      inputErrorOf("ransac_cone", {{"min_half_angle_deg", 50.0}, {"max_half_angle_deg", 40.0}}, *flat);
  EXPECT_NE(swapped.find("min_half_angle_deg 50 is greater than max_half_angle_deg 40"), std::string::npos) << swapped;
  // A 45 degree cone (apex at the origin, axis +z, 1 mm rings up to 10 mm)
  // with its exact normals in the cloud: every sample gives 45 degrees,
  // outside the allowed half-angles.
  std::vector<Eigen::Vector3f> cone;
  for (int h = 1; h <= 10; ++h)
    for (int a = 0; a < 72; ++a)
      cone.emplace_back(float(h * std::cos(a * 5 * M_PI / 180)), float(h * std::sin(a * 5 * M_PI / 180)), float(h));
  const auto cone45 = cloudOf(cone, "cone45.pcd");
  for (const auto& p : cone)
    cone45->normals.push_back((Eigen::Vector3f(p.x(), p.y(), 0).normalized() - Eigen::Vector3f::UnitZ()).normalized());
  const std::string narrow = inputErrorOf("ransac_cone", {{"max_half_angle_deg", 20.0}}, *cone45);
  EXPECT_NE(narrow.find("cone45.pcd: ransac_cone: no cone with a half-angle in [5, 20] deg"), std::string::npos)
      << narrow;
  // The same cone within the limits: apex, axis and angle as made.
  const auto r = runStage("ransac_cone", {{"distance_mm", 0.01}}, *cone45);
  const json& m = r.model["models"][0];
  EXPECT_LT(v3(m["apex"]).norm(), 1e-3);
  EXPECT_LT(angleDeg(v3(m["axis"]), Eigen::Vector3d::UnitZ()), 0.01);
  EXPECT_NEAR(m["half_angle_deg"].get<double>(), 45.0, 0.01);
  EXPECT_EQ(m["inliers"], 720);
  try {
    runStage("ransac_cone", {{"distance_mm", 0.0}}, *flat);
    ADD_FAILURE() << "no error for distance_mm 0";
  } catch (const wb::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("distance_mm"), std::string::npos) << e.what();
  }
}
