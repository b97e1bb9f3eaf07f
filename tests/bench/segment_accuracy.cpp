// A report, not a test (label bench; CI does not run it): the shipped segmentation network on the fixed
// validation frames (issue 19), the tables in algorithms/vision/README.md:
// frames rendered from seeds and clutter training never saw (render_data.py
// --split validation: seeds from 1000000, cables in every other frame), listed
// with their exact options in resources/models/weld_validation_frames.json and
// rendered again here (the simulator is deterministic). Truth: the renderer's
// per-pixel labels (weld = PixelClass::Weld).

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include "algorithms/core/error.h"
#include "algorithms/simulation/frame_simulator.h"
#include "algorithms/vision/seam_lift.h"
#include "algorithms/vision/weld_segmenter.h"
#include "algorithms/vision/weld_skeleton.h"

namespace {

using namespace wb::vision;

struct Confusion {
  double tp = 0, fp = 0, fn = 0, tn = 0;
  void add(const cv::Mat& pred, const cv::Mat& truth) {
    const double t = cv::countNonZero(truth), p = cv::countNonZero(pred), both = cv::countNonZero(pred & truth);
    tp += both;
    fp += p - both;
    fn += t - both;
    tn += static_cast<double>(truth.total()) - t - (p - both);
  }
  double weldIou() const { return tp / std::max(1.0, tp + fp + fn); }
  double backgroundIou() const { return tn / std::max(1.0, tn + fp + fn); }
  double miou() const { return 0.5 * (weldIou() + backgroundIou()); }
  double precision() const { return tp / std::max(1.0, tp + fp); }
  double recall() const { return tp / std::max(1.0, tp + fn); }
  double mpa() const { return 0.5 * (recall() + tn / std::max(1.0, tn + fp)); }
};

// Distance from q to the polyline through the visible stretches of `pts`.
template <class P>
double toPolyline(const P& q, const std::vector<P>& pts, const std::vector<int>& visible) {
  double best = 1e300;
  for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
    if (!visible[i] || !visible[i + 1]) continue;
    const P d = pts[i + 1] - pts[i];
    const double len2 = d.dot(d);
    const double t = len2 > 0 ? std::clamp((q - pts[i]).dot(d) / len2, 0.0, 1.0) : 0.0;
    const P e = q - (pts[i] + t * d);
    best = std::min(best, std::sqrt(e.dot(e)));
  }
  return best;
}

struct Rms {
  double sum = 0;
  std::size_t n = 0, frames = 0, failed = 0;
  void add(double d) {
    sum += d * d;
    ++n;
  }
  double value() const { return n ? std::sqrt(sum / n) : NAN; }
};

// The skeleton's samples against the truth seam in the image (px) and its lifted
// points against the seam in 3-D (mm), beside the classic edge-chain seam (seed 001,
// algorithms/vision/seam_lift.h) on the same frames.
void skeletonTable(bool truthMask) {
  std::ifstream in(WB_SOURCE_DIR "/resources/models/weld_validation_frames.json");
  if (!in.good()) return;
  const auto frames = nlohmann::json::parse(in)["frames"];
  const WeldSegmenter net;
  std::map<std::string, Rms> px, mm, classic;
  for (const auto& f : frames) {
    const std::string shape = f["shape"].get<std::string>();
    const wb::SimulatedFrame sim = wb::simulateFrame(shape, f["params"]);
    if (sim.truth["seams"].empty()) continue;  // the T-joint's bead has no seam line in the truth
    {
      // The curved V-groove's truth seam is its root, which the camera does not see: nothing to compare with.
      const auto vis = sim.truth["seams"][0]["visible"].get<std::vector<int>>();
      if (std::count(vis.begin(), vis.end(), 1) < 2) continue;
    }
    const auto& seam = sim.truth["seams"][0];
    std::vector<Eigen::Vector2d> truth_px;
    std::vector<Eigen::Vector3d> truth_mm;
    std::vector<int> visible = seam["visible"].get<std::vector<int>>();
    for (const auto& q : seam["pixels"]) truth_px.emplace_back(q[0].get<double>(), q[1].get<double>());
    for (const auto& q : seam["points"])
      truth_mm.emplace_back(q[0].get<double>(), q[1].get<double>(), q[2].get<double>());
    ++px[shape].frames;
    ++classic[shape].frames;
    try {
      const cv::Mat mask = truthMask ? cv::Mat((sim.labels == static_cast<int>(wb::PixelClass::Weld)))
                                     : net.segment(sim.frame.image).mask;
      const WeldSkeleton sk = extractWeldSkeleton(mask, &sim.frame, {}, "frame");
      for (const auto& q : sk.samples) px[shape].add(toPolyline(Eigen::Vector2d(q.x, q.y), truth_px, visible));
      for (const auto& q : sk.points) mm[shape].add(toPolyline(q, truth_mm, visible));
    } catch (const wb::InputError&) {
      ++px[shape].failed;
    }
    try {
      const MonoSeam ms = findMonoSeam(sim.frame, SeamOptions{}, "frame");
      for (const auto& q : ms.points) classic[shape].add(toPolyline(q, truth_mm, visible));
    } catch (const wb::InputError&) {
      ++classic[shape].failed;
    }
  }
  std::printf(
      "| frames | network: skeleton RMS (px) | network: 3-D RMS (mm) | failed | edge chains (seed 001): 3-D RMS (mm) | "
      "failed |\n| --- | --- | --- | --- | --- | --- |\n");
  for (const auto& [k, r] : px)
    std::printf("| %s (%zu) | %.2f | %.3f | %zu | %.3f | %zu |\n", k.c_str(), r.frames, r.value(), mm[k].value(),
                r.failed, classic[k].value(), classic[k].failed);
}

void maskTable() {
  std::ifstream in(WB_SOURCE_DIR "/resources/models/weld_validation_frames.json");
  if (!in.good()) return;
  const auto frames = nlohmann::json::parse(in)["frames"];
  const WeldSegmenter net;
  std::map<std::string, Confusion> by_shape, by_clutter;
  Confusion all;
  for (const auto& f : frames) {
    const std::string shape = f["shape"].get<std::string>();
    const wb::SimulatedFrame sim = wb::simulateFrame(shape, f["params"]);
    const cv::Mat truth = sim.labels == static_cast<int>(wb::PixelClass::Weld);
    const WeldSegmentation seg = net.segment(sim.frame.image);
    const cv::Mat pred = seg.mask > 0;
    all.add(pred, truth);
    by_shape[shape].add(pred, truth);
    const bool cables = f["params"].value("clutter_cables", 0) > 0;
    by_clutter[cables ? "with cables (never trained on)" : "without cables"].add(pred, truth);
  }
  auto row = [](const std::string& name, const Confusion& c) {
    std::printf("| %s | %.3f | %.3f | %.3f | %.3f | %.3f | %.3f |\n", name.c_str(), c.miou(), c.weldIou(), c.mpa(),
                c.precision(), c.recall(), c.backgroundIou());
  };
  std::printf(
      "| frames | mIoU | weld IoU | MPA | precision | recall | background IoU |\n| --- | --- | --- | --- | --- | --- | "
      "--- |\n");
  for (const auto& [k, c] : by_shape) row(k, c);
  for (const auto& [k, c] : by_clutter) row(k, c);
  row("all " + std::to_string(frames.size()), all);
  // Seed 003, Table 1 and §2.1.2 (its improved U-Net on its own images): mIoU 0.887, MPA 0.954,
  // precision 0.937, recall 0.944; issue 19's goal: mIoU 0.92, MPA 0.96, precision and recall 0.95.
  std::printf("| seed 003 (its own images) | 0.887 | | 0.954 | 0.937 | 0.944 | |\n");
}

}  // namespace

int main() {
  maskTable();
  skeletonTable(false);
  skeletonTable(true);
  return 0;
}
