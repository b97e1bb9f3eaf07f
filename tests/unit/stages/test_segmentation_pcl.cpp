// Our region growing, Euclidean clusters and FPFH against PCL's classes (the
// reference they reimplement) on a simulated T-joint scan voxelised at 1 mm:
// the same regions and clusters up to their order, and FPFH histograms equal
// to float rounding.
#include <pcl/PointIndices.h>
#include <pcl/features/fpfh.h>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/extract_clusters.h>
#include <pcl/segmentation/region_growing.h>

#include <algorithm>
#include <cmath>

#include "algorithms/features/fpfh.h"
#include "algorithms/features/normals_stage.h"
#include "algorithms/filters/voxel_grid_stage.h"
#include "algorithms/segmentation/cluster_labels.h"
#include "algorithms/simulation/scan_simulator.h"
#include "stage_test_util.h"

using namespace wbtest;
using nlohmann::json;

namespace {

struct Scan {
  std::shared_ptr<wb::Cloud> vox;
  wb::NormalsResult normals;
  pcl::PointCloud<pcl::Normal>::Ptr pcl_normals{new pcl::PointCloud<pcl::Normal>};
};

// A T-joint (plates, weld bead, table, noise) at 0.4 mm spacing voxelised at 1 mm.
const Scan& scan() {
  static const Scan s = [] {
    Scan sc;
    const wb::SimulatedScan sim = wb::simulate("tjoint", {{"seed", 3}, {"spacing_mm", 0.4}});
    sc.vox = wb::voxelGridFast(wb::InputPoints(*sim.cloud), 1.0, 0, wb::Progress::none());
    wb::NormalsOptions no;
    no.k = 30;
    sc.normals = wb::estimateNormals(wb::InputPoints(*sc.vox), no, wb::Progress::none());
    sc.pcl_normals->resize(sc.vox->size());
    for (std::size_t i = 0; i < sc.vox->size(); ++i) {
      (*sc.pcl_normals)[i].getNormalVector3fMap() = sc.normals.normals[i];
      (*sc.pcl_normals)[i].curvature = sc.normals.curvature[i];
    }
    return sc;
  }();
  return s;
}

std::vector<int> canonicalLabels(const wb::Cloud& cloud, std::vector<pcl::PointIndices> found) {
  std::vector<wb::Indices> clusters;
  for (auto& c : found) clusters.push_back(std::move(c.indices));
  wb::StageResult r;
  wb::labelClusters(wb::InputPoints(cloud), std::move(clusters), "clusters", r);
  return r.labels;
}

int labelCount(const std::vector<int>& labels) { return *std::max_element(labels.begin(), labels.end()) + 1; }

}  // namespace

TEST(SegmentationAgainstPcl, ScanIsLargeEnough) {
  // The comparisons below mean something only on a real scan's size.
  EXPECT_GT(scan().vox->size(), 20000u);
  EXPECT_EQ(scan().normals.invalid, 0u);
}

TEST(SegmentationAgainstPcl, RegionGrowingGivesPclsRegions) {
  const Scan& s = scan();
  pcl::RegionGrowing<pcl::PointXYZ, pcl::Normal> rg;
  rg.setInputCloud(s.vox->points);
  rg.setInputNormals(s.pcl_normals);
  rg.setSearchMethod(pcl::search::KdTree<pcl::PointXYZ>::Ptr(new pcl::search::KdTree<pcl::PointXYZ>(false)));
  rg.setNumberOfNeighbours(30);
  rg.setSmoothnessThreshold(float(3.0 * M_PI / 180.0));
  rg.setCurvatureThreshold(1.0f);
  rg.setMinClusterSize(50);
  std::vector<pcl::PointIndices> found;
  rg.extract(found);
  const std::vector<int> expected = canonicalLabels(*s.vox, found);
  ASSERT_GE(labelCount(expected), 2);  // at least the two plates

  // The stage estimates the same normals itself (k = 30, our grid).
  const auto r = runStage("region_growing",
                          {{"neighbours", 30}, {"smoothness_deg", 3.0}, {"curvature", 1.0}, {"min_size", 50}}, *s.vox);
  ASSERT_EQ(r.labels.size(), expected.size());
  std::size_t differ = 0;
  for (std::size_t i = 0; i < expected.size(); ++i) differ += r.labels[i] != expected[i];
  EXPECT_EQ(differ, 0u);
  EXPECT_EQ(r.model["regions"].size(), found.size());
}

TEST(SegmentationAgainstPcl, EuclideanClustersGivesPclsClusters) {
  const Scan& s = scan();
  for (const double tolerance : {1.2, 2.0, 5.0}) {
    pcl::EuclideanClusterExtraction<pcl::PointXYZ> ec;
    ec.setInputCloud(s.vox->points);
    ec.setSearchMethod(pcl::search::KdTree<pcl::PointXYZ>::Ptr(new pcl::search::KdTree<pcl::PointXYZ>(false)));
    ec.setClusterTolerance(tolerance);
    ec.setMinClusterSize(20);
    std::vector<pcl::PointIndices> found;
    ec.extract(found);
    const std::vector<int> expected = canonicalLabels(*s.vox, found);
    const auto r = runStage("euclidean_clusters", {{"tolerance_mm", tolerance}, {"min_size", 20}}, *s.vox);
    ASSERT_EQ(r.model["clusters"].size(), found.size()) << "tolerance " << tolerance;
    std::size_t differ = 0;
    for (std::size_t i = 0; i < expected.size(); ++i) differ += r.labels[i] != expected[i];
    EXPECT_EQ(differ, 0u) << "tolerance " << tolerance;
  }
}

// Our FPFH against pcl::FPFHEstimation on the same points and normals; returns
// how many entries are nonzero (so that a test can require real histograms).
std::size_t expectFpfhEqualsPcl(const wb::Cloud& cloud, const std::vector<Eigen::Vector3f>& normals, double radius) {
  pcl::PointCloud<pcl::Normal>::Ptr pn(new pcl::PointCloud<pcl::Normal>);
  for (const auto& n : normals) {
    pcl::Normal q;
    q.getNormalVector3fMap() = n;
    pn->push_back(q);
  }
  pcl::FPFHEstimation<pcl::PointXYZ, pcl::Normal, pcl::FPFHSignature33> fpfh;
  fpfh.setInputCloud(cloud.points);
  fpfh.setInputNormals(pn);
  fpfh.setSearchMethod(pcl::search::KdTree<pcl::PointXYZ>::Ptr(new pcl::search::KdTree<pcl::PointXYZ>(false)));
  fpfh.setRadiusSearch(radius);
  pcl::PointCloud<pcl::FPFHSignature33> expected;
  fpfh.compute(expected);
  wb::FpfhOptions opt;
  opt.radius_mm = radius;
  const wb::FpfhResult ours = wb::computeFpfh(wb::InputPoints(cloud), normals, opt, wb::Progress::none());
  EXPECT_EQ(ours.histograms.size(), expected.size());
  if (ours.histograms.size() != expected.size()) return 0;
  double max_diff = 0;
  std::size_t nonzero = 0;
  for (std::size_t i = 0; i < expected.size(); ++i)
    for (int b = 0; b < 33; ++b) {
      max_diff = std::max(max_diff, double(std::abs(ours.histograms[i][std::size_t(b)] - expected[i].histogram[b])));
      nonzero += expected[i].histogram[b] != 0;
    }
  // Entries are percentages; only the order of the weighted sums differs.
  EXPECT_LT(max_diff, 1e-3) << "radius " << radius;
  return nonzero;
}

TEST(SegmentationAgainstPcl, FpfhEqualsPcls) {
  const Scan& s = scan();
  // Every 4th point, so that PCL's part stays quick; radius 4 mm (about 40
  // neighbours) and seed 002's 1.70 mm (a few: most cells of the search grid empty).
  wb::Indices subset;
  for (std::size_t i = 0; i < s.vox->size(); i += 4) subset.push_back(int(i));
  const auto sub = s.vox->subset(subset);
  std::vector<Eigen::Vector3f> normals;
  for (const int i : subset) normals.push_back(s.normals.normals[std::size_t(i)]);
  for (const double radius : {4.0, 1.7}) {
    const std::size_t nonzero = expectFpfhEqualsPcl(*sub, normals, radius);
    EXPECT_GT(nonzero, sub->size() * 3) << "radius " << radius;
  }
}

// Two small bumpy patches 20 m apart searched with r = 1 mm: too many grid
// columns for the column table, so the search falls back to looking cells up
// among all occupied ones; the histograms must not change.
TEST(SegmentationAgainstPcl, FpfhEqualsPclsOnAWideSparseCloud) {
  wb::Cloud cloud;
  std::vector<Eigen::Vector3f> normals;
  for (const float offset : {0.0f, 20000.0f})
    for (int i = 0; i < 30; ++i)
      for (int j = 0; j < 30; ++j) {
        // z = 0.3 sin(x) cos(y): normal (-dz/dx, -dz/dy, 1), normalised.
        const float x = 0.3f * float(i), y = 0.3f * float(j);
        cloud.points->push_back(pcl::PointXYZ(x + offset, y + offset, 0.3f * std::sin(x) * std::cos(y)));
        normals.push_back(
            Eigen::Vector3f(-0.3f * std::cos(x) * std::cos(y), 0.3f * std::sin(x) * std::sin(y), 1.0f).normalized());
      }
  const std::size_t nonzero = expectFpfhEqualsPcl(cloud, normals, 1.0);
  EXPECT_GT(nonzero, cloud.size() * 3);
}
