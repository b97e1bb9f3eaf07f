// RANSAC plane (one and several in a row), Euclidean clusters and region
// growing with known answers.
#include "algorithms/segmentation/ransac_plane_stage.h"
#include "algorithms/simulation/scan_simulator.h"
#include "stage_test_util.h"

using namespace wbtest;
using nlohmann::json;

namespace {

// 14000 points of the plane n0 . p + d0 = 0 (n0 = (0.2, -0.3, 1) normalised,
// through (10, 20, 300)) with Gaussian noise of 0.05 mm along n0, and 6000
// (30 %) outliers uniform in a 120 x 120 x 60 mm box around the patch.
struct NoisyPlane {
  std::shared_ptr<wb::Cloud> cloud;
  Eigen::Vector3d n0;
  double d0 = 0;
  std::size_t plane_points = 14000;
};

NoisyPlane noisyPlane() {
  NoisyPlane np;
  np.n0 = Eigen::Vector3d(0.2, -0.3, 1).normalized();
  const Eigen::Vector3d p0(10, 20, 300), u = np.n0.unitOrthogonal(), v = np.n0.cross(u);
  np.d0 = -np.n0.dot(p0);
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> patch(-50, 50), box(-60, 60), along(-30, 30);
  std::normal_distribution<double> noise(0, 0.05);
  std::vector<Eigen::Vector3f> pts;
  for (std::size_t i = 0; i < np.plane_points; ++i)
    pts.push_back((p0 + patch(rng) * u + patch(rng) * v + noise(rng) * np.n0).cast<float>());
  for (int i = 0; i < 6000; ++i) pts.push_back((p0 + box(rng) * u + box(rng) * v + along(rng) * np.n0).cast<float>());
  np.cloud = cloudOf(pts, "plane.pcd");
  return np;
}

std::vector<double> planeOf(const wb::StageResult& r) { return r.model["plane"].get<std::vector<double>>(); }

}  // namespace

class RansacMethods : public ::testing::TestWithParam<const char*> {};

TEST_P(RansacMethods, NoisyTiltedPlaneWithOutliers) {
  const NoisyPlane np = noisyPlane();
  const std::size_t n = np.cloud->size();
  const json params = {{"distance_mm", 0.2}, {"max_iterations", 10000}, {"method", GetParam()}};
  const auto in = runStage("ransac_plane", params, *np.cloud);
  const auto plane = planeOf(in);
  ASSERT_EQ(plane.size(), 4u);
  // The viewpoint (origin) must be on the positive side: d0 < 0 here, so the
  // expected plane is (-n0, -d0).
  ASSERT_LT(np.d0, 0);
  const Eigen::Vector3d normal(plane[0], plane[1], plane[2]);
  EXPECT_NEAR(normal.norm(), 1.0, 1e-9);
  EXPECT_LT(angleDeg(normal, -np.n0), 0.5);
  EXPECT_NEAR(plane[3], -np.d0, 0.05);
  // Inliers: nearly all 14000 plane points (the band is 4 sigma) plus the few
  // outliers inside the 0.4 mm band (6000 * 0.4/60 = 40 expected).
  const std::size_t inliers = in.model["inliers"].get<std::size_t>();
  EXPECT_EQ(in.kept.size(), inliers);
  EXPECT_GE(inliers, 13950u);
  EXPECT_LE(inliers, 14100u);
  json keep_outliers = params;
  keep_outliers["keep"] = "outliers";
  const auto out = runStage("ransac_plane", keep_outliers, *np.cloud);
  EXPECT_EQ(out.kept.size(), n - inliers);
  EXPECT_EQ(out.model["inliers"].get<std::size_t>(), inliers);
  // Signed distances for every input point, against the truth.
  ASSERT_EQ(in.scalar.size(), n);
  EXPECT_EQ(in.scalar_name, "distance_mm");
  for (std::size_t i = 0; i < n; i += 97) {
    const double truth = -(np.n0.dot((*np.cloud->points)[i].getVector3fMap().cast<double>()) + np.d0);
    EXPECT_NEAR(in.scalar[i], truth, 0.05) << i;
  }
  // The same seed gives the same plane.
  EXPECT_EQ(planeOf(runStage("ransac_plane", params, *np.cloud)), plane);
}

TEST_P(RansacMethods, WorksOnAnInputSubset) {
  const NoisyPlane np = noisyPlane();
  wb::Indices odd;
  for (std::size_t i = 1; i < np.cloud->size(); i += 2) odd.push_back(int(i));
  const auto r = runStage("ransac_plane", {{"distance_mm", 0.2}, {"method", GetParam()}}, *np.cloud, &odd);
  const auto plane = planeOf(r);
  EXPECT_LT(angleDeg(Eigen::Vector3d(plane[0], plane[1], plane[2]), -np.n0), 0.5);
  EXPECT_EQ(r.scalar.size(), odd.size());
  for (int i : r.kept) EXPECT_EQ(i % 2, 1);
}

INSTANTIATE_TEST_SUITE_P(Both, RansacMethods, ::testing::Values("fast", "pcl"));

TEST(RansacPlane, SeveralPlanesInARowOnASimulatedTJoint) {
  // A simulated T-joint (0.03 mm range noise, 1 % outliers): the base plate's
  // top (z = 0), the rib's face (x = 0) and the table (z = -8) are planes of
  // the truth. Three planes in a row, threshold 0.2 mm (over 6 sigma).
  const wb::SimulatedScan scan = wb::simulate("tjoint", {{"seed", 7}, {"spacing_mm", 0.5}});
  const std::size_t n = scan.cloud->size();
  const json params = {{"distance_mm", 0.2}, {"max_models", 3}};
  const auto r = runStage("ransac_plane", params, *scan.cloud);
  ASSERT_TRUE(r.model.contains("planes"));
  ASSERT_EQ(r.model["planes"].size(), 3u);
  ASSERT_EQ(r.labels.size(), n);
  std::vector<bool> matched(3, false);
  std::size_t sum = 0;
  for (std::size_t k = 0; k < 3; ++k) {
    const json& pk = r.model["planes"][k];
    const auto fit = pk["plane"].get<std::vector<double>>();
    const Eigen::Vector3d nf(fit[0], fit[1], fit[2]);
    int which = -1;
    double offset = 1e9;
    for (int t = 0; t < 3; ++t) {
      const auto truth = scan.truth[t == 0   ? "base_plane"
                                    : t == 1 ? "rib_plane"
                                             : "table_plane"]
                             .get<std::vector<double>>();
      const Eigen::Vector3d nt(truth[0], truth[1], truth[2]);
      const double sign = nf.dot(nt) < 0 ? -1 : 1;  // either orientation
      // The base's top and the table are parallel: the nearer in offset.
      const double off = std::fabs(sign * fit[3] - truth[3]);
      if (angleDeg(sign * nf, nt) < 0.2 && off < offset) which = t, offset = off;
    }
    ASSERT_GE(which, 0) << pk.dump();
    EXPECT_FALSE(matched[std::size_t(which)]) << pk.dump();
    matched[std::size_t(which)] = true;
    EXPECT_LT(offset, 0.03) << pk.dump();  // one sigma of the noise
    // Each point labelled k lies within the threshold of plane k.
    std::size_t labelled = 0;
    for (std::size_t i = 0; i < n; ++i) {
      if (r.labels[i] != int(k)) continue;
      ++labelled;
      EXPECT_LE(std::fabs(nf.dot((*scan.cloud->points)[i].getVector3fMap().cast<double>()) + fit[3]), 0.2 + 1e-4);
    }
    EXPECT_EQ(pk["inliers"].get<std::size_t>(), labelled);
    sum += labelled;
  }
  // The mask holds every plane's points; the first plane is the one-plane run's.
  EXPECT_EQ(r.model["inliers"].get<std::size_t>(), sum);
  EXPECT_EQ(r.kept.size(), sum);
  const auto one = runStage("ransac_plane", {{"distance_mm", 0.2}}, *scan.cloud);
  EXPECT_EQ(planeOf(one), planeOf(r));
  EXPECT_EQ(r.model["planes"][0]["plane"].get<std::vector<double>>(), planeOf(one));
  EXPECT_FALSE(one.model.contains("planes"));
  EXPECT_TRUE(one.labels.empty());
  // Keeping the outliers leaves what no plane took.
  json out = params;
  out["keep"] = "outliers";
  EXPECT_EQ(runStage("ransac_plane", out, *scan.cloud).kept.size(), n - sum);
  // min_inliers above the third plane's count stops after two.
  json two = params;
  two["min_inliers"] = r.model["planes"][2]["inliers"].get<std::size_t>() + 1;
  EXPECT_EQ(runStage("ransac_plane", two, *scan.cloud).model["planes"].size(), 2u);
}

TEST(RansacPlane, BadInputsAreInputErrors) {
  auto two = cloudOf({{0, 0, 0}, {1, 0, 0}}, "two.pcd");
  EXPECT_NE(inputErrorOf("ransac_plane", json::object(), *two)
                .find("two.pcd: ransac_plane: needs at least 3 points, the input has 2"),
            std::string::npos);
  auto line = cloudOf(grid(50, 1, 1, 1.0f, Eigen::Vector3f::Zero()), "line.pcd");
  EXPECT_NE(inputErrorOf("ransac_plane", json::object(), *line)
                .find("line.pcd: ransac_plane: the input points are "
                      "collinear"),
            std::string::npos);
}

namespace {
// Blocks of 10 x 10 x L points at spacing 0.5, 20 mm apart along x, inserted
// as sizes 100, 300, 200 (so the stage has to sort them).
std::shared_ptr<wb::Cloud> threeBlobs() {
  std::vector<Eigen::Vector3f> pts;
  int slot = 0;
  for (int layers : {1, 3, 2}) {
    auto g = grid(10, 10, layers, 0.5f, Eigen::Vector3f(25.f * slot++, 0, 0));
    pts.insert(pts.end(), g.begin(), g.end());
  }
  return cloudOf(pts);
}
}  // namespace

TEST(EuclideanClusters, ThreeSeparatedBlobs) {
  auto c = threeBlobs();
  const auto r = runStage("euclidean_clusters", {{"tolerance_mm", 1.0}, {"min_size", 10}}, *c);
  const auto& clusters = r.model["clusters"];
  ASSERT_EQ(clusters.size(), 3u);
  EXPECT_EQ(clusters[0]["size"], 300);
  EXPECT_EQ(clusters[1]["size"], 200);
  EXPECT_EQ(clusters[2]["size"], 100);
  // The 300 block starts at x = 25: centroid (25 + 2.25, 2.25, 0.5).
  EXPECT_NEAR(clusters[0]["centroid"][0].get<double>(), 27.25, 1e-4);
  EXPECT_NEAR(clusters[0]["centroid"][2].get<double>(), 0.5, 1e-4);
  ASSERT_EQ(r.labels.size(), 600u);
  for (int i = 0; i < 100; ++i) EXPECT_EQ(r.labels[i], 2);
  for (int i = 100; i < 400; ++i) EXPECT_EQ(r.labels[i], 0);
  for (int i = 400; i < 600; ++i) EXPECT_EQ(r.labels[i], 1);
  EXPECT_EQ(r.kept, iota(0, 600));
  // Size limits drop whole clusters.
  const auto mid = runStage("euclidean_clusters", {{"tolerance_mm", 1.0}, {"min_size", 150}, {"max_size", 250}}, *c);
  EXPECT_EQ(mid.kept, iota(400, 600));
  EXPECT_EQ(mid.labels[0], -1);
  // A non-finite point joins no cluster and changes none.
  auto withNan = std::make_shared<wb::Cloud>(*c);
  withNan->points->push_back(pcl::PointXYZ(NAN, 0.f, 0.f));
  const auto rn = runStage("euclidean_clusters", {{"tolerance_mm", 1.0}, {"min_size", 1}}, *withNan);
  ASSERT_EQ(rn.model["clusters"].size(), 4u);
  EXPECT_EQ(rn.model["clusters"][0]["size"], 300);
  EXPECT_EQ(rn.model["clusters"][3]["size"], 1);
  EXPECT_EQ(rn.labels[600], 3);
  EXPECT_NE(inputErrorOf("euclidean_clusters", {{"min_size", 10}, {"max_size", 5}}, *c)
                .find("stage 'euclidean_clusters': min_size 10 is greater than max_size 5"),
            std::string::npos);
}

// Thousands of copies of one point join its cluster and change no other
// (issue 20: they made the pair tests quadratic). Sizes by hand: the blobs'
// 100, 300 and 200 points, 6000 copies of a point of the 300 blob, and 5000
// copies of a lone point 100 mm from everything (a cluster of its own).
TEST(EuclideanClusters, CoincidentCopiesJoinTheirCluster) {
  auto c = std::make_shared<wb::Cloud>(*threeBlobs());
  const pcl::PointXYZ inBlob = (*c->points)[150];
  for (int i = 0; i < 6000; ++i) c->points->push_back(inBlob);
  for (int i = 0; i < 5000; ++i) c->points->push_back(pcl::PointXYZ(-100.f, 0.f, 0.f));
  const auto r = runStage("euclidean_clusters", {{"tolerance_mm", 1.0}, {"min_size", 10}}, *c);
  const auto& clusters = r.model["clusters"];
  ASSERT_EQ(clusters.size(), 4u);
  EXPECT_EQ(clusters[0]["size"], 6300);
  EXPECT_EQ(clusters[1]["size"], 5000);
  EXPECT_EQ(clusters[2]["size"], 200);
  EXPECT_EQ(clusters[3]["size"], 100);
  for (std::size_t i = 600; i < 6600; ++i) ASSERT_EQ(r.labels[i], r.labels[150]) << i;
}

namespace {
// Two 60 x 60 planes at spacing 0.5 meeting at 90 deg along the y axis: the
// base z = 0 for x in [0.5, 30] (indices 0..3599) and the wall x = 0 for z in
// [0.5, 30] (indices 3600..7199).
std::shared_ptr<wb::Cloud> twoPlanes() {
  std::vector<Eigen::Vector3f> pts;
  for (int j = 0; j < 60; ++j)
    for (int i = 1; i <= 60; ++i) pts.emplace_back(0.5f * i, 0.5f * j, 0.f);
  for (int j = 0; j < 60; ++j)
    for (int k = 1; k <= 60; ++k) pts.emplace_back(0.f, 0.5f * j, 0.5f * k);
  return cloudOf(pts);
}

void expectTwoPlaneRegions(const wb::StageResult& r, std::size_t regions) {
  ASSERT_EQ(r.model["regions"].size(), regions) << r.model.dump();
  ASSERT_EQ(r.labels.size(), 7200u);
  // The two largest regions (ids 0 and 1) are the planes: every point more
  // than 3 mm from the edge belongs to its own plane's region.
  const int base = r.labels[0 * 60 + 30], wall = r.labels[3600 + 0 * 60 + 30];
  EXPECT_TRUE((base == 0 && wall == 1) || (base == 1 && wall == 0)) << base << " " << wall;
  for (int j = 0; j < 60; ++j)
    for (int i = 7; i <= 60; ++i) {
      EXPECT_EQ(r.labels[j * 60 + (i - 1)], base);
      EXPECT_EQ(r.labels[3600 + j * 60 + (i - 1)], wall);
    }
  for (std::size_t k = 2; k < regions; ++k) EXPECT_LE(r.model["regions"][k]["size"].get<int>(), 120);
}
}  // namespace

TEST(RegionGrowing, TwoPlanesAtRightAngles) {
  auto c = twoPlanes();
  // Seed 002's parameters, but min_size 100: the estimated normals turn
  // across the edge, and the points in the bend form thin strips along it,
  // one 60-point line each, which min_size 100 drops.
  json params = {{"neighbours", 30}, {"smoothness_deg", 3.0}, {"curvature", 1.0}, {"min_size", 100}};
  const auto r = runStage("region_growing", params, *c);
  expectTwoPlaneRegions(r, 2);
  EXPECT_EQ(r.diagnostics["normals"], "estimated");
  // With seed 002's min_size 50 the strips (at most two lines of the edge) stay, after the planes.
  params["min_size"] = 50;
  const auto r50 = runStage("region_growing", params, *c);
  ASSERT_GE(r50.model["regions"].size(), 2u);
  expectTwoPlaneRegions(r50, r50.model["regions"].size());
  // With the cloud's own (exact) normals there is no bend: two regions, every point in one.
  auto withNormals = std::make_shared<wb::Cloud>(*c);
  for (std::size_t i = 0; i < c->size(); ++i)
    withNormals->normals.push_back(i < 3600 ? Eigen::Vector3f::UnitZ() : Eigen::Vector3f::UnitX());
  const auto r2 = runStage("region_growing", params, *withNormals);
  expectTwoPlaneRegions(r2, 2);
  EXPECT_EQ(r2.kept.size(), 7200u);
  EXPECT_EQ(r2.model["regions"][0]["size"], 3600);
}
