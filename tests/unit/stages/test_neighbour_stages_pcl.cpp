// The three stages that ask every point for its neighbours, against PCL's own
// classes (the reference) on a simulated T-joint scan with outliers: the same
// points kept by statistical and radius outlier removal, normals within 1 deg.
// The scan is coarse (0.4 mm, about 1e5 points) so that PCL answers in a second.
#include <pcl/features/normal_3d.h>
#include <pcl/filters/radius_outlier_removal.h>
#include <pcl/filters/statistical_outlier_removal.h>
#include <pcl/search/kdtree.h>

#include "algorithms/features/normals_stage.h"
#include "algorithms/simulation/scan_simulator.h"
#include "stage_test_util.h"

using namespace wbtest;

namespace {

const wb::Cloud& scan() {
  static const wb::SimulatedScan s = wb::simulate("tjoint", {{"seed", 4}, {"spacing_mm", 0.4}});
  return *s.cloud;
}

}  // namespace

TEST(NeighbourStagesAgainstPcl, StatisticalOutlierKeepsTheSamePoints) {
  const wb::Cloud& c = scan();
  ASSERT_GT(c.size(), 50000u);
  for (const auto& [k, std_mul] : {std::pair<int, double>{50, 1.0}, {8, 0.5}}) {
    SCOPED_TRACE("k = " + std::to_string(k));
    pcl::StatisticalOutlierRemoval<pcl::PointXYZ> sor;
    sor.setInputCloud(c.points);
    sor.setMeanK(k);
    sor.setStddevMulThresh(std_mul);
    pcl::Indices expected;
    sor.filter(expected);
    ASSERT_LT(expected.size(), c.size());  // the scan's outliers are there to be removed
    EXPECT_EQ(runStage("statistical_outlier", {{"k", k}, {"std_mul", std_mul}}, c).kept, expected);
  }
}

TEST(NeighbourStagesAgainstPcl, RadiusOutlierKeepsTheSamePoints) {
  const wb::Cloud& c = scan();
  for (const auto& [radius, min_nb] : {std::pair<double, int>{2.5, 12}, {0.6, 4}}) {
    SCOPED_TRACE("radius " + std::to_string(radius));
    pcl::RadiusOutlierRemoval<pcl::PointXYZ> ror;
    ror.setInputCloud(c.points);
    ror.setRadiusSearch(radius);
    ror.setMinNeighborsInRadius(min_nb);
    pcl::Indices expected;
    ror.filter(expected);
    ASSERT_LT(expected.size(), c.size());
    EXPECT_EQ(runStage("radius_outlier", {{"radius_mm", radius}, {"min_neighbors", min_nb}}, c).kept, expected);
  }
}

TEST(NeighbourStagesAgainstPcl, NormalsWithinOneDegree) {
  const wb::Cloud& c = scan();
  pcl::NormalEstimation<pcl::PointXYZ, pcl::Normal> ne;
  ne.setInputCloud(c.points);
  ne.setSearchMethod(pcl::search::KdTree<pcl::PointXYZ>::Ptr(new pcl::search::KdTree<pcl::PointXYZ>(false)));
  ne.setKSearch(30);
  ne.setViewPoint(0, 0, 0);
  pcl::PointCloud<pcl::Normal> expected;
  ne.compute(expected);
  wb::NormalsOptions opt;
  opt.k = 30;
  const wb::NormalsResult got = wb::estimateNormals(wb::InputPoints(c), opt, wb::Progress::none());
  ASSERT_EQ(got.normals.size(), expected.size());
  std::size_t compared = 0, over = 0;
  double worst = 0;
  for (std::size_t i = 0; i < expected.size(); ++i) {
    const Eigen::Vector3f e = expected[i].getNormalVector3fMap();
    if (!e.allFinite()) continue;
    ++compared;
    // Both face the viewpoint; unsigned, so that a point seen edge-on (either sign) is not counted.
    const double angle = std::min(angleDeg(got.normals[i].cast<double>(), e.cast<double>()),
                                  angleDeg(-got.normals[i].cast<double>(), e.cast<double>()));
    worst = std::max(worst, angle);
    over += angle > 1.0;
  }
  EXPECT_GT(compared, c.size() * 99 / 100);
  EXPECT_EQ(over, 0u) << "largest angle " << worst << " deg";
}
