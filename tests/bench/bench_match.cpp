// Seam matching (issue 18, DESIGN §6: 2,000 points against 10 models <= 50 ms
// on one core): ours (default and paper004) against PCL's
// IterativeClosestPoint on the same observation and models, each model
// matched from the same start PCL gets (the observation's centroid on the
// model's). Counters: the chosen model right (1) or not, and the matched
// path's RMS distance to the truth (mm).
#include <benchmark/benchmark.h>
#include <pcl/registration/icp.h>

#include <algorithm>

#include "algorithms/planning/seam_matcher.h"
#include "tests/unit/planning/seam_match_test_util.h"

namespace {

using namespace wb;

// Ten models (the test library without the spatial S and the corner), an
// observation of 60 % of the S seam moved by 20 deg and 50 mm, 0.1 mm noise,
// 5 % outliers.
struct Scene {
  SeamModelLibrary lib;
  test::Observed obs;
  const SeamModel* truth = nullptr;
  Scene() {
    lib = test::testLibrary();
    lib.models.erase(
        std::remove_if(lib.models.begin(), lib.models.end(),
                       [](const SeamModel& m) { return m.name == "spatial-S150" || m.name == "corner-60"; }),
        lib.models.end());
    truth = lib.find("S150-A12");
    obs = test::observe(*truth, 0.05, 0.6, 2000, 20, 50, 0.1, 0.05, 7);
  }
  double pathRms(const Eigen::Isometry3d& model_T_observed) const {
    return test::pathError(*truth, model_T_observed.inverse(), obs.observed_T_model).rms;
  }
};

const Scene& scene() {
  static const Scene s;
  return s;
}

void run(benchmark::State& state, const char* method) {
  const Scene& s = scene();
  SeamMatchResult r;
  for (auto _ : state) {
    r = matchSeam(s.obs.points, s.lib, {{"method", method}}, "bench", Progress::none());
    benchmark::DoNotOptimize(r);
  }
  state.counters["right_model"] = r.model == s.truth->name ? 1 : 0;
  state.counters["path_rms_mm"] = s.pathRms(r.model_T_observed);
}

void BM_MatchDefault(benchmark::State& state) { run(state, "default"); }
void BM_MatchPaper004(benchmark::State& state) { run(state, "paper004"); }

// PCL's point-to-point ICP per model (max correspondence 10 mm, 50
// iterations, the observation's centroid on the model's as the guess), the
// model with the smallest fitness score chosen.
void BM_PclIterativeClosestPoint(benchmark::State& state) {
  const Scene& s = scene();
  pcl::PointCloud<pcl::PointXYZ>::Ptr src(new pcl::PointCloud<pcl::PointXYZ>);
  Eigen::Vector3d co = Eigen::Vector3d::Zero();
  for (const auto& p : s.obs.points) {
    src->push_back(pcl::PointXYZ(float(p.x()), float(p.y()), float(p.z())));
    co += p;
  }
  co /= double(s.obs.points.size());
  std::vector<pcl::PointCloud<pcl::PointXYZ>::Ptr> targets;
  std::vector<Eigen::Vector3d> centres;
  for (const auto& m : s.lib.models) {
    pcl::PointCloud<pcl::PointXYZ>::Ptr t(new pcl::PointCloud<pcl::PointXYZ>);
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for (const auto& p : m.points) {
      t->push_back(pcl::PointXYZ(float(p.x()), float(p.y()), float(p.z())));
      c += p;
    }
    targets.push_back(t);
    centres.push_back(c / double(m.points.size()));
  }
  std::string chosen;
  Eigen::Isometry3d best_T = Eigen::Isometry3d::Identity();
  for (auto _ : state) {
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < targets.size(); ++k) {
      pcl::IterativeClosestPoint<pcl::PointXYZ, pcl::PointXYZ> icp;
      icp.setInputSource(src);
      icp.setInputTarget(targets[k]);
      icp.setMaxCorrespondenceDistance(10);
      icp.setMaximumIterations(50);
      icp.setTransformationEpsilon(1e-10);
      pcl::PointCloud<pcl::PointXYZ> aligned;
      Eigen::Matrix4f guess = Eigen::Matrix4f::Identity();
      guess.block<3, 1>(0, 3) = (centres[k] - co).cast<float>();
      icp.align(aligned, guess);
      const double f = icp.getFitnessScore();
      if (f < best) {
        best = f;
        chosen = s.lib.models[k].name;
        best_T.matrix() = icp.getFinalTransformation().cast<double>();
      }
    }
    benchmark::DoNotOptimize(best);
  }
  state.counters["right_model"] = chosen == s.truth->name ? 1 : 0;
  state.counters["path_rms_mm"] = s.pathRms(best_T);
}

BENCHMARK(BM_MatchDefault)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MatchPaper004)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PclIterativeClosestPoint)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
