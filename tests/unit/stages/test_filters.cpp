// Pass-through, crop box, voxel grid and the two outlier filters on small
// hand-built clouds whose answers are counted by hand in the comments.
#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <set>

#include "algorithms/filters/voxel_grid_stage.h"
#include "stage_test_util.h"

using namespace wbtest;
using nlohmann::json;

namespace {

// 10 x 10 x 10 points at (i + 0.5, j + 0.5, k + 0.5), i, j, k in 0..9.
std::shared_ptr<wb::Cloud> unitGrid() { return cloudOf(grid(10, 10, 10, 1.0f, Eigen::Vector3f(0.5f, 0.5f, 0.5f))); }

json rowMajor(const Eigen::Matrix4d& m) {
  json j = json::array();
  for (int r = 0; r < 4; ++r) j.push_back({m(r, 0), m(r, 1), m(r, 2), m(r, 3)});
  return j;
}

}  // namespace

TEST(PassThrough, CountsOnAGrid) {
  auto c = unitGrid();
  // z in [2, 5]: the layers z = 2.5, 3.5, 4.5 -> 300 points.
  EXPECT_EQ(runStage("pass_through", {{"field", "z"}, {"min", 2}, {"max", 5}}, *c).kept.size(), 300u);
  EXPECT_EQ(runStage("pass_through", {{"field", "z"}, {"min", 2}, {"max", 5}, {"negative", true}}, *c).kept.size(),
            700u);
  // With an input subset (x < 5: 500 points), x in [3, 7] keeps x = 3.5, 4.5 -> 200.
  wb::Indices half;
  for (int i = 0; i < 1000; ++i)
    if ((*c->points)[i].x < 5) half.push_back(i);
  const auto r = runStage("pass_through", {{"field", "x"}, {"min", 3}, {"max", 7}}, *c, &half);
  ASSERT_EQ(r.kept.size(), 200u);
  for (int i : r.kept) EXPECT_TRUE((*c->points)[i].x == 3.5f || (*c->points)[i].x == 4.5f);
}

TEST(PassThrough, IntensityField) {
  auto c = unitGrid();
  for (const auto& p : *c->points) c->intensity.push_back(p.x * 10);  // 5, 15, ..., 95
  EXPECT_EQ(runStage("pass_through", {{"field", "intensity"}, {"min", 0}, {"max", 20}}, *c).kept.size(), 200u);
}

TEST(CropBox, AxisAlignedCounts) {
  auto c = unitGrid();
  // [0, 3]^3 holds coordinates 0.5, 1.5, 2.5 on each axis -> 27 points.
  EXPECT_EQ(runStage("crop_box", {{"min", {0, 0, 0}}, {"max", {3, 3, 3}}}, *c).kept.size(), 27u);
  EXPECT_EQ(runStage("crop_box", {{"min", {0, 0, 0}}, {"max", {3, 3, 3}}, {"negative", true}}, *c).kept.size(), 973u);
}

TEST(CropBox, RotatedPose) {
  auto c = unitGrid();
  // cloud_T_box: the box frame sits at (5, 5, 5), turned 45 deg about z, so its
  // x axis is (1, 1, 0)/sqrt2. With dx = x - 5, dy = y - 5 (half-integers) a
  // point has box coordinates u = (dx + dy)/sqrt2, v = (dy - dx)/sqrt2. The box
  // u in [0, 4.2/sqrt2], |v| <= 2.2/sqrt2, |w| <= 10 takes s = dx + dy in
  // {0..4} and d = dx - dy in {-2..2}; s and d are integers of opposite parity:
  // 3 even s x 2 odd d + 2 odd s x 3 even d = 12 per layer, 10 layers -> 120.
  Eigen::Matrix4d cloud_T_box = Eigen::Matrix4d::Identity();
  cloud_T_box.topLeftCorner<3, 3>() = Eigen::AngleAxisd(M_PI / 4, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  cloud_T_box.topRightCorner<3, 1>() = Eigen::Vector3d(5, 5, 5);
  const double s2 = std::sqrt(2.0);
  const json params = {
      {"min", {0, -2.2 / s2, -10}}, {"max", {4.2 / s2, 2.2 / s2, 10}}, {"pose", rowMajor(cloud_T_box)}};
  const auto r = runStage("crop_box", params, *c);
  EXPECT_EQ(r.kept.size(), 120u);
  for (int i : r.kept) {
    const auto& p = (*c->points)[i];
    EXPECT_GE(p.x - 5 + p.y - 5, -1e-4);  // on the box's +x side of its origin
  }
}

TEST(CropBox, BadBoxesAreInputErrors) {
  auto c = unitGrid();
  const auto msg = inputErrorOf("crop_box", {{"min", {0, 5, 0}}, {"max", {3, 3, 3}}}, *c);
  EXPECT_NE(msg.find("test recipe: stage 'crop_box': min [0, 5, 0] is greater than max [3, 3, 3] in y (5 > 3)"),
            std::string::npos)
      << msg;
  json skew = {{1, 0.5, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}};
  EXPECT_NE(inputErrorOf("crop_box", {{"pose", skew}}, *c).find("crop_box: key 'pose' is not a rigid transform"),
            std::string::npos);
}

// 8 x 8 x 8 points at spacing 0.25 starting at (-0.875, 0.125, 0.125): x spans
// two 1 mm voxels [-1, 0) and [0, 1), y and z span [0, 1) and [1, 2); each
// voxel holds 4^3 = 64 points whose centroid is the voxel centre.
std::shared_ptr<wb::Cloud> voxelTestCloud() {
  auto c = cloudOf(grid(8, 8, 8, 0.25f, Eigen::Vector3f(-0.875f, 0.125f, 0.125f)));
  for (const auto& p : *c->points) {
    c->intensity.push_back(p.x);                                                         // averages to the centroid's x
    c->rgb.push_back(p.y < 1 ? 0x0a0000u : 0xc80000u);                                   // red 10 or 200 by voxel
    c->normals.push_back(Eigen::Vector3f(p.z < 1 ? 1.f : 0.f, 0, p.z < 1 ? 0.f : 1.f));  // x or z by voxel
  }
  return c;
}

class VoxelGridMethods : public ::testing::TestWithParam<const char*> {};

TEST_P(VoxelGridMethods, CentroidsOfAKnownGrid) {
  auto c = voxelTestCloud();
  const auto r = runStage("voxel_grid", {{"leaf_mm", 1.0}, {"method", GetParam()}}, *c);
  ASSERT_TRUE(r.produced);
  const wb::Cloud& out = *r.produced;
  ASSERT_EQ(out.size(), 8u);
  ASSERT_EQ(out.intensity.size(), 8u);
  ASSERT_EQ(out.rgb.size(), 8u);
  ASSERT_EQ(out.normals.size(), 8u);
  // PCL's order: x fastest, then y, then z.
  int v = 0;
  for (float z : {0.5f, 1.5f})
    for (float y : {0.5f, 1.5f})
      for (float x : {-0.5f, 0.5f}) {
        const auto& p = (*out.points)[v];
        EXPECT_NEAR(p.x, x, 1e-5);
        EXPECT_NEAR(p.y, y, 1e-5);
        EXPECT_NEAR(p.z, z, 1e-5);
        EXPECT_NEAR(out.intensity[v], x, 1e-5);
        EXPECT_EQ(out.rgb[v], y < 1 ? 0x0a0000u : 0xc80000u);
        EXPECT_NEAR(out.normals[v].x(), z < 1 ? 1 : 0, 1e-6);
        EXPECT_NEAR(out.normals[v].z(), z < 1 ? 0 : 1, 1e-6);
        ++v;
      }
  // Only the points with z < 1 (256 of them, 4 voxels).
  wb::Indices low;
  for (std::size_t i = 0; i < c->size(); ++i)
    if ((*c->points)[i].z < 1) low.push_back(int(i));
  const auto r2 = runStage("voxel_grid", {{"leaf_mm", 1.0}, {"method", GetParam()}}, *c, &low);
  ASSERT_EQ(r2.produced->size(), 4u);
  for (const auto& p : *r2.produced->points) EXPECT_NEAR(p.z, 0.5, 1e-5);
  // min_points above 64 empties every voxel.
  EXPECT_EQ(runStage("voxel_grid", {{"leaf_mm", 1.0}, {"min_points", 65}, {"method", GetParam()}}, *c).pointsOut(), 0u);
}

INSTANTIATE_TEST_SUITE_P(Both, VoxelGridMethods, ::testing::Values("fast", "pcl"));

TEST(VoxelGrid, FastMatchesPclOnRandomPoints) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(-20.f, 20.f);
  std::vector<Eigen::Vector3f> pts;
  for (int i = 0; i < 20000; ++i) pts.emplace_back(u(rng), u(rng), 0.1f * u(rng) + 300);
  auto c = cloudOf(pts);
  const auto fast = runStage("voxel_grid", {{"leaf_mm", 1.5}, {"method", "fast"}}, *c);
  const auto pcl = runStage("voxel_grid", {{"leaf_mm", 1.5}, {"method", "pcl"}}, *c);
  ASSERT_EQ(fast.produced->size(), pcl.produced->size());
  for (std::size_t i = 0; i < fast.produced->size(); ++i)
    EXPECT_LT(((*fast.produced->points)[i].getVector3fMap() - (*pcl.produced->points)[i].getVector3fMap()).norm(),
              1e-3);
}

TEST(VoxelGrid, TooSmallLeafIsInputError) {
  auto c = cloudOf({{0, 0, 0}, {5000, 0, 0}});
  EXPECT_NE(inputErrorOf("voxel_grid", {{"leaf_mm", 0.001}}, *c).find("voxel_grid: leaf_mm 0.001 is too small"),
            std::string::npos);
}

namespace {
// The stage's preview, through the registry and the validator as runStage.
wb::StageResult previewStage(const json& params, const wb::Cloud& cloud, const wb::Indices* idx = nullptr) {
  const wb::Stage* stage = wb::builtinStages().find("voxel_grid");
  return stage->preview(wb::InputPoints(cloud, idx), wb::validateParams(stage->decl(), params, "test recipe"),
                        wb::Progress::none());
}

// The voxel (PCL's floor(p / leaf)) of a point, for comparing.
std::array<int, 3> voxelOf(const pcl::PointXYZ& p, float leaf) {
  return {int(std::floor(p.x / leaf)), int(std::floor(p.y / leaf)), int(std::floor(p.z / leaf))};
}
}  // namespace

TEST(VoxelGridPreview, OneRepresentativePerVoxelOfAKnownGrid) {
  auto c = voxelTestCloud();
  const auto r = previewStage({{"leaf_mm", 1.0}}, *c);
  EXPECT_TRUE(r.preview_only);
  EXPECT_FALSE(r.produced);
  // 8 voxels (see voxelTestCloud); the first point met in each, in input order.
  ASSERT_EQ(r.kept.size(), 8u);
  EXPECT_EQ(r.pointsOut(), 8u);
  EXPECT_TRUE(std::is_sorted(r.kept.begin(), r.kept.end()));
  std::set<std::array<int, 3>> voxels;
  for (int i : r.kept) voxels.insert(voxelOf((*c->points)[i], 1.0f));
  EXPECT_EQ(voxels.size(), 8u);
  EXPECT_EQ(r.kept.front(), 0);  // the first point opens the first voxel
  // The grid is x fastest: point 4 (x = 0.125) is the first of the x in [0, 1) voxel.
  EXPECT_EQ(r.kept[1], 4);
  // The z < 1 half: 4 voxels; representatives are cloud indices from the list.
  wb::Indices upper;
  for (std::size_t i = 0; i < c->size(); ++i)
    if ((*c->points)[i].z >= 1) upper.push_back(int(i));
  const auto r2 = previewStage({{"leaf_mm", 1.0}}, *c, &upper);
  ASSERT_EQ(r2.kept.size(), 4u);
  EXPECT_EQ(r2.kept.front(), upper.front());
  for (int i : r2.kept) EXPECT_GE((*c->points)[i].z, 1.0f);
  EXPECT_EQ(previewStage({{"leaf_mm", 1.0}, {"min_points", 64}}, *c).kept.size(), 8u);
  EXPECT_EQ(previewStage({{"leaf_mm", 1.0}, {"min_points", 65}}, *c).kept.size(), 0u);
}

TEST(VoxelGridPreview, MinPointsPicksThePointThatReachesIt) {
  // Voxel A = [0,1)^3 gets points 0, 2, 4 (interleaved with B), voxel B = [5,6) x [0,1)^2
  // gets 1 and 3, voxel C = [9,10) x [0,1)^2 only 5.
  auto c = cloudOf({{0.1f, 0.1f, 0.1f},
                    {5.5f, 0.5f, 0.5f},
                    {0.9f, 0.2f, 0.3f},
                    {5.1f, 0.9f, 0.1f},
                    {0.5f, 0.5f, 0.5f},
                    {9.5f, 0.5f, 0.5f}});
  EXPECT_EQ(previewStage({{"leaf_mm", 1.0}, {"min_points", 1}}, *c).kept, wb::Indices({0, 1, 5}));
  EXPECT_EQ(previewStage({{"leaf_mm", 1.0}, {"min_points", 2}}, *c).kept, wb::Indices({2, 3}));
  EXPECT_EQ(previewStage({{"leaf_mm", 1.0}, {"min_points", 3}}, *c).kept, wb::Indices({4}));
  EXPECT_EQ(previewStage({{"leaf_mm", 1.0}, {"min_points", 4}}, *c).kept, wb::Indices());
  // Negative coordinates floor down: -0.5 is in voxel -1, 0.5 in voxel 0.
  auto d = cloudOf({{-0.5f, 0, 0}, {0.5f, 0, 0}, {-0.25f, 0, 0}});
  EXPECT_EQ(previewStage({{"leaf_mm", 1.0}}, *d).kept, wb::Indices({0, 1}));
}

TEST(VoxelGridPreview, SameVoxelsAsPclOnRandomPoints) {
  // Enough points and voxels (about 27 000) for the preview's tables to grow.
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> u(-20.f, 20.f);
  std::vector<Eigen::Vector3f> pts;
  for (int i = 0; i < 60000; ++i) pts.emplace_back(u(rng), u(rng), 0.2f * u(rng) - 150);
  auto c = cloudOf(pts);
  for (int min_points : {1, 3}) {
    const auto pcl = runStage("voxel_grid", {{"leaf_mm", 0.5}, {"min_points", min_points}, {"method", "pcl"}}, *c);
    const auto preview = previewStage({{"leaf_mm", 0.5}, {"min_points", min_points}}, *c);
    ASSERT_EQ(preview.kept.size(), pcl.produced->size()) << "min_points " << min_points;
    EXPECT_TRUE(std::is_sorted(preview.kept.begin(), preview.kept.end()));
    // Every PCL centroid lies in the voxel of exactly one representative.
    std::set<std::array<int, 3>> voxels;
    for (int i : preview.kept) voxels.insert(voxelOf((*c->points)[i], 0.5f));
    EXPECT_EQ(voxels.size(), preview.kept.size());
    for (const auto& p : *pcl.produced->points) EXPECT_EQ(voxels.count(voxelOf(p, 0.5f)), 1u);
  }
}

TEST(VoxelGridPreview, TooSmallLeafIsInputError) {
  auto c = cloudOf({{0, 0, 0}, {5000, 0, 0}});
  try {
    previewStage({{"leaf_mm", 0.001}}, *c);
    FAIL() << "no error";
  } catch (const wb::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("test.pcd: voxel_grid: leaf_mm 0.001 is too small for a coordinate of 5000"),
              std::string::npos)
        << e.what();
  }
}

namespace {
// A 20 x 20 grid at spacing 1 in z = 0 (indices 0..399) and 5 isolated points
// at least 50 mm from it and from each other (indices 400..404).
std::shared_ptr<wb::Cloud> gridWithOutliers() {
  auto pts = grid(20, 20, 1, 1.0f, Eigen::Vector3f(0, 0, 0));
  for (int i = 0; i < 5; ++i) pts.emplace_back(-60.f + 60.f * i, 80.f, 50.f + 40.f * i);
  return cloudOf(pts);
}
}  // namespace

class OutlierMethods : public ::testing::TestWithParam<const char*> {};

TEST_P(OutlierMethods, StatisticalRemovesPlantedOutliers) {
  auto c = gridWithOutliers();
  // Grid points' mean distance to 8 neighbours is 1.2 (interior) to 1.8 (corners);
  // the outliers' is over 50, far above mean + 1 stddev (about 1.9 + 5.3).
  const auto r = runStage("statistical_outlier", {{"k", 8}, {"std_mul", 1.0}, {"method", GetParam()}}, *c);
  EXPECT_EQ(r.kept, iota(0, 400));
}

TEST_P(OutlierMethods, RadiusRemovesPlantedOutliers) {
  auto c = gridWithOutliers();
  // Within 1.5 mm a grid corner has 3 other points (1, 1, sqrt2), an interior point 8; outliers none.
  const auto r = runStage("radius_outlier", {{"radius_mm", 1.5}, {"min_neighbors", 3}, {"method", GetParam()}}, *c);
  EXPECT_EQ(r.kept, iota(0, 400));
  // Asking for 4 drops the 4 corners too.
  const auto r4 = runStage("radius_outlier", {{"radius_mm", 1.5}, {"min_neighbors", 4}, {"method", GetParam()}}, *c);
  EXPECT_EQ(r4.kept.size(), 396u);
}

TEST_P(OutlierMethods, NeighboursComeFromTheInputOnly) {
  // A tight cluster of 20 points far away; the input holds the grid and only
  // one of the cluster's points, which is therefore isolated and removed.
  auto pts = grid(20, 20, 1, 1.0f, Eigen::Vector3f(0, 0, 0));
  for (int i = 0; i < 20; ++i) pts.emplace_back(200.f + 0.1f * i, 0.f, 0.f);
  auto c = cloudOf(pts);
  wb::Indices idx = iota(0, 401);
  EXPECT_EQ(runStage("statistical_outlier", {{"k", 8}, {"std_mul", 1.0}, {"method", GetParam()}}, *c, &idx).kept,
            iota(0, 400));
  EXPECT_EQ(
      runStage("radius_outlier", {{"radius_mm", 1.5}, {"min_neighbors", 3}, {"method", GetParam()}}, *c, &idx).kept,
      iota(0, 400));
}

INSTANTIATE_TEST_SUITE_P(Both, OutlierMethods, ::testing::Values("fast", "pcl"));

TEST(Outliers, ScalarsForTheHistogram) {
  auto c = gridWithOutliers();
  const auto sor = runStage("statistical_outlier", {{"k", 4}}, *c);
  ASSERT_EQ(sor.scalar.size(), c->size());
  EXPECT_EQ(sor.scalar_name, "mean_distance_mm");
  EXPECT_NEAR(sor.scalar[10 * 20 + 10], 1.0, 1e-5);  // an interior point: 4 neighbours at 1 mm
  const auto ror = runStage("radius_outlier", {{"radius_mm", 1.5}, {"min_neighbors", 6}}, *c);
  ASSERT_EQ(ror.scalar.size(), c->size());
  EXPECT_NEAR(ror.scalar[10 * 20 + 10], std::sqrt(2.0), 1e-5);  // the 6th neighbour is a diagonal one
}

TEST(Outliers, TooFewPointsAreInputErrors) {
  auto c = cloudOf(grid(3, 1, 1, 1.0f, Eigen::Vector3f::Zero()));
  EXPECT_NE(inputErrorOf("statistical_outlier", {{"k", 8}}, *c)
                .find("test.pcd: statistical_outlier: k = 8 needs at least 9 points, the input has 3"),
            std::string::npos);
  EXPECT_NE(inputErrorOf("radius_outlier", {{"min_neighbors", 12}}, *c).find("needs at least 13 points"),
            std::string::npos);
}
