// weldbench-cli seam: the seam from one frame (image + organised cloud +
// intrinsics; DESIGN §4.1, seed 001 §4.1-4.2).
#include <sstream>

#include "algorithms/core/atomic_file.h"
#include "algorithms/core/error.h"
#include "algorithms/vision/frame_io.h"
#include "algorithms/vision/seam_lift.h"
#include "app/cli/commands.h"
#include "calibration/pose/pose_csv.h"

namespace wb::cli {
namespace {

cv::Rect parseRoi(const std::string& text, const cv::Size& image) {
  std::vector<int> v;
  std::istringstream in(text);
  std::string field;
  while (std::getline(in, field, ',')) {
    char* end = nullptr;
    const long x = std::strtol(field.c_str(), &end, 10);
    if (field.empty() || *end != '\0') throwInput("--roi", "'" + field + "' is not a whole number (expected x,y,w,h)");
    v.push_back(static_cast<int>(x));
  }
  if (v.size() != 4) throwInput("--roi", "expected four numbers x,y,w,h in pixels, got " + std::to_string(v.size()));
  const cv::Rect roi(v[0], v[1], v[2], v[3]);
  if (roi.width <= 0 || roi.height <= 0) throwInput("--roi", "width and height must be positive");
  if ((roi & cv::Rect(0, 0, image.width, image.height)) != roi)
    throwInput("--roi", text + " is not inside the " + std::to_string(image.width) + " x " +
                            std::to_string(image.height) + " image");
  return roi;
}

nlohmann::json point(const Eigen::Vector3d& p) { return vec3(p.x(), p.y(), p.z()); }

}  // namespace

std::string helpSeam() {
  return "usage: weldbench-cli seam --image I.png --cloud ORG.pcd --intrinsics CAM.yaml [--method default|paper001]\n"
         "                          [--roi x,y,w,h] -o SEAM.csv [--json FILE|-]\n\n"
         "The seam from one frame (seed 001 §4.1-4.2): edges (two-class non-maximum suppression, hysteresis),\n"
         "edge chains (Eq. 11), each chain pixel lifted to 3-D through the organised cloud where the depth\n"
         "profile across it has its groove, a least-squares B-spline. Writes SEAM.csv (x,y,z in mm, camera frame,\n"
         "in order along the seam). JSON keys: points, chains (each pixels, length_px), curve (degree,\n"
         "control_points), fit_rms_mm, length_mm, interpolated, timing_ms.\n\n"
         "options:\n"
         "  --image <file>                 the grey or colour image\n"
         "  --cloud <file>                 its organised point map (.pcd), or a depth image (16-bit PNG, float TIFF)\n"
         "  --intrinsics <file>            the camera's YAML (camera_matrix, distortion_coefficients, size)\n"
         "  --roi <x,y,w,h>                the region of interest in pixels (default: the whole image)\n"
         "  --output, -o <file>            the seam points, CSV x,y,z (required)\n"
         "  --json <file|->                the JSON result (default: stdout)\n\n" +
         describeOptions(vision::monoSeamDecl()) + describeOptions(traj::bsplineFitDecl());
}

int runSeam(const Args& args) {
  std::vector<std::string> allowed = {"image", "cloud", "intrinsics", "roi", "output"};
  for (const auto* d : {&vision::monoSeamDecl(), &traj::bsplineFitDecl()})
    for (const auto& p : d->params) allowed.push_back(p.key);
  args.checkKnownOptions(allowed);
  args.checkPositionalCount(0);
  for (const char* k : {"image", "cloud", "intrinsics"})
    if (!args.has(k)) throwInput("seam", std::string("missing --") + k);
  if (!args.has("output")) throwInput("seam", "missing -o SEAM.csv");
  const nlohmann::json params = args.validatedValues(vision::monoSeamDecl(), "seam");
  const nlohmann::json fitParams = args.validatedValues(traj::bsplineFitDecl(), "seam");
  const std::string out = args.get("output");
  checkOutputs(args, {{out, "-o"}});

  const vision::Frame frame = vision::readFrame(args.get("image"), args.get("cloud"), args.get("intrinsics"));
  vision::SeamOptions options = vision::seamOptionsFrom(params, fitParams);
  if (args.has("roi")) options.chains.roi = parseRoi(args.get("roi"), frame.image.size());
  const vision::MonoSeam seam = vision::findMonoSeam(frame, options, args.get("image"));
  AtomicFileSet files;  // the seam and the JSON, or neither
  files.add(out, calib::formatPointsCsv(seam.points));

  nlohmann::json j;
  j["output"] = out;
  j["method"] = params["method"];
  j["points"] = seam.points.size();
  nlohmann::json chains = nlohmann::json::array();
  for (const auto& c : seam.chains) {
    nlohmann::json px = nlohmann::json::array();
    for (const auto& p : c.pixels) px.push_back({p.x, p.y});
    chains.push_back({{"pixels", std::move(px)}, {"length_px", c.length()}});
  }
  j["chains"] = std::move(chains);
  j["candidate_chains"] = seam.candidate_chains;
  j["lifted"] = seam.lifted.size();
  j["interpolated"] = seam.interpolated;
  j["rejected"] = seam.rejected;
  nlohmann::json control = nlohmann::json::array();
  for (const auto& q : seam.fit.curve.control()) control.push_back(point(q));
  j["curve"] = {{"degree", seam.fit.curve.degree()}, {"closed", seam.fit.curve.closed()}, {"control_points", control}};
  j["fit_rms_mm"] = seam.fit.rms_mm;
  j["fit_max_mm"] = seam.fit.max_mm;
  j["length_mm"] = seam.length_mm;
  j["timing_ms"] = seam.timing_ms;
  emitJson(args, j, files);
  return kExitOk;
}

}  // namespace wb::cli
