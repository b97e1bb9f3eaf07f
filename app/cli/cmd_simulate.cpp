#include <cstdio>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>

#include "algorithms/core/atomic_file.h"
#include "algorithms/core/error.h"
#include "algorithms/core/json_output.h"
#include "algorithms/core/param_flags.h"
#include "algorithms/io/cloud_io.h"
#include "algorithms/simulation/frame_simulator.h"
#include "algorithms/simulation/scan_simulator.h"
#include "algorithms/vision/frame_io.h"
#include "app/cli/commands.h"

namespace wb::cli {
namespace {

// PREFIX_part, or DIR/part when the prefix names a folder ("out/" -> out/left.png).
std::string outputName(const std::string& prefix, const std::string& part) {
  if (!prefix.empty() && prefix.back() == '/') return prefix + part;
  return prefix + "_" + part;
}

std::string png(const cv::Mat& image, const std::string& path) { return vision::encodeImage(image, ".png", path); }

std::string baseName(const std::string& path) { return std::filesystem::path(path).filename().string(); }

std::string shapeList() {
  std::string s;
  for (const auto& n : simulatorShapes()) s += (s.empty() ? "" : "|") + n;
  return s;
}

}  // namespace

std::string helpSimulate() {
  std::string h =
      "usage: weldbench-cli simulate SHAPE [options] -o SCAN.pcd --truth TRUTH.json [--json FILE|-]\n"
      "       weldbench-cli simulate SHAPE [options] --frame PREFIX [--truth TRUTH.json] [--json FILE|-]\n"
      "       weldbench-cli simulate SHAPE [options] --stereo PREFIX [--truth TRUTH.json] [--json FILE|-]\n\n"
      "Makes a deterministic, realistic scan (one camera, hidden surfaces removed, range noise along the ray,\n"
      "incidence-dependent density, background table, outliers) and its ground truth; or a rendered frame of the\n"
      "same camera (grey image, organised cloud, intrinsics, pixel labels, the seams in 3-D and in pixels); or a\n"
      "stereo pair of two such cameras either side of it.\n"
      "JSON keys: shape, output, truth, points, params; frames and pairs: files, image_size, render.\n\n"
      "  --output, -o <file>            the scan, .pcd or .ply\n"
      "  --truth <file>                 the ground-truth JSON (required with -o; default PREFIX_truth.json)\n"
      "  --frame <prefix>               PREFIX.png, PREFIX.pcd (organised), PREFIX.yaml, PREFIX_labels.png\n"
      "                                 (0 background, 1 weld, 2 plate A, 3 plate B), PREFIX_truth.json\n"
      "  --stereo <prefix>              PREFIX_left.png, PREFIX_right.png, PREFIX_stereo.yaml (K1 D1 K2 D2 R T,\n"
      "                                 x_right = R x_left + T, mm), PREFIX_left_labels.png, PREFIX_right_labels.png,\n"
      "                                 PREFIX_truth.json (left camera frame); a PREFIX ending in / is a folder:\n"
      "                                 DIR/left.png, DIR/right.png, DIR/stereo.yaml, ...\n";
  for (const auto& shape : simulatorShapes()) {
    const StageDecl& d = simulatorDecl(shape);
    h += "\n" + shape + ": " + d.help + "\n" + describeOptions(d);
  }
  const StageDecl& r = frameRenderDecl();
  h += std::string("\nwith --frame or --stereo, every shape: ") + r.help + "\n" + describeOptions(r);
  return h;
}

int runSimulate(const Args& args) {
  const std::string shape = args.requirePositional(0, "SHAPE (" + shapeList() + ")");
  const StageDecl& decl = simulatorDecl(shape);
  const StageDecl& render = frameRenderDecl();
  std::vector<std::string> allowed = {"output", "truth", "frame", "stereo"};
  for (const auto& p : decl.params) allowed.push_back(p.key);
  for (const auto& p : render.params) allowed.push_back(p.key);
  args.checkKnownOptions(allowed);
  args.checkPositionalCount(1);
  const int modes = args.has("output") + args.has("frame") + args.has("stereo");
  if (modes == 0) throwInput("simulate", "missing -o SCAN.pcd, --frame PREFIX or --stereo PREFIX");
  if (modes > 1) throwInput("simulate", "give one of -o, --frame and --stereo");
  const nlohmann::json params = args.validatedValues(decl, "simulate " + shape);

  if (args.has("output")) {
    for (const auto& p : render.params)
      if (args.has(p.key)) throwInput("simulate", flagName(p.key) + " applies to --frame and --stereo only");
    if (!args.has("truth")) throwInput("simulate", "missing --truth TRUTH.json");
    const std::string out = args.get("output"), truthPath = args.get("truth");
    checkCloudOutputName(out);
    checkOutputs(args, {{out, "-o"}, {truthPath, "--truth"}});
    const SimulatedScan scan = namingFlags({&decl}, [&] { return simulate(shape, params); });
    AtomicFileSet files;  // the scan, its truth and the JSON, or none of them
    writeCloud(*scan.cloud, out, files);
    files.add(truthPath, dumpJson(scan.truth) + "\n");
    nlohmann::json j = {
        {"shape", shape}, {"output", out}, {"truth", truthPath}, {"points", scan.cloud->size()}, {"params", params}};
    emitJson(args, j, files);
    return kExitOk;
  }

  const bool stereo = args.has("stereo");
  const std::string what = stereo ? "--stereo" : "--frame";
  const std::string prefix = args.get(stereo ? "stereo" : "frame");
  if (prefix.empty()) throwInput("simulate", what + " needs a prefix");
  nlohmann::json all = params;
  all.update(args.validatedValues(render, "simulate " + shape));
  const std::string truthPath = args.has("truth") ? args.get("truth") : outputName(prefix, "truth.json");
  std::vector<std::string> files;
  if (stereo) {
    files = {outputName(prefix, "left.png"),         outputName(prefix, "right.png"),
             outputName(prefix, "stereo.yaml"),      outputName(prefix, "left_labels.png"),
             outputName(prefix, "right_labels.png"), truthPath};
  } else {
    files = {prefix + ".png", prefix + ".pcd", prefix + ".yaml", outputName(prefix, "labels.png"), truthPath};
  }
  std::vector<NamedOutput> named;
  for (const auto& f : files) named.push_back({f, what});
  checkOutputs(args, named);

  // The labels, the truth and the JSON are staged together; the images, cloud
  // and YAML are written by the frame writers (each atomic) and removed again
  // if the staged set cannot be committed.
  AtomicFileSet staged;
  nlohmann::json j = {{"shape", shape}, {"truth", truthPath}, {"files", files}, {"params", params}};
  if (stereo) {
    SimulatedStereo pair = namingFlags({&decl, &render}, [&] { return simulateStereo(shape, all); });
    pair.truth["images"] = {{"left", baseName(files[0])}, {"right", baseName(files[1])}};
    pair.truth["labels_images"] = {{"left", baseName(files[3])}, {"right", baseName(files[4])}};
    staged.add(files[3], png(pair.left.labels, files[3]));
    staged.add(files[4], png(pair.right.labels, files[4]));
    staged.add(truthPath, dumpJson(pair.truth, 1) + "\n");
    vision::StereoPair out;
    out.left = pair.left.frame.image;
    out.right = pair.right.frame.image;
    out.calibration.left = pair.left.frame.intrinsics;
    out.calibration.right = pair.right.frame.intrinsics;
    out.calibration.R = pair.R;
    out.calibration.T = pair.T;
    out.source = pair.left.frame.source;
    j["points"] = pair.truth["points"];
    j["image_size"] = pair.truth["image_size"];
    j["render"] = pair.truth["render"];
    j["stereo"] = prefix;
    vision::writeStereoPair(out, files[0], files[1], files[2]);
  } else {
    SimulatedFrame frame = namingFlags({&decl, &render}, [&] { return simulateFrame(shape, all); });
    frame.truth["image"] = baseName(files[0]);
    frame.truth["labels_image"] = baseName(files[3]);
    staged.add(files[3], png(frame.labels, files[3]));
    staged.add(truthPath, dumpJson(frame.truth, 1) + "\n");
    j["points"] = frame.truth["points"];
    j["image_size"] = frame.truth["image_size"];
    j["render"] = frame.truth["render"];
    j["frame"] = prefix;
    vision::writeFrame(prefix, frame.frame);
  }
  try {
    emitJson(args, j, staged);
  } catch (...) {
    for (int i = 0; i < 3; ++i) std::remove(files[i].c_str());
    throw;
  }
  return kExitOk;
}

}  // namespace wb::cli
