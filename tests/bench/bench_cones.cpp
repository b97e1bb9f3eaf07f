// Cone-block apex fit (issue 5): ours (RANSAC on sampled oriented points +
// Ceres on the orthogonal distance, double) against PCL's SACMODEL_CONE with
// its own optimiser (SACSegmentationFromNormals, RANSAC, optimised
// coefficients: float, algebraic residual), on the same clusters of
// simulated scans. PCL needs a normal for every point; its time includes
// pcl::NormalEstimation (k = 30), also reported alone as normals_ms.
// Counters: apex error against the simulator's truth (mean and worst over
// the blocks), half-angle error.
//   taskset -c 0 ./bench_cones
#include <benchmark/benchmark.h>
#include <pcl/ModelCoefficients.h>
#include <pcl/PointIndices.h>
#include <pcl/features/normal_3d.h>
#include <pcl/sample_consensus/method_types.h>
#include <pcl/sample_consensus/model_types.h>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/sac_segmentation.h>

#include <chrono>
#include <cmath>
#include <map>
#include <memory>

#include "algorithms/core/math_constants.h"
#include "algorithms/simulation/scan_simulator.h"
#include "calibration/ucs/block_finder.h"
#include "calibration/ucs/cone_fit.h"

namespace {

using wb::kPi;

struct Scene {
  std::vector<wb::ucs::Points3d> clusters;
  std::vector<pcl::PointCloud<pcl::PointXYZ>::Ptr> pcl_clusters;
  std::vector<Eigen::Vector3d> truth;  // the truth apex of each cluster
  double half_angle_deg = 45;
  std::size_t points = 0;
};

// Three blocks (16 mm radius, cones 12 mm deep or less), 0.15 mm spacing as
// the papers' scanners, range noise `noise`, 1 % outliers, a randomly rolled
// camera. The blocks are found by our default chain; both fits get the same
// clusters.
const Scene& scene(double half_angle_deg, double noise) {
  static std::map<std::pair<double, double>, std::unique_ptr<Scene>> cache;
  auto& slot = cache[{half_angle_deg, noise}];
  if (slot) return *slot;
  slot = std::make_unique<Scene>();
  Scene& s = *slot;
  s.half_angle_deg = half_angle_deg;
  const double depth = std::min(12.0, 14.0 / std::tan(half_angle_deg * kPi / 180));
  const auto scan = wb::simulate("cones", {{"seed", 31},
                                           {"noise_mm", noise},
                                           {"spacing_mm", 0.15},
                                           {"half_angle_deg", half_angle_deg},
                                           {"block_radius_mm", 16},
                                           {"block_height_mm", 25},
                                           {"cone_depth_mm", depth},
                                           {"positions", "-40,-25;45,-20;5,35"},
                                           {"random_pose", true}});
  std::vector<Eigen::Vector3d> apex;
  for (const auto& c : scan.truth["cones"])
    apex.emplace_back(c["apex"][0].get<double>(), c["apex"][1].get<double>(), c["apex"][2].get<double>());
  const auto found = wb::ucs::findBlocks(*scan.cloud, {});
  for (const auto& b : found.blocks) {
    wb::ucs::Points3d pts;
    pcl::PointCloud<pcl::PointXYZ>::Ptr pc(new pcl::PointCloud<pcl::PointXYZ>);
    for (int i : b.indices) {
      pts.push_back((*scan.cloud->points)[i].getVector3fMap().cast<double>());
      pc->push_back((*scan.cloud->points)[i]);
    }
    // The truth apex nearest to the cluster's centroid.
    std::size_t best = 0;
    for (std::size_t k = 1; k < apex.size(); ++k)
      if ((apex[k] - b.centroid).norm() < (apex[best] - b.centroid).norm()) best = k;
    s.truth.push_back(apex[best]);
    s.points += pts.size();
    s.clusters.push_back(std::move(pts));
    s.pcl_clusters.push_back(pc);
  }
  return s;
}

void report(benchmark::State& state, const Scene& s, const std::vector<Eigen::Vector3d>& apex,
            const std::vector<double>& angle_deg) {
  double sum = 0, worst = 0, angle_worst = 0;
  for (std::size_t k = 0; k < apex.size(); ++k) {
    const double e = (apex[k] - s.truth[k]).norm();
    sum += e;
    worst = std::max(worst, e);
    angle_worst = std::max(angle_worst, std::abs(angle_deg[k] - s.half_angle_deg));
  }
  state.counters["apex_err_mean_mm"] = apex.empty() ? -1 : sum / double(apex.size());
  state.counters["apex_err_max_mm"] = apex.empty() ? -1 : worst;
  state.counters["angle_err_max_deg"] = angle_worst;
  state.counters["blocks"] = double(apex.size());
  state.counters["points"] = double(s.points);
}

void coneOurs(benchmark::State& state, double half_angle_deg, double noise) {
  const Scene& s = scene(half_angle_deg, noise);
  std::vector<Eigen::Vector3d> apex;
  std::vector<double> angle;
  for (auto _ : state) {
    apex.clear();
    angle.clear();
    for (const auto& c : s.clusters) {
      const auto fit = wb::ucs::fitCone(c, {});
      apex.push_back(fit.cone.apex);
      angle.push_back(fit.cone.half_angle_deg);
    }
    benchmark::DoNotOptimize(apex.data());
  }
  report(state, s, apex, angle);
}

void conePcl(benchmark::State& state, double half_angle_deg, double noise) {
  const Scene& s = scene(half_angle_deg, noise);
  std::vector<Eigen::Vector3d> apex;
  std::vector<double> angle;
  double normals_ms = 0;
  for (auto _ : state) {
    apex.clear();
    angle.clear();
    normals_ms = 0;
    for (const auto& c : s.pcl_clusters) {
      const auto t0 = std::chrono::steady_clock::now();
      pcl::search::KdTree<pcl::PointXYZ>::Ptr tree(new pcl::search::KdTree<pcl::PointXYZ>);
      pcl::NormalEstimation<pcl::PointXYZ, pcl::Normal> ne;
      ne.setInputCloud(c);
      ne.setSearchMethod(tree);
      ne.setKSearch(30);
      pcl::PointCloud<pcl::Normal>::Ptr normals(new pcl::PointCloud<pcl::Normal>);
      ne.compute(*normals);
      normals_ms += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
      pcl::SACSegmentationFromNormals<pcl::PointXYZ, pcl::Normal> seg;
      seg.setOptimizeCoefficients(true);
      seg.setModelType(pcl::SACMODEL_CONE);
      seg.setMethodType(pcl::SAC_RANSAC);
      seg.setNormalDistanceWeight(0.1);
      seg.setMaxIterations(10000);
      seg.setDistanceThreshold(0.3);
      seg.setMinMaxOpeningAngle(5 * kPi / 180, 80 * kPi / 180);
      seg.setInputCloud(c);
      seg.setInputNormals(normals);
      pcl::PointIndices inliers;
      pcl::ModelCoefficients coef;
      seg.segment(inliers, coef);
      if (coef.values.size() == 7) {
        apex.emplace_back(coef.values[0], coef.values[1], coef.values[2]);
        angle.push_back(coef.values[6] * 180 / kPi);
      } else {
        apex.emplace_back(1e9, 1e9, 1e9);
        angle.push_back(0);
      }
    }
    benchmark::DoNotOptimize(apex.data());
  }
  state.counters["normals_ms"] = normals_ms;
  report(state, s, apex, angle);
}

void registerAll() {
  const std::pair<double, double> cases[] = {{30, 0.05}, {45, 0.05}, {60, 0.05}, {45, 0.1}};
  for (const auto& [angle, noise] : cases) {
    char name[64];
    std::snprintf(name, sizeof name, "BM_Cone%.0fdeg%.2fmm", angle, noise);
    benchmark::RegisterBenchmark((std::string(name) + "_Ours").c_str(), coneOurs, angle, noise)
        ->Unit(benchmark::kMillisecond)
        ->Iterations(5);
    benchmark::RegisterBenchmark((std::string(name) + "_Pcl").c_str(), conePcl, angle, noise)
        ->Unit(benchmark::kMillisecond)
        ->Iterations(2);
  }
}

}  // namespace

int main(int argc, char** argv) {
  registerAll();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
