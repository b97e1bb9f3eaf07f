// GridNeighbours against pcl::KdTreeFLANN (the reference): the same k-th
// distance and the same sorted distance list for every query, on a dense
// scan-like surface with outliers (edges and far points take the widening
// and far-outlier paths), a volume (the surface cell guess is wrong there),
// a subset of indices, duplicates, and fewer points than k.
#include <pcl/kdtree/kdtree_flann.h>

#include <random>

#include "algorithms/features/grid_neighbours.h"
#include "stage_test_util.h"

using namespace wbtest;

namespace {

// Checks every query of `grid` against FLANN over the same points.
void expectSameAsKdTree(const wb::Cloud& cloud, const wb::Indices* subset, int k) {
  const wb::GridNeighbours grid(*cloud.points, subset, k);
  pcl::KdTreeFLANN<pcl::PointXYZ> tree(true);
  if (subset)
    tree.setInputCloud(cloud.points, std::make_shared<wb::Indices>(*subset));
  else
    tree.setInputCloud(cloud.points);
  const std::size_t n = subset ? subset->size() : cloud.size();
  ASSERT_EQ(grid.size(), n);
  std::vector<std::vector<float>> got(n);
  std::vector<std::vector<int>> nbr(n);
  std::vector<int> visits(n, 0);
  wb::Progress none;
  grid.forEachPoint(none, [&](const wb::KnnAnswer& a, int) {
    ++visits[a.point];
    for (int q = 0; q < a.found; ++q) {
      got[a.point].push_back(a.d2(q));
      nbr[a.point].push_back(a.neighbour(q));
    }
    // The coordinates handed over are the neighbours'.
    for (int q = 0; q < a.found; ++q) {
      const auto& p = cloud.points->at(std::size_t(subset ? (*subset)[std::size_t(a.neighbour(q))] : a.neighbour(q)));
      if (p.x != a.x(q) || p.y != a.y(q) || p.z != a.z(q)) ++visits[a.point];  // counted as a failure below
    }
  });
  std::vector<int> idx;
  std::vector<float> d2;
  std::size_t mismatches = 0;
  for (std::size_t j = 0; j < n; ++j) {
    ASSERT_EQ(visits[j], 1) << "query " << j;
    const auto& q = cloud.points->at(std::size_t(subset ? (*subset)[j] : int(j)));
    const int found = tree.nearestKSearch(q, k, idx, d2);
    ASSERT_EQ(int(got[j].size()), found);
    std::sort(got[j].begin(), got[j].end());
    for (int i = 0; i < found; ++i)
      if (std::abs(got[j][std::size_t(i)] - d2[std::size_t(i)]) > 1e-5f * (1 + d2[std::size_t(i)])) {
        ++mismatches;
        ADD_FAILURE() << "query " << j << " neighbour " << i << ": grid " << got[j][std::size_t(i)] << " kd-tree "
                      << d2[std::size_t(i)];
        break;
      }
    if (mismatches > 5) return;
  }
}

}  // namespace

TEST(GridNeighbours, DenseSurfaceWithOutliersMatchesKdTree) {
  // Two plates at right angles (a T-joint's corner, 0.2 mm grid), noise, and
  // 1 % of the points scattered up to 40 mm away.
  std::mt19937 rng(7);
  std::normal_distribution<float> noise(0, 0.02f);
  std::uniform_real_distribution<float> far(-40, 80);
  std::vector<Eigen::Vector3f> pts;
  for (int i = 0; i < 200; ++i)
    for (int j = 0; j < 150; ++j) {
      pts.emplace_back(0.2f * i, 0.2f * j, noise(rng));
      if (i < 100) pts.emplace_back(20.0f + noise(rng), 0.2f * j, 0.2f * i + 0.1f);
    }
  const std::size_t surface = pts.size();
  for (std::size_t o = 0; o < surface / 100; ++o) pts.emplace_back(far(rng), far(rng), far(rng));
  const auto cloud = cloudOf(pts);
  for (int k : {1, 13, 31, 51}) {
    SCOPED_TRACE("k = " + std::to_string(k));
    expectSameAsKdTree(*cloud, nullptr, k);
  }
}

TEST(GridNeighbours, SmallClusterFarFromTheRestTakesTheFarPath) {
  // 20 points, 50 mm from a 3000-point plate: with k = 31 each of them needs
  // 11 of the plate's points, far outside its own cells' blocks.
  std::mt19937 rng(9);
  std::uniform_real_distribution<float> u(0, 1);
  std::vector<Eigen::Vector3f> pts;
  for (int i = 0; i < 60; ++i)
    for (int j = 0; j < 50; ++j) pts.emplace_back(0.2f * i, 0.2f * j, 0.01f * u(rng));
  for (int i = 0; i < 20; ++i) pts.emplace_back(5 + u(rng), 5 + u(rng), 50 + u(rng));
  const auto cloud = cloudOf(pts);
  expectSameAsKdTree(*cloud, nullptr, 31);
  const wb::GridNeighbours grid(*cloud->points, nullptr, 31);
  wb::Progress none;
  grid.forEachPoint(none, [](const wb::KnnAnswer&, int) {});
  EXPECT_GE(grid.widenedQueries(), 20u);
}

TEST(GridNeighbours, VolumeSubsetAndDuplicates) {
  std::mt19937 rng(8);
  std::uniform_real_distribution<float> u(-10, 10);
  std::vector<Eigen::Vector3f> pts;
  for (int i = 0; i < 20000; ++i) pts.emplace_back(u(rng), u(rng), u(rng));
  for (int i = 0; i < 200; ++i) pts.push_back(pts[std::size_t(i)]);  // exact duplicates
  const auto cloud = cloudOf(pts);
  expectSameAsKdTree(*cloud, nullptr, 20);
  wb::Indices every_third;
  for (int i = 0; i < int(pts.size()); i += 3) every_third.push_back(i);
  expectSameAsKdTree(*cloud, &every_third, 20);
}

// Many coincident points (invalid pixels at the origin, a point written
// thousands of times): every copy is visited once and answered exactly, and
// the copies beyond k are answered from a kept copy (issue 20: m copies cost
// m² distances before). The kd-tree is the reference.
TEST(GridNeighbours, ThousandsOfCoincidentPoints) {
  std::mt19937 rng(9);
  std::uniform_real_distribution<float> u(0, 50);
  std::vector<Eigen::Vector3f> pts;
  for (int i = 0; i < 20000; ++i) pts.emplace_back(u(rng), u(rng), 0.01f * u(rng));  // a plate
  for (int i = 0; i < 4000; ++i) pts.emplace_back(0, 0, 0);                          // invalid pixels
  for (int i = 0; i < 3000; ++i) pts.push_back(pts[17]);                             // one point, many times
  for (int i = 0; i < 25; ++i) pts.emplace_back(-0.0f, 0, 0);                        // -0 is the origin too
  for (int i = 0; i < 7; ++i) pts.push_back(pts[99]);                                // fewer copies than k
  const auto cloud = cloudOf(pts);
  expectSameAsKdTree(*cloud, nullptr, 10);
  wb::Indices half;
  for (int i = 0; i < int(pts.size()); i += 2) half.push_back(i);
  expectSameAsKdTree(*cloud, &half, 10);
  // Copies beyond k are answered from a kept copy: 4025 at the origin and
  // 3001 of point 17, k = 10 of each kept; 8 copies of point 99 (fewer than k) stay.
  const wb::GridNeighbours grid(*cloud->points, nullptr, 10);
  EXPECT_EQ(grid.coincidentCopies(), (4025u - 10u) + (3001u - 10u));
}

TEST(GridNeighbours, FewerPointsThanKAndOnePoint) {
  const auto few = cloudOf({{0, 0, 0}, {1, 0, 0}, {0, 2, 0}, {5, 5, 5}});
  const wb::GridNeighbours grid(*few->points, nullptr, 10);
  int calls = 0;
  wb::Progress none;
  grid.forEachPoint(none, [&](const wb::KnnAnswer& a, int) {
    ++calls;
    EXPECT_EQ(a.found, 4);  // all of them
    float sum = 0;
    for (int q = 0; q < a.found; ++q) sum += a.d2(q);
    if (a.point == 0) {
      EXPECT_FLOAT_EQ(sum, 0 + 1 + 4 + 75);  // hand computed: 1², 2², 3 x 5²
    }
  });
  EXPECT_EQ(calls, 4);
  const auto one = cloudOf({{3, 3, 3}});
  const wb::GridNeighbours single(*one->points, nullptr, 5);
  single.forEachPoint(none, [&](const wb::KnnAnswer& a, int) {
    EXPECT_EQ(a.found, 1);
    EXPECT_EQ(a.d2(0), 0.0f);
  });
}
