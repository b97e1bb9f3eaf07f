#include <cstdio>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>

#include "algorithms/core/atomic_file.h"
#include "algorithms/core/error.h"
#include "algorithms/io/cloud_io.h"
#include "algorithms/simulation/frame_simulator.h"
#include "algorithms/simulation/scan_simulator.h"
#include "algorithms/vision/frame_io.h"
#include "app/cli/commands.h"

namespace wb::cli {
namespace {

// An output's folder must exist before the work starts.
void checkOutput(const std::string& path, const std::string& what) {
  if (path.empty()) throwInput("simulate", "--" + what + " needs a file name");
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  if (!parent.empty() && !std::filesystem::is_directory(parent))
    throwInput(path, "cannot write the " + what + ": folder " + parent.string() + " does not exist");
}

// PREFIX_part, or DIR/part when the prefix names a folder ("out/" -> out/left.png).
std::string outputName(const std::string& prefix, const std::string& part) {
  if (!prefix.empty() && prefix.back() == '/') return prefix + part;
  return prefix + "_" + part;
}

// Files written beside their targets first and renamed together, so that a
// failure leaves none of them.
class StagedFiles {
 public:
  ~StagedFiles() { rollback(); }
  void stage(const std::string& path, const std::string& bytes) {
    const std::string tmp = path + ".tmp-sim";
    std::ofstream out(tmp, std::ios::binary);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    out.close();
    staged_.push_back({tmp, path});
    if (!out) throwInput(path, "cannot write the file");
  }
  // Renames every staged file; on a failure removes those already renamed too.
  void commit() {
    std::vector<std::string> done;
    for (const auto& [tmp, path] : staged_) {
      if (std::rename(tmp.c_str(), path.c_str()) != 0) {
        for (const auto& d : done) std::remove(d.c_str());
        throwInput(path, "cannot write the file");
      }
      done.push_back(path);
    }
    staged_.clear();
  }
  void rollback() {
    for (const auto& s : staged_) std::remove(s.first.c_str());
    staged_.clear();
  }

 private:
  std::vector<std::pair<std::string, std::string>> staged_;
};

std::string png(const cv::Mat& image, const std::string& path) {
  std::vector<unsigned char> bytes;
  if (!cv::imencode(".png", image, bytes)) throwInput(path, "cannot encode the PNG image");
  return std::string(bytes.begin(), bytes.end());
}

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
  const int modes = args.has("output") + args.has("frame") + args.has("stereo");
  if (modes == 0) throwInput("simulate", "missing -o SCAN.pcd, --frame PREFIX or --stereo PREFIX");
  if (modes > 1) throwInput("simulate", "give one of -o, --frame and --stereo");
  const nlohmann::json params = validateParams(decl, args.declaredValues(decl), "simulate " + shape);

  if (args.has("output")) {
    for (const auto& p : render.params)
      if (args.has(p.key)) throwInput("simulate", "--" + p.key + " applies to --frame and --stereo only");
    if (!args.has("truth")) throwInput("simulate", "missing --truth TRUTH.json");
    const std::string out = args.get("output"), truthPath = args.get("truth");
    checkOutput(out, "output");
    checkOutput(truthPath, "truth");
    const SimulatedScan scan = simulate(shape, params);
    writeCloud(*scan.cloud, out);
    writeFileAtomically(truthPath, scan.truth.dump(2) + "\n");
    nlohmann::json j = {
        {"shape", shape}, {"output", out}, {"truth", truthPath}, {"points", scan.cloud->size()}, {"params", params}};
    emitJson(args, j);
    return kExitOk;
  }

  const bool stereo = args.has("stereo");
  const std::string prefix = args.get(stereo ? "stereo" : "frame");
  if (prefix.empty()) throwInput("simulate", std::string("--") + (stereo ? "stereo" : "frame") + " needs a prefix");
  nlohmann::json all = params;
  all.update(validateParams(render, args.declaredValues(render), "simulate " + shape));
  const std::string truthPath = args.has("truth") ? args.get("truth") : outputName(prefix, "truth.json");
  std::vector<std::string> files;
  if (stereo) {
    files = {outputName(prefix, "left.png"),         outputName(prefix, "right.png"),
             outputName(prefix, "stereo.yaml"),      outputName(prefix, "left_labels.png"),
             outputName(prefix, "right_labels.png"), truthPath};
  } else {
    files = {prefix + ".png", prefix + ".pcd", prefix + ".yaml", outputName(prefix, "labels.png"), truthPath};
  }
  for (const auto& f : files) checkOutput(f, stereo ? "stereo" : "frame");

  StagedFiles staged;
  nlohmann::json j = {{"shape", shape}, {"truth", truthPath}, {"files", files}, {"params", params}};
  if (stereo) {
    SimulatedStereo pair = simulateStereo(shape, all);
    pair.truth["images"] = {{"left", baseName(files[0])}, {"right", baseName(files[1])}};
    pair.truth["labels_images"] = {{"left", baseName(files[3])}, {"right", baseName(files[4])}};
    staged.stage(files[3], png(pair.left.labels, files[3]));
    staged.stage(files[4], png(pair.right.labels, files[4]));
    staged.stage(truthPath, pair.truth.dump(1) + "\n");
    vision::StereoPair out;
    out.left = pair.left.frame.image;
    out.right = pair.right.frame.image;
    out.calibration.left = pair.left.frame.intrinsics;
    out.calibration.right = pair.right.frame.intrinsics;
    out.calibration.R = pair.R;
    out.calibration.T = pair.T;
    out.source = pair.left.frame.source;
    vision::writeStereoPair(out, files[0], files[1], files[2]);
    try {
      staged.commit();
    } catch (...) {
      for (int i = 0; i < 3; ++i) std::remove(files[i].c_str());
      throw;
    }
    j["points"] = pair.truth["points"];
    j["image_size"] = pair.truth["image_size"];
    j["render"] = pair.truth["render"];
    j["stereo"] = prefix;
  } else {
    SimulatedFrame frame = simulateFrame(shape, all);
    frame.truth["image"] = baseName(files[0]);
    frame.truth["labels_image"] = baseName(files[3]);
    staged.stage(files[3], png(frame.labels, files[3]));
    staged.stage(truthPath, frame.truth.dump(1) + "\n");
    vision::writeFrame(prefix, frame.frame);
    try {
      staged.commit();
    } catch (...) {
      for (int i = 0; i < 3; ++i) std::remove(files[i].c_str());
      throw;
    }
    j["points"] = frame.truth["points"];
    j["image_size"] = frame.truth["image_size"];
    j["render"] = frame.truth["render"];
    j["frame"] = prefix;
  }
  emitJson(args, j);
  return kExitOk;
}

}  // namespace wb::cli
