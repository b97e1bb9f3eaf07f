// The pipe-saddle command's work (issue 16: "the whole command on a 2 M-point
// pipe scan <= 1 s on one core"): planSaddle with its defaults — the table
// plane, both pipes, the joint refinement, the curve, the observed seam, the
// torch path — on a simulated orthogonal pipe intersection (R = 50, r = 30 mm,
// 0.13 mm spacing: 2.1 M points, 0.03 mm noise, 1 % outliers), against the
// way PCL's tutorials fit the same two pipes: normals for every point
// (NormalEstimation, k = 50), the table removed with SACSegmentationFromNormals
// (SACMODEL_NORMAL_PLANE, weight 0.1, threshold 1.5 mm), then two cylinders in a
// row (SACMODEL_CYLINDER, RANSAC, optimised coefficients, weight 0.1,
// threshold 0.5 mm, radius 5..300 mm, 1000 iterations), each one's inliers
// removed before the next. The peer does less (no seam, no path). Counters:
// the radius errors against the simulator's truth, and for ours the torch
// path's RMS distance to the truth curve.
//   taskset -c 0 ./bench_saddle
#include <benchmark/benchmark.h>
#include <pcl/ModelCoefficients.h>
#include <pcl/PointIndices.h>
#include <pcl/features/normal_3d.h>
#include <pcl/filters/extract_indices.h>
#include <pcl/sample_consensus/method_types.h>
#include <pcl/sample_consensus/model_types.h>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/sac_segmentation.h>

#include <cmath>
#include <cstdio>

#include "algorithms/planning/saddle_planner.h"
#include "algorithms/simulation/scan_simulator.h"

namespace {

const wb::SimulatedScan& scene() {
  static const wb::SimulatedScan s = [] {
    wb::SimulatedScan out = wb::simulate("pipe", {{"spacing_mm", 0.13}});
    std::printf("scene: %zu points\n", out.cloud->size());
    return out;
  }();
  return s;
}

double truthRadius(int k) { return scene().truth["pipes"][k]["radius_mm"].get<double>(); }

double pathRms(const wb::SaddleResult& r) {
  std::vector<Eigen::Vector3d> poly;
  for (const auto& q : scene().truth["curve"])
    poly.emplace_back(q[0].get<double>(), q[1].get<double>(), q[2].get<double>());
  double sq = 0;
  for (const auto& p : r.poses) {
    double best = 1e300;
    for (std::size_t i = 0; i < poly.size(); ++i) {
      const Eigen::Vector3d s = poly[(i + 1) % poly.size()] - poly[i];
      const double t = std::clamp((p.seam - poly[i]).dot(s) / s.squaredNorm(), 0.0, 1.0);
      best = std::min(best, (poly[i] + t * s - p.seam).squaredNorm());
    }
    sq += best;
  }
  return std::sqrt(sq / double(r.poses.size()));
}

void BM_Saddle_Ours(benchmark::State& state) {
  const auto& s = scene();
  std::unique_ptr<wb::SaddleResult> r;
  for (auto _ : state) {
    r = std::make_unique<wb::SaddleResult>(
        wb::planSaddle(*s.cloud, nlohmann::json::object(), {}, "bench", wb::Progress::none()));
    benchmark::DoNotOptimize(r);
  }
  state.counters["main_radius_err_mm"] = std::abs(r->main.pipe.radius_mm - truthRadius(0));
  state.counters["branch_radius_err_mm"] = std::abs(r->branch.pipe.radius_mm - truthRadius(1));
  state.counters["path_rms_mm"] = pathRms(*r);
  state.counters["poses"] = double(r->poses.size());
}

void BM_Saddle_PclPipes(benchmark::State& state) {
  const auto& s = scene();
  std::vector<double> radii;
  for (auto _ : state) {
    radii.clear();
    pcl::PointCloud<pcl::PointXYZ>::Ptr cloud = s.cloud->points;
    pcl::search::KdTree<pcl::PointXYZ>::Ptr tree(new pcl::search::KdTree<pcl::PointXYZ>);
    pcl::NormalEstimation<pcl::PointXYZ, pcl::Normal> ne;
    ne.setSearchMethod(tree);
    ne.setKSearch(50);
    ne.setInputCloud(cloud);
    pcl::PointCloud<pcl::Normal>::Ptr normals(new pcl::PointCloud<pcl::Normal>);
    ne.compute(*normals);
    pcl::SACSegmentationFromNormals<pcl::PointXYZ, pcl::Normal> seg;
    pcl::ModelCoefficients c;
    pcl::PointIndices::Ptr in(new pcl::PointIndices);
    seg.setOptimizeCoefficients(true);
    seg.setModelType(pcl::SACMODEL_NORMAL_PLANE);
    seg.setMethodType(pcl::SAC_RANSAC);
    seg.setNormalDistanceWeight(0.1);
    seg.setDistanceThreshold(1.5);
    seg.setMaxIterations(1000);
    seg.setInputCloud(cloud);
    seg.setInputNormals(normals);
    seg.segment(*in, c);
    for (int model = 0; model < 3; ++model) {  // the plane, then two cylinders
      pcl::ExtractIndices<pcl::PointXYZ> ex;
      pcl::ExtractIndices<pcl::Normal> exn;
      pcl::PointCloud<pcl::PointXYZ>::Ptr rest(new pcl::PointCloud<pcl::PointXYZ>);
      pcl::PointCloud<pcl::Normal>::Ptr restn(new pcl::PointCloud<pcl::Normal>);
      ex.setInputCloud(cloud);
      ex.setIndices(in);
      ex.setNegative(true);
      ex.filter(*rest);
      exn.setInputCloud(normals);
      exn.setIndices(in);
      exn.setNegative(true);
      exn.filter(*restn);
      cloud = rest;
      normals = restn;
      if (model == 2) break;
      seg.setModelType(pcl::SACMODEL_CYLINDER);
      seg.setDistanceThreshold(0.5);
      seg.setRadiusLimits(5, 300);
      seg.setInputCloud(cloud);
      seg.setInputNormals(normals);
      seg.segment(*in, c);
      if (c.values.size() == 7) radii.push_back(c.values[6]);
    }
  }
  if (radii.size() != 2) {
    state.SkipWithError("PCL did not find two cylinders");
    return;
  }
  const double a = radii[0], b = radii[1];
  state.counters["main_radius_err_mm"] = std::abs(std::max(a, b) - truthRadius(0));
  state.counters["branch_radius_err_mm"] = std::abs(std::min(a, b) - truthRadius(1));
}

}  // namespace

BENCHMARK(BM_Saddle_Ours)->Unit(benchmark::kMillisecond)->Repetitions(3)->ReportAggregatesOnly(true);
BENCHMARK(BM_Saddle_PclPipes)->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(3)->ReportAggregatesOnly(true);
BENCHMARK_MAIN();
