// The V-groove command's work (issue 17: "a 1 m groove at 0.15 mm spacing,
// sections every 2 mm, planned in <= 1 s on one core"): planVGroove with its
// defaults (the top plane, the table, the centreline twice, 500 sections,
// their features, smoothing, beads 1,2,3, speeds) on a simulated curved groove
// (1000 mm, 45 deg, root gap 1 -> 3 mm, depth 10 -> 8 mm, noise 0.05 mm), and
// our paper003 path, against the way PCL's classes would do seed 003's
// section work: the top plane by SACSegmentation (SACMODEL_PLANE, RANSAC,
// 0.3 mm), each section's slab by CropBox (oriented by the section's frame,
// the same cutting planes as ours), then three lines in a row by
// SACSegmentation (SACMODEL_LINE, RANSAC, 0.2 mm, optimised coefficients)
// with ExtractIndices between them. The peer does less (no centreline, no
// ends, no smoothing, no beads). Counters: the feature points' MAE against
// the simulator's truth (ours).
//   taskset -c 0 ./bench_vgroove
#include <benchmark/benchmark.h>
#include <pcl/ModelCoefficients.h>
#include <pcl/PointIndices.h>
#include <pcl/filters/crop_box.h>
#include <pcl/filters/extract_indices.h>
#include <pcl/sample_consensus/method_types.h>
#include <pcl/sample_consensus/model_types.h>
#include <pcl/segmentation/sac_segmentation.h>

#include <cstdio>

#include "tests/unit/planning/vgroove_test_util.h"

namespace {

const wb::SimulatedScan& scene() {
  static const wb::SimulatedScan s = [] {
    wbtest::GrooveCase c;
    c.length_mm = 1000;
    c.amplitude_mm = 20;
    c.noise_mm = 0.05;
    c.camera_frame = false;  // one camera above the whole metre
    c.distance_mm = 1200;
    wb::SimulatedScan out = wbtest::simulateGroove(c);
    std::printf("scene: %zu points\n", out.cloud->size());
    return out;
  }();
  return s;
}

void BM_VGroove(benchmark::State& state, const char* method) {
  const auto& sc = scene();
  wb::VGrooveResult r;
  for (auto _ : state) {
    wb::Progress progress;
    r = wb::planVGroove(*sc.cloud, {{"method", method}, {"beads_per_layer", "1,2,3"}}, "groove.pcd", progress);
    benchmark::DoNotOptimize(r.sections.data());
  }
  const auto e = wbtest::grooveErrors(r, sc.truth);
  state.counters["points"] = double(sc.cloud->size());
  state.counters["sections"] = double(r.sections.size());
  state.counters["vertex_mae_mm"] = e.vertex_mae_mm;
  state.counters["bottom_mae_mm"] = e.bottom_mae_mm;
}

void BM_PclSections(benchmark::State& state) {
  const auto& sc = scene();
  wb::Progress progress;
  // The cutting planes: ours (the peer has no centreline of its own).
  const auto planned = wb::planVGroove(*sc.cloud, nlohmann::json::object(), "groove.pcd", progress);
  std::size_t lines = 0;
  for (auto _ : state) {
    lines = 0;
    pcl::SACSegmentation<pcl::PointXYZ> plane;
    plane.setModelType(pcl::SACMODEL_PLANE);
    plane.setMethodType(pcl::SAC_RANSAC);
    plane.setDistanceThreshold(0.3);
    plane.setOptimizeCoefficients(true);
    plane.setInputCloud(sc.cloud->points);
    pcl::ModelCoefficients top;
    pcl::PointIndices top_inliers;
    plane.segment(top_inliers, top);
    for (const auto& g : planned.sections) {
      pcl::CropBox<pcl::PointXYZ> box;
      box.setInputCloud(sc.cloud->points);
      // The section's frame: x across, y along the travel, z up.
      Eigen::Matrix3f R;
      R.col(0) = g.across.cast<float>();
      R.col(1) = g.tangent.cast<float>();
      R.col(2) = g.up.cast<float>();
      Eigen::Affine3f T = Eigen::Affine3f::Identity();
      T.linear() = R.transpose();
      T.translation() = -(R.transpose() * g.centre.cast<float>());
      box.setTransform(T);
      box.setMin(Eigen::Vector4f(-38, -1, -31, 1));
      box.setMax(Eigen::Vector4f(38, 1, 1, 1));
      pcl::PointCloud<pcl::PointXYZ>::Ptr slab(new pcl::PointCloud<pcl::PointXYZ>);
      box.filter(*slab);
      for (int q = 0; q < 3 && slab->size() > 10; ++q) {
        pcl::SACSegmentation<pcl::PointXYZ> line;
        line.setModelType(pcl::SACMODEL_LINE);
        line.setMethodType(pcl::SAC_RANSAC);
        line.setDistanceThreshold(0.2);
        line.setOptimizeCoefficients(true);
        line.setInputCloud(slab);
        pcl::ModelCoefficients c;
        pcl::PointIndices in;
        line.segment(in, c);
        if (in.indices.empty()) break;
        ++lines;
        pcl::ExtractIndices<pcl::PointXYZ> ex;
        ex.setInputCloud(slab);
        ex.setIndices(pcl::make_shared<pcl::PointIndices>(in));
        ex.setNegative(true);
        pcl::PointCloud<pcl::PointXYZ>::Ptr rest(new pcl::PointCloud<pcl::PointXYZ>);
        ex.filter(*rest);
        slab = rest;
      }
    }
    benchmark::DoNotOptimize(lines);
  }
  state.counters["sections"] = double(planned.sections.size());
  state.counters["lines"] = double(lines);
}

BENCHMARK_CAPTURE(BM_VGroove, default, "default")->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK_CAPTURE(BM_VGroove, paper003, "paper003")->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_PclSections)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
