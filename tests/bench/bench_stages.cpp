// Stage timings on a 2.6 M-point scan, ours against PCL's classes in the same
// process (DESIGN §6). Run on one core and with both allocator settings:
//   taskset -c 0 ./bench_stages
//   GLIBC_TUNABLES=glibc.malloc.mmap_threshold=4294967296:glibc.malloc.trim_threshold=4294967296 taskset -c 0
//   ./bench_stages
// The scan is a simulated T-joint when the simulator is built in, otherwise two
// noisy planes with outliers generated here.
#include <benchmark/benchmark.h>
#include <pcl/ModelCoefficients.h>
#include <pcl/PointIndices.h>
#include <pcl/features/normal_3d.h>
#include <pcl/filters/crop_box.h>
#include <pcl/filters/passthrough.h>
#include <pcl/filters/radius_outlier_removal.h>
#include <pcl/filters/statistical_outlier_removal.h>
#include <pcl/filters/voxel_grid.h>
#include <pcl/sample_consensus/method_types.h>
#include <pcl/sample_consensus/model_types.h>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/sac_segmentation.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include "algorithms/core/params.h"
#include "algorithms/features/normals_stage.h"
#include "algorithms/filters/voxel_grid_stage.h"
#include "algorithms/recipe/builtin_stages.h"
#include "algorithms/segmentation/ransac_plane_stage.h"
#if __has_include("algorithms/simulation/scan_simulator.h")
#include "algorithms/simulation/scan_simulator.h"
#define WB_BENCH_HAVE_SIMULATOR 1
#endif

namespace {

struct Scene {
  std::shared_ptr<wb::Cloud> cloud;
  std::vector<Eigen::Vector4d> truth_planes;  // [a, b, c, d], unit normals
  double distance_mm = 0.1;                   // RANSAC inlier threshold for this scan's noise
  Eigen::Vector3f lo, hi;                     // bounds
};

// Two planes (a base z = 0 of 200 x 150 mm and a rib x = 0 of 150 x 60 mm),
// Gaussian noise 0.03 mm, 2 % uniform outliers: 2.6 M points.
Scene syntheticScene() {
  Scene s;
  s.cloud = std::make_shared<wb::Cloud>();
  s.cloud->source = "synthetic two planes";
  std::mt19937 rng(1);
  std::uniform_real_distribution<float> u01(0.f, 1.f);
  std::normal_distribution<float> noise(0.f, 0.03f);
  const std::size_t n = 2600000;
  auto& pts = *s.cloud->points;
  pts.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const float r = u01(rng);
    if (r < 0.70f)
      pts.emplace_back(-100 + 200 * u01(rng), -75 + 150 * u01(rng), noise(rng));
    else if (r < 0.98f)
      pts.emplace_back(noise(rng), -75 + 150 * u01(rng), 60 * u01(rng));
    else
      pts.emplace_back(-100 + 200 * u01(rng), -75 + 150 * u01(rng), -20 + 100 * u01(rng));
  }
  s.truth_planes = {Eigen::Vector4d(0, 0, 1, 0), Eigen::Vector4d(1, 0, 0, 0)};
  return s;
}

#ifdef WB_BENCH_HAVE_SIMULATOR
Scene simulatedScene() {
  Scene s;
  // A T-joint seen from above; spacing chosen so that the scan has about 2.6 M points.
  const nlohmann::json options = {{"seed", 1}, {"spacing_mm", 0.09}};
  wb::SimulatedScan scan = wb::simulate("tjoint", options);
  s.cloud = scan.cloud;
  for (const char* key : {"base_plane", "rib_plane", "table_plane"})
    if (scan.truth.contains(key)) {
      const auto p = scan.truth[key].get<std::vector<double>>();
      s.truth_planes.emplace_back(p[0], p[1], p[2], p[3]);
    }
  s.distance_mm = 3 * scan.truth["options"].value("noise_mm", 0.03);
  return s;
}
#endif

const Scene& scene() {
  static const Scene s = [] {
#ifdef WB_BENCH_HAVE_SIMULATOR
    Scene sc = std::getenv("WB_BENCH_SYNTHETIC") ? syntheticScene() : simulatedScene();
#else
    Scene sc = syntheticScene();
#endif
    const wb::Bounds b = wb::computeBounds(*sc.cloud);
    sc.lo = b.min;
    sc.hi = b.max;
    std::fprintf(stderr, "scene: %s, %zu points, bounds [%.1f %.1f %.1f] - [%.1f %.1f %.1f], RANSAC distance %.3f mm\n",
                 sc.cloud->source.c_str(), sc.cloud->size(), b.min.x(), b.min.y(), b.min.z(), b.max.x(), b.max.y(),
                 b.max.z(), sc.distance_mm);
    return sc;
  }();
  return s;
}

wb::StageResult runStage(const std::string& type, const nlohmann::json& params, const wb::Cloud& cloud) {
  const wb::Stage* st = wb::builtinStages().find(type);
  return st->run(wb::InputPoints(cloud), wb::validateParams(st->decl(), params, "bench"), wb::Progress::none());
}

// Angle (deg) and offset (mm) of a plane to the nearest truth plane (the
// table and the base top are parallel, so nearest by angle and then offset).
void planeError(const std::vector<double>& plane, benchmark::State& state) {
  Eigen::Vector4d p(plane[0], plane[1], plane[2], plane[3]);
  p /= p.head<3>().norm();
  double best_angle = 1e9, best_offset = 1e9;
  for (const auto& t : scene().truth_planes) {
    const double sign = p.head<3>().dot(t.head<3>()) < 0 ? -1 : 1;
    const double angle = std::acos(std::min(1.0, std::abs(p.head<3>().dot(t.head<3>())))) * 180 / M_PI;
    const double offset = std::abs(sign * p[3] - t[3]);
    if (angle < best_angle - 1.0 || (angle < best_angle + 1.0 && offset < best_offset))
      best_angle = angle, best_offset = offset;
  }
  state.counters["angle_err_deg"] = best_angle;
  state.counters["offset_err_mm"] = best_offset;
}

// The z value below which a fraction f of the points lie (from every 64th point).
float zCut(float f) {
  static const std::vector<float> zs = [] {
    std::vector<float> v;
    for (std::size_t i = 0; i < scene().cloud->size(); i += 64) v.push_back((*scene().cloud->points)[i].z);
    std::sort(v.begin(), v.end());
    return v;
  }();
  return zs[std::min(zs.size() - 1, std::size_t(f * float(zs.size())))];
}

void BM_PassThrough_Ours(benchmark::State& state) {
  const auto& s = scene();
  const nlohmann::json p = {{"field", "z"}, {"min", zCut(0.25f)}, {"max", zCut(0.75f)}};
  std::size_t kept = 0;
  for (auto _ : state) {
    auto r = runStage("pass_through", p, *s.cloud);
    kept = r.kept.size();
    benchmark::DoNotOptimize(r.kept.data());
  }
  state.counters["kept"] = double(kept);
}

void BM_PassThrough_Pcl(benchmark::State& state) {
  const auto& s = scene();
  std::size_t kept = 0;
  for (auto _ : state) {
    pcl::PassThrough<pcl::PointXYZ> pt;
    pt.setInputCloud(s.cloud->points);
    pt.setFilterFieldName("z");
    pt.setFilterLimits(zCut(0.25f), zCut(0.75f));
    pcl::Indices out;
    pt.filter(out);
    kept = out.size();
    benchmark::DoNotOptimize(out.data());
  }
  state.counters["kept"] = double(kept);
}

// A box turned 30 deg about z around the scan's centre, half its size.
struct Box {
  Eigen::Vector3f min, max, centre;
  float yaw = float(M_PI / 6);
};
Box box() {
  const auto& s = scene();
  Box b;
  b.centre = 0.5f * (s.lo + s.hi);
  b.max = 0.25f * (s.hi - s.lo);
  b.min = -b.max;
  return b;
}

void BM_CropBox_Ours(benchmark::State& state) {
  const auto& s = scene();
  const Box b = box();
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  T.topLeftCorner<3, 3>() = Eigen::AngleAxisd(b.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T.topRightCorner<3, 1>() = b.centre.cast<double>();
  nlohmann::json pose = nlohmann::json::array();
  for (int r = 0; r < 4; ++r) pose.push_back({T(r, 0), T(r, 1), T(r, 2), T(r, 3)});
  const nlohmann::json p = {
      {"min", {b.min.x(), b.min.y(), b.min.z()}}, {"max", {b.max.x(), b.max.y(), b.max.z()}}, {"pose", pose}};
  std::size_t kept = 0;
  for (auto _ : state) {
    auto r = runStage("crop_box", p, *s.cloud);
    kept = r.kept.size();
    benchmark::DoNotOptimize(r.kept.data());
  }
  state.counters["kept"] = double(kept);
}

void BM_CropBox_Pcl(benchmark::State& state) {
  const auto& s = scene();
  const Box b = box();
  std::size_t kept = 0;
  for (auto _ : state) {
    pcl::CropBox<pcl::PointXYZ> cb;
    cb.setInputCloud(s.cloud->points);
    cb.setMin(Eigen::Vector4f(b.min.x(), b.min.y(), b.min.z(), 1));
    cb.setMax(Eigen::Vector4f(b.max.x(), b.max.y(), b.max.z(), 1));
    cb.setTranslation(b.centre);
    cb.setRotation(Eigen::Vector3f(0, 0, b.yaw));
    pcl::Indices out;
    cb.filter(out);
    kept = out.size();
    benchmark::DoNotOptimize(out.data());
  }
  state.counters["kept"] = double(kept);
}

void BM_VoxelGrid1mm_Ours(benchmark::State& state) {
  const auto& s = scene();
  std::size_t voxels = 0;
  for (auto _ : state) {
    auto out = wb::voxelGridFast(wb::InputPoints(*s.cloud), 1.0, 1, wb::Progress::none());
    voxels = out->size();
    benchmark::DoNotOptimize(out.get());
  }
  state.counters["voxels"] = double(voxels);
}

void BM_VoxelGrid1mm_Pcl(benchmark::State& state) {
  const auto& s = scene();
  std::size_t voxels = 0;
  for (auto _ : state) {
    pcl::VoxelGrid<pcl::PointXYZ> vg;
    vg.setInputCloud(s.cloud->points);
    vg.setLeafSize(1.f, 1.f, 1.f);
    pcl::PointCloud<pcl::PointXYZ> out;
    vg.filter(out);
    voxels = out.size();
    benchmark::DoNotOptimize(out.data());
  }
  state.counters["voxels"] = double(voxels);
}

// The live preview of the voxel grid: which voxels are occupied (one
// representative point each), no centroids. PCL has no such mode: its peer is
// the whole filter again, measured in the same run.
void BM_VoxelGrid1mmPreview_Ours(benchmark::State& state) {
  const auto& s = scene();
  std::size_t voxels = 0;
  for (auto _ : state) {
    const wb::Indices kept = wb::voxelGridRepresentatives(wb::InputPoints(*s.cloud), 1.0, 1, wb::Progress::none());
    voxels = kept.size();
    benchmark::DoNotOptimize(kept.data());
  }
  state.counters["voxels"] = double(voxels);
}

void BM_VoxelGrid1mmPreview_Pcl(benchmark::State& state) { BM_VoxelGrid1mm_Pcl(state); }

// The whole stage: fit, signed distance of every point, inlier mask.
void BM_RansacPlane_FastStage(benchmark::State& state) {
  const auto& s = scene();
  const nlohmann::json p = {{"distance_mm", s.distance_mm}, {"max_iterations", 10000}, {"method", "fast"}};
  std::vector<double> plane;
  std::size_t inliers = 0;
  double iterations = 0;
  for (auto _ : state) {
    auto r = runStage("ransac_plane", p, *s.cloud);
    plane = r.model["plane"].get<std::vector<double>>();
    inliers = r.model["inliers"].get<std::size_t>();
    iterations = r.diagnostics["iterations"].get<double>();
  }
  planeError(plane, state);
  state.counters["inliers"] = double(inliers);
  state.counters["hypotheses"] = iterations;
}

// The fit alone (what PCL's segment() does).
void BM_RansacPlane_FastFit(benchmark::State& state) {
  const auto& s = scene();
  wb::PlaneFitOptions opt;
  opt.distance_mm = s.distance_mm;
  opt.max_iterations = 10000;
  wb::PlaneFit fit;
  for (auto _ : state) fit = wb::fitPlaneFast(wb::InputPoints(*s.cloud), opt, wb::Progress::none());
  planeError({fit.plane[0], fit.plane[1], fit.plane[2], fit.plane[3]}, state);
  state.counters["inliers"] = double(fit.inliers);
}

// The papers' configuration: SACSegmentation, RANSAC, 10000 iterations, optimised coefficients.
void BM_RansacPlane_Pcl10000(benchmark::State& state) {
  const auto& s = scene();
  pcl::ModelCoefficients coefficients;
  std::size_t inliers = 0;
  for (auto _ : state) {
    pcl::SACSegmentation<pcl::PointXYZ> seg;
    seg.setOptimizeCoefficients(true);
    seg.setModelType(pcl::SACMODEL_PLANE);
    seg.setMethodType(pcl::SAC_RANSAC);
    seg.setDistanceThreshold(s.distance_mm);
    seg.setMaxIterations(10000);
    seg.setInputCloud(s.cloud->points);
    pcl::PointIndices idx;
    seg.segment(idx, coefficients);
    inliers = idx.indices.size();
  }
  planeError(std::vector<double>(coefficients.values.begin(), coefficients.values.end()), state);
  state.counters["inliers"] = double(inliers);
}

// Statistical outlier removal, k = 50, 1 sigma (the peer: PCL 24 s on these machines).
void BM_StatisticalOutlierK50_Ours(benchmark::State& state) {
  const auto& s = scene();
  std::size_t kept = 0;
  for (auto _ : state) kept = runStage("statistical_outlier", {{"k", 50}, {"std_mul", 1.0}}, *s.cloud).kept.size();
  state.counters["kept"] = double(kept);
}

void BM_StatisticalOutlierK50_Pcl(benchmark::State& state) {
  const auto& s = scene();
  std::size_t kept = 0;
  for (auto _ : state) {
    pcl::StatisticalOutlierRemoval<pcl::PointXYZ> sor;
    sor.setInputCloud(s.cloud->points);
    sor.setMeanK(50);
    sor.setStddevMulThresh(1.0);
    pcl::Indices idx;
    sor.filter(idx);
    kept = idx.size();
  }
  state.counters["kept"] = double(kept);
}

// Radius outlier removal with seed 000's values (2.5 mm, 12 neighbours).
void BM_RadiusOutlier_Ours(benchmark::State& state) {
  const auto& s = scene();
  std::size_t kept = 0;
  for (auto _ : state)
    kept = runStage("radius_outlier", {{"radius_mm", 2.5}, {"min_neighbors", 12}}, *s.cloud).kept.size();
  state.counters["kept"] = double(kept);
}

void BM_RadiusOutlier_Pcl(benchmark::State& state) {
  const auto& s = scene();
  std::size_t kept = 0;
  for (auto _ : state) {
    pcl::RadiusOutlierRemoval<pcl::PointXYZ> ror;
    ror.setInputCloud(s.cloud->points);
    ror.setRadiusSearch(2.5);
    ror.setMinNeighborsInRadius(12);
    pcl::Indices idx;
    ror.filter(idx);
    kept = idx.size();
  }
  state.counters["kept"] = double(kept);
}

// Normals from the 30 nearest points. The peer is pcl::NormalEstimation (one
// thread, like our run under taskset); the largest angle between the two
// results is a counter of ours.
void BM_NormalsK30_Ours(benchmark::State& state) {
  const auto& s = scene();
  wb::NormalsOptions opt;
  opt.k = 30;
  opt.threads = 1;
  wb::NormalsResult r;
  for (auto _ : state) r = wb::estimateNormals(wb::InputPoints(*s.cloud), opt, wb::Progress::none());
  if (std::getenv("WB_BENCH_NO_CHECK")) return;  // profiling ours alone: skip the comparison with PCL's normals
  opt.use_pcl = true;
  const wb::NormalsResult peer = wb::estimateNormals(wb::InputPoints(*s.cloud), opt, wb::Progress::none());
  double worst = 0;
  for (std::size_t i = 0; i < r.normals.size(); i += 97)
    worst = std::max(worst, std::acos(std::min(1.0f, std::abs(r.normals[i].dot(peer.normals[i])))) * 180 / M_PI);
  state.counters["max_angle_to_pcl_deg"] = worst;
}

void BM_NormalsK30_Pcl(benchmark::State& state) {
  const auto& s = scene();
  for (auto _ : state) {
    pcl::NormalEstimation<pcl::PointXYZ, pcl::Normal> ne;
    ne.setInputCloud(s.cloud->points);
    ne.setSearchMethod(pcl::search::KdTree<pcl::PointXYZ>::Ptr(new pcl::search::KdTree<pcl::PointXYZ>(false)));
    ne.setKSearch(30);
    pcl::PointCloud<pcl::Normal> out;
    ne.compute(out);
    benchmark::DoNotOptimize(out.data());
  }
}

}  // namespace

BENCHMARK(BM_PassThrough_Ours)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_PassThrough_Pcl)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_CropBox_Ours)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_CropBox_Pcl)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_VoxelGrid1mm_Ours)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_VoxelGrid1mm_Pcl)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_VoxelGrid1mmPreview_Ours)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_VoxelGrid1mmPreview_Pcl)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_RansacPlane_FastStage)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_RansacPlane_FastFit)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_RansacPlane_Pcl10000)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1)
    ->Repetitions(3)
    ->ReportAggregatesOnly(true);

BENCHMARK(BM_StatisticalOutlierK50_Ours)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1)
    ->Repetitions(3)
    ->ReportAggregatesOnly(true);
BENCHMARK(BM_StatisticalOutlierK50_Pcl)->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(1);
BENCHMARK(BM_RadiusOutlier_Ours)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1)
    ->Repetitions(3)
    ->ReportAggregatesOnly(true);
BENCHMARK(BM_RadiusOutlier_Pcl)->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(1);
BENCHMARK(BM_NormalsK30_Ours)->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(3)->ReportAggregatesOnly(true);
BENCHMARK(BM_NormalsK30_Pcl)->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(1);

BENCHMARK_MAIN();
