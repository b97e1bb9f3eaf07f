// RANSAC line, cylinder and cone, ours against pcl::SACSegmentation on the same
// points: a simulated steel mesh (seed 000's scene, 0.15 mm spacing) with its
// table removed by our RANSAC plane (threshold 6 mm, keep outliers), i.e. the
// four bars, their supports and the outliers. Both find one model with 1000
// iterations at most; the counters give each fit's error against the
// simulator's truth (axis angle in degrees, axis offset and radius error in
// mm; for lines, the angle only: a line through a bar's visible surface lies
// off the axis). PCL's cylinder needs every point's normal: its time is given
// with and without the normal estimation (k = 20).
//
// RANSAC cone against pcl::SACSegmentationFromNormals (SACMODEL_CONE,
// SAC_RANSAC, optimised coefficients, normal distance weight 0.1, opening
// angle limits 5..80 deg, as PCL's cone tutorial configures it) on the three
// blocks of a simulated cone-block scan (0.15 mm spacing, 0.03 mm noise, 1 %
// outliers), each cut out by a box around its true axis: the cone and the
// top face's ring ("Cone"), and the same crops with the top face removed
// first by our RANSAC plane (threshold 0.15 mm, keep outliers; "ConeNoTop",
// as PCL's cylinder tutorial removes the plane before the cylinder). Both
// fit one cone per block with 1000 iterations at most, threshold 0.15 mm
// (5 sigma); counters: apex error (mean, worst), axis and half-angle errors
// (worst) against the truth. PCL's time with and without its normals
// (k = 20); ours estimates the sampled points' normals inside.
//   taskset -c 0 ./bench_ransac_shapes
//   GLIBC_TUNABLES=glibc.malloc.mmap_threshold=4294967296:glibc.malloc.trim_threshold=4294967296 taskset -c 0
//   ./bench_ransac_shapes
#include <benchmark/benchmark.h>
#include <pcl/ModelCoefficients.h>
#include <pcl/PointIndices.h>
#include <pcl/features/normal_3d.h>
#include <pcl/sample_consensus/method_types.h>
#include <pcl/sample_consensus/model_types.h>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/sac_segmentation.h>

#include <cmath>
#include <cstdio>

#include "algorithms/core/params.h"
#include "algorithms/recipe/builtin_stages.h"
#include "algorithms/segmentation/ransac_shape_stage.h"
#include "algorithms/simulation/scan_simulator.h"

namespace {

struct Bars {
  std::shared_ptr<wb::Cloud> cloud;  // the mesh without its table
  nlohmann::json truth;
};

wb::StageResult runStage(const std::string& type, const nlohmann::json& given, const wb::Cloud& cloud) {
  const wb::Stage* stage = wb::builtinStages().find(type);
  const nlohmann::json p = wb::validateParams(stage->decl(), given, "bench");
  return stage->run(wb::InputPoints(cloud), p, wb::Progress::none());
}

const Bars& bars() {
  static const Bars b = [] {
    Bars out;
    const wb::SimulatedScan scan = wb::simulate("mesh", {{"spacing_mm", 0.15}});
    out.truth = scan.truth;
    const auto r = runStage("ransac_plane", {{"distance_mm", 6.0}, {"keep", "outliers"}}, *scan.cloud);
    out.cloud = scan.cloud->subset(r.kept);
    std::printf("scene: %zu points, %zu after removing the table\n", scan.cloud->size(), out.cloud->size());
    return out;
  }();
  return b;
}

Eigen::Vector3d v3(const nlohmann::json& j) {
  return Eigen::Vector3d(j[0].get<double>(), j[1].get<double>(), j[2].get<double>());
}

struct AxisError {
  double angle_deg = 1e9, offset_mm = 1e9, radius_mm = 1e9;
};

// Error against the truth bar whose axis is nearest in angle and offset.
AxisError axisError(const Eigen::Vector3d& p, const Eigen::Vector3d& d, double radius) {
  AxisError best;
  for (const auto& bar : bars().truth["bars"]) {
    const Eigen::Vector3d bd = v3(bar["direction"]), bp = v3(bar["point"]);
    AxisError e;
    e.angle_deg = std::acos(std::min(1.0, std::fabs(bd.dot(d.normalized())))) * 180.0 / M_PI;
    e.offset_mm = (p - bp).cross(bd).norm();
    e.radius_mm = std::fabs(radius - 0.5 * bar["diameter_mm"].get<double>());
    if (e.angle_deg + e.offset_mm < best.angle_deg + best.offset_mm) best = e;
  }
  return best;
}

void report(benchmark::State& state, const AxisError& e, std::size_t inliers, bool withRadius) {
  state.counters["angle_deg"] = e.angle_deg;
  if (withRadius) {
    state.counters["offset_mm"] = e.offset_mm;
    state.counters["radius_err_mm"] = e.radius_mm;
  }
  state.counters["inliers"] = double(inliers);
}

void BM_Line_Ours(benchmark::State& state) {
  const Bars& b = bars();
  nlohmann::json m;
  for (auto _ : state) {
    auto r = runStage("ransac_line", {{"distance_mm", 10.0}, {"max_iterations", 1000}}, *b.cloud);
    m = r.model["models"][0];
    benchmark::DoNotOptimize(r);
  }
  report(state, axisError(v3(m["point"]), v3(m["direction"]), 0), m["inliers"].get<std::size_t>(), false);
}

void BM_Line_Pcl(benchmark::State& state) {
  const Bars& b = bars();
  pcl::ModelCoefficients c;
  pcl::PointIndices in;
  for (auto _ : state) {
    pcl::SACSegmentation<pcl::PointXYZ> seg;
    seg.setOptimizeCoefficients(true);
    seg.setModelType(pcl::SACMODEL_LINE);
    seg.setMethodType(pcl::SAC_RANSAC);
    seg.setDistanceThreshold(10.0);
    seg.setMaxIterations(1000);
    seg.setInputCloud(b.cloud->points);
    seg.segment(in, c);
  }
  report(state,
         axisError(Eigen::Vector3d(c.values[0], c.values[1], c.values[2]),
                   Eigen::Vector3d(c.values[3], c.values[4], c.values[5]), 0),
         in.indices.size(), false);
}

void BM_Cylinder_Ours(benchmark::State& state) {
  const Bars& b = bars();
  nlohmann::json m;
  for (auto _ : state) {
    auto r = runStage("ransac_cylinder",
                      {{"distance_mm", 0.5}, {"max_iterations", 1000}, {"min_radius_mm", 3.0}, {"max_radius_mm", 10.0}},
                      *b.cloud);
    m = r.model["models"][0];
    benchmark::DoNotOptimize(r);
  }
  report(state, axisError(v3(m["point"]), v3(m["direction"]), m["radius_mm"].get<double>()),
         m["inliers"].get<std::size_t>(), true);
}

pcl::PointCloud<pcl::Normal>::Ptr pclNormals() {
  pcl::NormalEstimation<pcl::PointXYZ, pcl::Normal> ne;
  ne.setInputCloud(bars().cloud->points);
  ne.setSearchMethod(pcl::search::KdTree<pcl::PointXYZ>::Ptr(new pcl::search::KdTree<pcl::PointXYZ>));
  ne.setKSearch(20);
  pcl::PointCloud<pcl::Normal>::Ptr normals(new pcl::PointCloud<pcl::Normal>);
  ne.compute(*normals);
  return normals;
}

void cylinderPcl(benchmark::State& state, bool withNormals) {
  const Bars& b = bars();
  static const pcl::PointCloud<pcl::Normal>::Ptr cached = pclNormals();
  pcl::ModelCoefficients c;
  pcl::PointIndices in;
  for (auto _ : state) {
    const pcl::PointCloud<pcl::Normal>::Ptr normals = withNormals ? pclNormals() : cached;
    pcl::SACSegmentationFromNormals<pcl::PointXYZ, pcl::Normal> seg;
    seg.setOptimizeCoefficients(true);
    seg.setModelType(pcl::SACMODEL_CYLINDER);
    seg.setMethodType(pcl::SAC_RANSAC);
    seg.setNormalDistanceWeight(0.1);
    seg.setDistanceThreshold(0.5);
    seg.setRadiusLimits(3.0, 10.0);
    seg.setMaxIterations(1000);
    seg.setInputCloud(b.cloud->points);
    seg.setInputNormals(normals);
    seg.segment(in, c);
  }
  if (c.values.size() != 7) {
    state.SkipWithError("PCL found no cylinder");
    return;
  }
  report(state,
         axisError(Eigen::Vector3d(c.values[0], c.values[1], c.values[2]),
                   Eigen::Vector3d(c.values[3], c.values[4], c.values[5]), c.values[6]),
         in.indices.size(), true);
}
void BM_Cylinder_Pcl_WithNormals(benchmark::State& state) { cylinderPcl(state, true); }
void BM_Cylinder_Pcl_GivenNormals(benchmark::State& state) { cylinderPcl(state, false); }

constexpr double kConeThresholdMm = 0.15;

struct ConeBlocks {
  std::vector<std::shared_ptr<wb::Cloud>> blocks;  // one crop per block
  std::vector<pcl::PointCloud<pcl::Normal>::Ptr> normals;
  std::vector<std::shared_ptr<wb::Cloud>> cones;  // the crops without their top face
  std::vector<pcl::PointCloud<pcl::Normal>::Ptr> cone_normals;
  nlohmann::json truth;  // the truth's "cones", in the same order
};

pcl::PointCloud<pcl::Normal>::Ptr pclNormalsOf(const pcl::PointCloud<pcl::PointXYZ>::Ptr& points) {
  pcl::NormalEstimation<pcl::PointXYZ, pcl::Normal> ne;
  ne.setInputCloud(points);
  ne.setSearchMethod(pcl::search::KdTree<pcl::PointXYZ>::Ptr(new pcl::search::KdTree<pcl::PointXYZ>));
  ne.setKSearch(20);
  pcl::PointCloud<pcl::Normal>::Ptr normals(new pcl::PointCloud<pcl::Normal>);
  ne.compute(*normals);
  return normals;
}

const ConeBlocks& coneBlocks() {
  static const ConeBlocks b = [] {
    ConeBlocks out;
    const wb::SimulatedScan scan =
        wb::simulate("cones", {{"seed", 4}, {"spacing_mm", 0.15}, {"noise_mm", 0.03}, {"outlier_fraction", 0.01}});
    out.truth = scan.truth["cones"];
    std::size_t total = 0, cone_points = 0;
    for (const auto& c : out.truth) {
      const Eigen::Vector3d apex = v3(c["apex"]), axis = v3(c["axis"]);
      const double reach = c["radius_mm"].get<double>() - 1, depth = c["depth_mm"].get<double>();
      wb::Indices idx;
      for (std::size_t i = 0; i < scan.cloud->size(); ++i) {
        const Eigen::Vector3d w = (*scan.cloud->points)[i].getVector3fMap().cast<double>() - apex;
        const double h = w.dot(axis);
        if (h >= -2 && h <= depth + 2 && (w - h * axis).norm() <= reach) idx.push_back(int(i));
      }
      out.blocks.push_back(scan.cloud->subset(idx));
      out.normals.push_back(pclNormalsOf(out.blocks.back()->points));
      total += idx.size();
      const auto top =
          runStage("ransac_plane", {{"distance_mm", kConeThresholdMm}, {"keep", "outliers"}}, *out.blocks.back());
      out.cones.push_back(out.blocks.back()->subset(top.kept));
      out.cone_normals.push_back(pclNormalsOf(out.cones.back()->points));
      cone_points += top.kept.size();
    }
    std::printf("cone scene: %zu points, %zu in the three block crops, %zu without the top faces\n", scan.cloud->size(),
                total, cone_points);
    return out;
  }();
  return b;
}

void reportCones(benchmark::State& state, const std::vector<Eigen::Vector3d>& apex,
                 const std::vector<Eigen::Vector3d>& axis, const std::vector<double>& half_angle_deg) {
  const ConeBlocks& b = coneBlocks();
  double sum = 0, worst = 0, axis_worst = 0, angle_worst = 0;
  for (std::size_t k = 0; k < apex.size(); ++k) {
    const double e = (apex[k] - v3(b.truth[k]["apex"])).norm();
    sum += e, worst = std::max(worst, e);
    // PCL's axis may point either way: the angle between the lines.
    const double c = std::fabs(axis[k].normalized().dot(v3(b.truth[k]["axis"])));
    axis_worst = std::max(axis_worst, std::acos(std::min(1.0, c)) * 180.0 / M_PI);
    angle_worst = std::max(angle_worst, std::fabs(half_angle_deg[k] - b.truth[k]["half_angle_deg"].get<double>()));
  }
  state.counters["apex_err_mean_mm"] = sum / double(apex.size());
  state.counters["apex_err_max_mm"] = worst;
  state.counters["axis_err_max_deg"] = axis_worst;
  state.counters["angle_err_max_deg"] = angle_worst;
}

void coneOurs(benchmark::State& state, bool topRemoved) {
  const ConeBlocks& b = coneBlocks();
  std::vector<Eigen::Vector3d> apex, axis;
  std::vector<double> angle;
  for (auto _ : state) {
    apex.clear(), axis.clear(), angle.clear();
    for (const auto& block : topRemoved ? b.cones : b.blocks) {
      auto r = runStage("ransac_cone", {{"distance_mm", kConeThresholdMm}, {"max_iterations", 1000}}, *block);
      const auto& m = r.model["models"][0];
      apex.push_back(v3(m["apex"])), axis.push_back(v3(m["axis"]));
      angle.push_back(m["half_angle_deg"].get<double>());
      benchmark::DoNotOptimize(r);
    }
  }
  reportCones(state, apex, axis, angle);
}

void BM_Cone_Ours(benchmark::State& state) { coneOurs(state, false); }
void BM_ConeNoTop_Ours(benchmark::State& state) { coneOurs(state, true); }

void conePcl(benchmark::State& state, bool withNormals, bool topRemoved) {
  const ConeBlocks& b = coneBlocks();
  const auto& blocks = topRemoved ? b.cones : b.blocks;
  const auto& given = topRemoved ? b.cone_normals : b.normals;
  std::vector<Eigen::Vector3d> apex, axis;
  std::vector<double> angle;
  for (auto _ : state) {
    apex.clear(), axis.clear(), angle.clear();
    for (std::size_t k = 0; k < blocks.size(); ++k) {
      const auto normals = withNormals ? pclNormalsOf(blocks[k]->points) : given[k];
      pcl::SACSegmentationFromNormals<pcl::PointXYZ, pcl::Normal> seg;
      seg.setOptimizeCoefficients(true);
      seg.setModelType(pcl::SACMODEL_CONE);
      seg.setMethodType(pcl::SAC_RANSAC);
      seg.setNormalDistanceWeight(0.1);
      seg.setDistanceThreshold(kConeThresholdMm);
      seg.setMinMaxOpeningAngle(5 * M_PI / 180, 80 * M_PI / 180);
      seg.setMaxIterations(1000);
      seg.setInputCloud(blocks[k]->points);
      seg.setInputNormals(normals);
      pcl::PointIndices in;
      pcl::ModelCoefficients c;
      seg.segment(in, c);
      if (c.values.size() != 7) {
        state.SkipWithError("PCL found no cone");
        return;
      }
      apex.emplace_back(c.values[0], c.values[1], c.values[2]);
      axis.emplace_back(c.values[3], c.values[4], c.values[5]);
      angle.push_back(c.values[6] * 180.0 / M_PI);  // PCL's "opening angle" is the half-angle
    }
  }
  reportCones(state, apex, axis, angle);
}
void BM_Cone_Pcl_WithNormals(benchmark::State& state) { conePcl(state, true, false); }
void BM_Cone_Pcl_GivenNormals(benchmark::State& state) { conePcl(state, false, false); }
void BM_ConeNoTop_Pcl_WithNormals(benchmark::State& state) { conePcl(state, true, true); }
void BM_ConeNoTop_Pcl_GivenNormals(benchmark::State& state) { conePcl(state, false, true); }

}  // namespace

BENCHMARK(BM_Line_Ours)->Unit(benchmark::kMillisecond)->Repetitions(3)->ReportAggregatesOnly(true);
BENCHMARK(BM_Line_Pcl)->Unit(benchmark::kMillisecond)->Repetitions(3)->ReportAggregatesOnly(true);
BENCHMARK(BM_Cylinder_Ours)->Unit(benchmark::kMillisecond)->Repetitions(3)->ReportAggregatesOnly(true);
BENCHMARK(BM_Cylinder_Pcl_WithNormals)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1)
    ->Repetitions(3)
    ->ReportAggregatesOnly(true);
BENCHMARK(BM_Cylinder_Pcl_GivenNormals)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1)
    ->Repetitions(3)
    ->ReportAggregatesOnly(true);
BENCHMARK(BM_Cone_Ours)->Unit(benchmark::kMillisecond)->Repetitions(3)->ReportAggregatesOnly(true);
BENCHMARK(BM_Cone_Pcl_WithNormals)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1)
    ->Repetitions(3)
    ->ReportAggregatesOnly(true);
BENCHMARK(BM_Cone_Pcl_GivenNormals)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1)
    ->Repetitions(3)
    ->ReportAggregatesOnly(true);
BENCHMARK(BM_ConeNoTop_Ours)->Unit(benchmark::kMillisecond)->Repetitions(3)->ReportAggregatesOnly(true);
BENCHMARK(BM_ConeNoTop_Pcl_WithNormals)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1)
    ->Repetitions(3)
    ->ReportAggregatesOnly(true);
BENCHMARK(BM_ConeNoTop_Pcl_GivenNormals)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1)
    ->Repetitions(3)
    ->ReportAggregatesOnly(true);
BENCHMARK_MAIN();
