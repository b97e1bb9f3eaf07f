// Edges and edge chains on a 5 MP rendered frame (DESIGN §6: edges and chains <= 60 ms on one core), beside
// cv::Canny on the same smoothed image and thresholds; the stereo seam (seed 004 §3) on the simulator's S seam
// pair beside cv::StereoSGBM over the same disparity range on the same rectified pair; the weld skeleton
// (seed 003 §2.1.3: thinning, main path, smoothing, 3x3 median depth) of a 1920 x 1200 weld mask; the
// segmentation network (DESIGN §6: <= 150 ms on 1920 x 1200, one core) beside the edge-chain seam on the same frame.
#include <benchmark/benchmark.h>

#include "algorithms/simulation/frame_simulator.h"
#include "algorithms/vision/edge_chains.h"
#include "algorithms/vision/edges.h"
#include "algorithms/vision/seam_lift.h"
#include "algorithms/vision/stereo_seam.h"
#include "algorithms/vision/weld_segmenter.h"
#include "algorithms/vision/weld_skeleton.h"

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

namespace {

// The pipe frame with 0.0984 mm pixels: 2236 x 2236 = 5.0 MP.
const cv::Mat& image() {
  static const cv::Mat im = wb::simulateFrame("pipe", {{"seed", 1}, {"spacing_mm", 0.0984}}).frame.image;
  return im;
}

void BM_EdgesOurs(benchmark::State& state) {
  const wb::vision::EdgeOptions o;
  for (auto _ : state) benchmark::DoNotOptimize(wb::vision::detectEdges(image(), o));
  state.counters["megapixels"] = image().total() / 1e6;
}

void BM_EdgesCanny(benchmark::State& state) {
  const wb::vision::EdgeOptions o;
  for (auto _ : state) benchmark::DoNotOptimize(wb::vision::cannyEdges(image(), o));
}

void BM_EdgesAndChains(benchmark::State& state) {
  const wb::vision::EdgeOptions o;
  const wb::vision::ChainOptions c;
  std::size_t chains = 0;
  for (auto _ : state) {
    const auto map = wb::vision::detectEdges(image(), o);
    chains = wb::vision::linkEdgeChains(map.edges, map.direction_deg, c).size();
  }
  state.counters["chains"] = static_cast<double>(chains);
}

// The seam page's live preview (issue 15 item 8: edges within 100 ms on a 2 MP image while a threshold slider
// moves): vision::findSeamEdges, the step the page runs on its worker thread for each new value (edges and chains,
// default thresholds), on the pipe frame at the simulator's default 0.15 mm pixels (1467 x 1467 = 2.15 MP), over
// the whole image and in the ROI round the seam that gui_seam_page draws (508, 716, 451 x 226); cv::Canny on the
// whole image beside it. The page adds a copy of the edges into an image-sized mask and its QImage (not timed here).
const cv::Mat& image2mp() {
  static const cv::Mat im = wb::simulateFrame("pipe", {{"seed", 1}}).frame.image;
  return im;
}

void seamPreview(benchmark::State& state, cv::Rect roi) {
  const wb::vision::EdgeOptions e;
  wb::vision::ChainOptions c;
  c.roi = roi;
  std::size_t chains = 0, edgePixels = 0;
  for (auto _ : state) {
    const auto found = wb::vision::findSeamEdges(image2mp(), e, c);
    chains = found.chains.size();
    edgePixels = static_cast<std::size_t>(cv::countNonZero(found.map.edges));
  }
  state.counters["megapixels"] = image2mp().total() / 1e6;
  state.counters["chains"] = static_cast<double>(chains);
  state.counters["edge_px"] = static_cast<double>(edgePixels);
}
void BM_SeamPreview2MP(benchmark::State& state) { seamPreview(state, cv::Rect()); }
void BM_SeamPreview2MP_Roi(benchmark::State& state) { seamPreview(state, cv::Rect(508, 716, 451, 226)); }
// A threshold slider moving: the upper threshold changes, the smoothing and the crop stay, so the gradients of the
// preview before are reused (as the page does) and only the suppression, hysteresis and chains run again.
void BM_SeamPreview2MP_ThresholdMoved(benchmark::State& state) {
  wb::vision::EdgeOptions e;
  const wb::vision::ChainOptions c;
  const auto previous = wb::vision::findSeamEdges(image2mp(), e, c);
  int step = 0;
  std::size_t chains = 0;
  for (auto _ : state) {
    e.high_gradient = 20 + (step++ % 10);
    const auto found = wb::vision::findSeamEdges(image2mp(), e, c, &previous);
    if (!found.reused_gradients) state.SkipWithError("the gradients were not reused");
    chains = found.chains.size();
  }
  state.counters["chains"] = static_cast<double>(chains);
}
void BM_SeamPreview2MP_Canny(benchmark::State& state) {
  const wb::vision::EdgeOptions o;
  for (auto _ : state) benchmark::DoNotOptimize(wb::vision::cannyEdges(image2mp(), o));
  state.counters["megapixels"] = image2mp().total() / 1e6;
}

// The S seam pair as simulate narrow-seam --path s_curve --stereo renders it (827 x 1133 each).
const wb::vision::StereoPair& pair() {
  static const wb::vision::StereoPair p = [] {
    const wb::SimulatedStereo s = wb::simulateStereo("narrow-seam", {{"path", "s_curve"}, {"seed", 1}});
    wb::vision::StereoPair out;
    out.left = s.left.frame.image, out.right = s.right.frame.image;
    out.calibration.left = s.left.frame.intrinsics, out.calibration.right = s.right.frame.intrinsics;
    out.calibration.R = s.R, out.calibration.T = s.T;
    return out;
  }();
  return p;
}

// Both search the disparities of depths 300-600 mm (the seam is at about 400 mm): d = 355-711 px.
constexpr double kNearMm = 300, kFarMm = 600;

void stereoSeam(benchmark::State& state, const char* method) {
  const auto o = wb::vision::stereoSeamOptionsFrom(
      wb::validateParams(wb::vision::stereoSeamDecl(),
                         {{"method", method}, {"min_depth_mm", kNearMm}, {"max_depth_mm", kFarMm}}, "bench"),
      wb::validateParams(wb::traj::bsplineFitDecl(), nlohmann::json::object(), "bench"));
  pair();  // rendered once, outside the timing
  std::size_t matches = 0;
  std::map<std::string, double> timing;  // of the last run, ms (wall clock)
  for (auto _ : state) {
    const auto seam = wb::vision::findStereoSeam(pair(), o, "pair");
    matches = seam.matches, timing = seam.timing_ms;
  }
  state.counters["matches"] = static_cast<double>(matches);
  for (const auto& [stage, ms] : timing) state.counters[stage + "_ms"] = ms;
  state.counters["megapixels"] = 2 * pair().left.total() / 1e6;
}
void BM_StereoSeamDefault(benchmark::State& state) { stereoSeam(state, "default"); }
void BM_StereoSeamPaper004(benchmark::State& state) { stereoSeam(state, "paper004"); }

// Dense semi-global matching of the whole rectified pair over the same disparities (rounded up to 16).
void BM_StereoSGBM(benchmark::State& state) {
  const auto& p = pair();
  const auto r = wb::vision::rectifyStereo(p.calibration, p.left.size(), "pair");
  cv::Mat l, rr;
  cv::remap(p.left, l, r.map1x, r.map1y, cv::INTER_LINEAR);
  cv::remap(p.right, rr, r.map2x, r.map2y, cv::INTER_LINEAR);
  const double fb = r.focal_px * r.baseline_mm;
  const int dmin = static_cast<int>(fb / kFarMm), dmax = static_cast<int>(fb / kNearMm) + 1;
  const int num = (dmax - dmin + 15) / 16 * 16;
  auto sgbm = cv::StereoSGBM::create(dmin, num, 5);
  cv::Mat disparity;
  for (auto _ : state) sgbm->compute(l, rr, disparity);
  state.counters["disparities"] = num;
  state.counters["valid_pixels_pct"] = 100.0 * cv::countNonZero(disparity >= 16 * dmin) / double(disparity.total());
}

// A weld mask as a segmentation network gives it: a curved band 12 px wide across a 1920 x 1200 image,
// y = 600 + 250 sin(2 pi (x - 300) / 1400) + 0.0002 (x - 960)^2 for x in [300, 1620] (a skeleton of about
// 1.5 k px), with a frame whose organised cloud is a tilted plane at 400-500 mm.
struct SkeletonScene {
  cv::Mat mask;
  wb::vision::Frame frame;
};
const SkeletonScene& skeletonScene() {
  static const SkeletonScene s = [] {
    SkeletonScene out;
    out.mask = cv::Mat::zeros(1200, 1920, CV_8UC1);
    std::vector<cv::Point> curve;
    for (int i = 0; i <= 13200; ++i) {
      const double x = 300 + 0.1 * i;
      const double y = 600 + 250 * std::sin(2 * M_PI * (x - 300) / 1400) + 0.0002 * (x - 960) * (x - 960);
      curve.emplace_back(cvRound(16 * x), cvRound(16 * y));
    }
    cv::polylines(out.mask, std::vector<std::vector<cv::Point>>{curve}, false, 255, 12, cv::LINE_8, 4);
    auto& f = out.frame;
    f.intrinsics.K << 2000, 0, 960, 0, 2000, 600, 0, 0, 1;
    f.intrinsics.width = 1920, f.intrinsics.height = 1200;
    f.points = pcl::PointCloud<pcl::PointXYZ>(1920, 1200);
    for (int v = 0; v < 1200; ++v)
      for (int u = 0; u < 1920; ++u) {
        const float z = static_cast<float>(400 + 100.0 * v / 1200);
        f.points.at(u, v) = pcl::PointXYZ((u - 960) * z / 2000, (v - 600) * z / 2000, z);
      }
    return out;
  }();
  return s;
}

void weldSkeleton(benchmark::State& state, wb::vision::SkeletonSmoothing method) {
  const auto& s = skeletonScene();
  wb::vision::WeldSkeletonOptions o;
  o.method = method;
  std::size_t points = 0, skeleton = 0;
  std::map<std::string, double> timing;  // of the last run, ms (wall clock)
  for (auto _ : state) {
    const auto w = wb::vision::extractWeldSkeleton(s.mask, &s.frame, o);
    points = w.points.size(), skeleton = w.skeleton_px, timing = w.timing_ms;
  }
  state.counters["points"] = static_cast<double>(points);
  state.counters["skeleton_px"] = static_cast<double>(skeleton);
  for (const auto& [stage, ms] : timing) state.counters[stage + "_ms"] = ms;
}
void BM_WeldSkeleton(benchmark::State& state) { weldSkeleton(state, wb::vision::SkeletonSmoothing::Default); }
void BM_WeldSkeletonPaper003(benchmark::State& state) { weldSkeleton(state, wb::vision::SkeletonSmoothing::Paper003); }

}  // namespace

// A curved V-groove seen at 0.1 mm per pixel through a 192 x 120 mm field: 1920 x 1200, seed 003's camera.
const wb::SimulatedFrame& groove1920() {
  static const wb::SimulatedFrame f = wb::simulateFrame(
      "curved-vgroove", {{"seed", 1}, {"spacing_mm", 0.1}, {"fov_width_mm", 192}, {"fov_height_mm", 120}});
  return f;
}

void BM_WeldSegmenter(benchmark::State& state) {
  const wb::vision::WeldSegmenter net;
  const cv::Mat& im = groove1920().frame.image;
  std::size_t pixels = 0;
  for (auto _ : state) pixels = net.segment(im).mask_pixels;
  state.counters["megapixels"] = im.total() / 1e6;
  state.counters["mask_pixels"] = static_cast<double>(pixels);
}

void BM_WeldSegmenterAndSkeleton(benchmark::State& state) {
  const wb::vision::WeldSegmenter net;
  const auto& f = groove1920();
  for (auto _ : state) {
    const auto seg = net.segment(f.frame.image);
    benchmark::DoNotOptimize(wb::vision::extractWeldSkeleton(seg.mask, &f.frame, {}, "bench"));
  }
}

// The peer on the same frame: the edge-chain seam (seed 001), whole image, no ROI.
void BM_MonoSeamSameFrame(benchmark::State& state) {
  const auto& f = groove1920();
  for (auto _ : state) {
    try {
      benchmark::DoNotOptimize(wb::vision::findMonoSeam(f.frame, wb::vision::SeamOptions{}, "bench"));
    } catch (const std::exception& e) {
      state.SkipWithError(e.what());
      break;
    }
  }
}

BENCHMARK(BM_WeldSegmenter)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();
BENCHMARK(BM_WeldSegmenterAndSkeleton)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();
BENCHMARK(BM_MonoSeamSameFrame)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();
BENCHMARK(BM_StereoSeamDefault)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();
BENCHMARK(BM_StereoSeamPaper004)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();
BENCHMARK(BM_StereoSGBM)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();
BENCHMARK(BM_EdgesOurs)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_EdgesCanny)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_EdgesAndChains)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SeamPreview2MP)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();
BENCHMARK(BM_SeamPreview2MP_ThresholdMoved)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();
BENCHMARK(BM_SeamPreview2MP_Roi)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();
BENCHMARK(BM_SeamPreview2MP_Canny)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();
BENCHMARK(BM_WeldSkeleton)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();
BENCHMARK(BM_WeldSkeletonPaper003)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();
BENCHMARK_MAIN();
