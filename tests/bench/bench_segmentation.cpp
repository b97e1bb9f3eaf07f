// Segmentation and features on the 2.6 M-point simulated T-joint voxelised at
// 1 mm (106,923 points: the plates lie on voxel boundaries, so the noise puts
// each in two layers; Open3D's grid, anchored at the cloud's minimum, gives
// about 68 k, the "about 60 k"), ours against PCL's classes in the same process
// (issue 3, "Speed"): region growing with seed 002's parameters, Euclidean
// clustering, FPFH with r = 10 x the mean spacing and at seed 002's own
// r = 1.70 mm. Counters show that the results agree. Run through
// tests/bench/run (one core, both allocators); tests/bench/open3d_peers.py
// times Open3D's nearest equivalents on the same points.
#include <benchmark/benchmark.h>
#include <pcl/PointIndices.h>
#include <pcl/features/fpfh.h>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/extract_clusters.h>
#include <pcl/segmentation/region_growing.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "algorithms/core/params.h"
#include "algorithms/features/cloud_spacing.h"
#include "algorithms/features/fpfh.h"
#include "algorithms/features/normals_stage.h"
#include "algorithms/filters/voxel_grid_stage.h"
#include "algorithms/recipe/builtin_stages.h"
#include "algorithms/segmentation/cluster_labels.h"
#include "algorithms/segmentation/region_growing_stage.h"
#include "algorithms/simulation/scan_simulator.h"

namespace {

// Seed 002's region growing (30 neighbours, 3 deg, curvature 1, at least 50)
// and our stage's default Euclidean clustering (2 mm, 100 .. unlimited).
constexpr int kNeighbours = 30;
constexpr double kSmoothnessDeg = 3.0, kCurvature = 1.0;
constexpr int kRegionMin = 50;
constexpr double kToleranceMm = 2.0;
constexpr int kClusterMin = 100;
constexpr double kFpfhRadiusFactor = 10.0;
// Seed 002 states r = 10 d1 and sets r = 1.70 mm (its d1 is the raw scan's
// spacing, 0.17 mm); on our voxelised scan 10 d1 is 6.4 mm, so both are timed.
constexpr double kFpfhPaperRadiusMm = 1.70;

struct Scene {
  std::shared_ptr<wb::Cloud> vox;                 // the scan voxelised at 1 mm
  wb::NormalsResult normals;                      // k = 30, our estimate (fed to both sides)
  pcl::PointCloud<pcl::Normal>::Ptr pcl_normals;  // the same, as PCL takes them
  double spacing_mm = 0;                          // mean nearest-neighbour spacing of vox
};

const Scene& scene() {
  static const Scene s = [] {
    Scene sc;
    // As bench_stages: a T-joint with about 2.6 M points.
    const wb::SimulatedScan scan = wb::simulate("tjoint", {{"seed", 1}, {"spacing_mm", 0.09}});
    sc.vox = wb::voxelGridFast(wb::InputPoints(*scan.cloud), 1.0, 0, wb::Progress::none());
    wb::NormalsOptions no;
    no.k = kNeighbours;
    sc.normals = wb::estimateNormals(wb::InputPoints(*sc.vox), no, wb::Progress::none());
    sc.pcl_normals.reset(new pcl::PointCloud<pcl::Normal>);
    sc.pcl_normals->resize(sc.vox->size());
    for (std::size_t i = 0; i < sc.vox->size(); ++i) {
      (*sc.pcl_normals)[i].getNormalVector3fMap() = sc.normals.normals[i];
      (*sc.pcl_normals)[i].curvature = sc.normals.curvature[i];
    }
    sc.spacing_mm = wb::meanNeighbourSpacing(*sc.vox);
    std::fprintf(stderr, "scene: %zu points voxelised at 1 mm to %zu, spacing %.3f mm\n", scan.cloud->size(),
                 sc.vox->size(), sc.spacing_mm);
    return sc;
  }();
  return s;
}

wb::StageResult runStage(const std::string& type, const nlohmann::json& params, const wb::Cloud& cloud) {
  const wb::Stage* st = wb::builtinStages().find(type);
  return st->run(wb::InputPoints(cloud), wb::validateParams(st->decl(), params, "bench"), wb::Progress::none());
}

// PCL's clusters in our canonical form (ids by size, then first index).
std::vector<int> canonicalLabels(std::vector<pcl::PointIndices> found) {
  std::vector<wb::Indices> clusters;
  for (auto& c : found) clusters.push_back(std::move(c.indices));
  wb::StageResult r;
  wb::labelClusters(wb::InputPoints(*scene().vox), std::move(clusters), "clusters", r);
  return r.labels;
}

std::size_t labelCount(const std::vector<int>& labels) {
  int top = -1;
  for (int l : labels) top = std::max(top, l);
  return std::size_t(top + 1);
}

void labelCounters(const std::vector<int>& labels, benchmark::State& state) {
  std::vector<std::size_t> sizes(labelCount(labels), 0);
  for (int l : labels)
    if (l >= 0) ++sizes[std::size_t(l)];
  state.counters["clusters"] = double(sizes.size());
  state.counters["largest"] = sizes.empty() ? 0 : double(sizes[0]);
  state.counters["second"] = sizes.size() < 2 ? 0 : double(sizes[1]);
  state.counters["unassigned"] = double(std::count(labels.begin(), labels.end(), -1));
}

// Points labelled differently by ours and PCL's (0 = the same segmentation).
void compareLabels(const std::vector<int>& ours, const std::vector<int>& pcl, benchmark::State& state) {
  std::size_t differ = 0;
  for (std::size_t i = 0; i < ours.size(); ++i) differ += ours[i] != pcl[i];
  state.counters["differ_from_other"] = double(differ);
}

nlohmann::json regionParams() {
  return {{"neighbours", kNeighbours},
          {"smoothness_deg", kSmoothnessDeg},
          {"curvature", kCurvature},
          {"min_size", kRegionMin}};
}

std::vector<int> pclRegions() {
  const auto& s = scene();
  pcl::RegionGrowing<pcl::PointXYZ, pcl::Normal> rg;
  rg.setInputCloud(s.vox->points);
  rg.setInputNormals(s.pcl_normals);
  rg.setSearchMethod(pcl::search::KdTree<pcl::PointXYZ>::Ptr(new pcl::search::KdTree<pcl::PointXYZ>(false)));
  rg.setNumberOfNeighbours(kNeighbours);
  rg.setSmoothnessThreshold(float(kSmoothnessDeg * M_PI / 180.0));
  rg.setCurvatureThreshold(float(kCurvature));
  rg.setMinClusterSize(kRegionMin);
  std::vector<pcl::PointIndices> found;
  rg.extract(found);
  return canonicalLabels(std::move(found));
}

std::vector<int> pclClusters() {
  const auto& s = scene();
  pcl::EuclideanClusterExtraction<pcl::PointXYZ> ec;
  ec.setInputCloud(s.vox->points);
  ec.setSearchMethod(pcl::search::KdTree<pcl::PointXYZ>::Ptr(new pcl::search::KdTree<pcl::PointXYZ>(false)));
  ec.setClusterTolerance(kToleranceMm);
  ec.setMinClusterSize(kClusterMin);
  std::vector<pcl::PointIndices> found;
  ec.extract(found);
  return canonicalLabels(std::move(found));
}

// The whole stage as a user runs it: normals (k = 30) and growing; PCL's
// side below is the growing alone (generous to PCL).
void BM_RegionGrowing_Ours(benchmark::State& state) {
  const auto& s = scene();
  std::vector<int> labels;
  for (auto _ : state) labels = runStage("region_growing", regionParams(), *s.vox).labels;
  labelCounters(labels, state);
  compareLabels(labels, pclRegions(), state);
}

// Growing only: PCL is given the same normals, computed outside the loop.
void BM_RegionGrowing_Pcl(benchmark::State& state) {
  std::vector<int> labels;
  for (auto _ : state) labels = pclRegions();
  labelCounters(labels, state);
}

// Growing alone on both sides, from the same normals (ours searches its k nearest).
void BM_RegionGrowingGivenNormals_Ours(benchmark::State& state) {
  const auto& s = scene();
  wb::RegionGrowingOptions opt;
  opt.neighbours = kNeighbours;
  opt.smoothness_deg = kSmoothnessDeg;
  opt.curvature = kCurvature;
  opt.min_size = kRegionMin;
  opt.threads = 1;
  std::vector<wb::Indices> regions;
  for (auto _ : state) {
    regions =
        wb::growRegions(wb::InputPoints(*s.vox), s.normals.normals, s.normals.curvature, opt, wb::Progress::none());
    benchmark::DoNotOptimize(regions.data());
  }
  wb::StageResult r;
  wb::labelClusters(wb::InputPoints(*s.vox), std::move(regions), "regions", r);
  labelCounters(r.labels, state);
  compareLabels(r.labels, pclRegions(), state);
}

void BM_RegionGrowingGivenNormals_Pcl(benchmark::State& state) { BM_RegionGrowing_Pcl(state); }

void BM_EuclideanClusters_Ours(benchmark::State& state) {
  const auto& s = scene();
  const nlohmann::json p = {{"tolerance_mm", kToleranceMm}, {"min_size", kClusterMin}};
  std::vector<int> labels;
  for (auto _ : state) labels = runStage("euclidean_clusters", p, *s.vox).labels;
  labelCounters(labels, state);
  compareLabels(labels, pclClusters(), state);
}

void BM_EuclideanClusters_Pcl(benchmark::State& state) {
  std::vector<int> labels;
  for (auto _ : state) labels = pclClusters();
  labelCounters(labels, state);
}

std::vector<pcl::FPFHSignature33> pclFpfh(double radius_mm) {
  const auto& s = scene();
  pcl::FPFHEstimation<pcl::PointXYZ, pcl::Normal, pcl::FPFHSignature33> fpfh;
  fpfh.setInputCloud(s.vox->points);
  fpfh.setInputNormals(s.pcl_normals);
  fpfh.setSearchMethod(pcl::search::KdTree<pcl::PointXYZ>::Ptr(new pcl::search::KdTree<pcl::PointXYZ>(false)));
  fpfh.setRadiusSearch(radius_mm);
  pcl::PointCloud<pcl::FPFHSignature33> out;
  fpfh.compute(out);
  return std::vector<pcl::FPFHSignature33>(out.begin(), out.end());
}

// Both get the same normals; the timing excludes them.
void fpfhOurs(double radius_mm, benchmark::State& state) {
  const auto& s = scene();
  wb::FpfhOptions opt;
  opt.radius_mm = radius_mm;
  opt.threads = 1;
  wb::FpfhResult ours;
  for (auto _ : state) {
    ours = wb::computeFpfh(wb::InputPoints(*s.vox), s.normals.normals, opt, wb::Progress::none());
    benchmark::DoNotOptimize(ours.histograms.data());
  }
  // Histogram entries are percentages (each third sums to 100).
  const auto theirs = pclFpfh(radius_mm);
  double max_diff = 0, sum_diff = 0;
  std::size_t bin16_differ = 0;
  for (std::size_t i = 0; i < theirs.size(); ++i) {
    for (int b = 0; b < 33; ++b) {
      const double d = std::abs(double(ours.histograms[i][std::size_t(b)]) - double(theirs[i].histogram[b]));
      max_diff = std::max(max_diff, d);
      sum_diff += d;
    }
    // Seed 002's weld-line test: bin 16 below 50.
    bin16_differ += (ours.histograms[i][16] < 50) != (theirs[i].histogram[16] < 50);
  }
  state.counters["radius_mm"] = opt.radius_mm;
  state.counters["max_abs_diff"] = max_diff;
  state.counters["mean_abs_diff"] = sum_diff / double(33 * std::max<std::size_t>(1, theirs.size()));
  state.counters["weld_test_differ"] = double(bin16_differ);
  std::size_t weld = 0;
  for (const auto& h : ours.histograms) weld += h[16] < 50;
  state.counters["weld_test_points"] = double(weld);
}

void fpfhPcl(double radius_mm, benchmark::State& state) {
  std::vector<pcl::FPFHSignature33> out;
  for (auto _ : state) {
    out = pclFpfh(radius_mm);
    benchmark::DoNotOptimize(out.data());
  }
  state.counters["points"] = double(out.size());
}

void BM_Fpfh_Ours(benchmark::State& state) { fpfhOurs(kFpfhRadiusFactor * scene().spacing_mm, state); }
void BM_Fpfh_Pcl(benchmark::State& state) { fpfhPcl(kFpfhRadiusFactor * scene().spacing_mm, state); }
void BM_FpfhPaperRadius_Ours(benchmark::State& state) { fpfhOurs(kFpfhPaperRadiusMm, state); }
void BM_FpfhPaperRadius_Pcl(benchmark::State& state) { fpfhPcl(kFpfhPaperRadiusMm, state); }

}  // namespace

BENCHMARK(BM_RegionGrowing_Ours)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_RegionGrowing_Pcl)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_RegionGrowingGivenNormals_Ours)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_RegionGrowingGivenNormals_Pcl)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_EuclideanClusters_Ours)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_EuclideanClusters_Pcl)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_Fpfh_Ours)->Unit(benchmark::kMillisecond)->Repetitions(3)->ReportAggregatesOnly(true);
BENCHMARK(BM_Fpfh_Pcl)->Unit(benchmark::kMillisecond)->Repetitions(3)->ReportAggregatesOnly(true);
BENCHMARK(BM_FpfhPaperRadius_Ours)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_FpfhPaperRadius_Pcl)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);

BENCHMARK_MAIN();
