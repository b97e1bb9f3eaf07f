// weldbench-cli seam: the seam from one frame (image + organised cloud +
// intrinsics; DESIGN §4.1, seed 001 §4.1-4.2) or from a stereo pair (left and
// right images + stereo.yaml; seed 004 §3), the form chosen by --image or
// --left/--right.
#include <sstream>

#include "algorithms/core/atomic_file.h"
#include "algorithms/core/error.h"
#include "algorithms/vision/frame_io.h"
#include "algorithms/vision/seam_lift.h"
#include "algorithms/vision/stereo_seam.h"
#include "app/cli/commands.h"
#include "calibration/pose/pose_csv.h"

namespace wb::cli {
namespace {

cv::Rect parseRoi(const std::string& text, const cv::Size& image);

// --roi x,y,w,h (pixels) or --roi grey[:TAU] (seed 004 §3.1.2 on `image`, or on --roi-image, the left image
// taken at high exposure).
cv::Rect parseRoi(const Args& args, const cv::Mat& image, const std::string& imagePath) {
  const std::string text = args.get("roi");
  if (text == "grey" || text.rfind("grey:", 0) == 0) {
    double tau = vision::kDarkRoiThreshold;
    if (text.size() > 5) {
      char* end = nullptr;
      tau = std::strtod(text.c_str() + 5, &end);
      if (*end != '\0' || !(tau > 0 && tau <= 255))
        throwInput("--roi", "'" + text.substr(5) + "' is not a grey threshold in (0, 255] (expected grey or grey:80)");
    }
    if (!args.has("roi_image")) return vision::darkRegionRoi(image, tau, vision::kDarkRoiMarginPx, imagePath);
    const std::string high = args.get("roi_image");
    const cv::Mat bright = vision::readImage(high);
    if (bright.size() != image.size())
      throwInput(high, "is " + std::to_string(bright.cols) + " x " + std::to_string(bright.rows) + " but " + imagePath +
                           " is " + std::to_string(image.cols) + " x " + std::to_string(image.rows));
    return vision::darkRegionRoi(bright, tau, vision::kDarkRoiMarginPx, high);
  }
  if (args.has("roi_image")) throwInput("--roi-image", "is used with --roi grey (the grey-level rule) only");
  return parseRoi(text, image.size());
}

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

// The keys both forms write: chains, curve, fit and timing.
void seamKeys(nlohmann::json& j, const std::vector<vision::EdgeChain>& chainList, const traj::BSplineFit& fit,
              double lengthMm, const std::map<std::string, double>& timing) {
  nlohmann::json chains = nlohmann::json::array();
  for (const auto& c : chainList) {
    nlohmann::json px = nlohmann::json::array();
    for (const auto& p : c.pixels) px.push_back({p.x, p.y});
    chains.push_back({{"pixels", std::move(px)}, {"length_px", c.length()}});
  }
  j["chains"] = std::move(chains);
  nlohmann::json control = nlohmann::json::array();
  for (const auto& q : fit.curve.control()) control.push_back(point(q));
  j["curve"] = {{"degree", fit.curve.degree()}, {"closed", fit.curve.closed()}, {"control_points", control}};
  j["fit_rms_mm"] = fit.rms_mm;
  j["fit_max_mm"] = fit.max_mm;
  j["length_mm"] = lengthMm;
  j["timing_ms"] = timing;
}

// The ROI searched, [x, y, w, h] in the (left) image's pixels; the whole image when none was given.
nlohmann::json roiJson(const cv::Rect& roi, const cv::Size& image) {
  const cv::Rect r = roi.empty() ? cv::Rect(0, 0, image.width, image.height) : roi;
  return {r.x, r.y, r.width, r.height};
}

int runStereoSeam(const Args& args) {
  std::vector<std::string> allowed = {"left", "right", "stereo", "roi", "roi_image", "output"};
  for (const auto* d : {&vision::stereoSeamDecl(), &traj::bsplineFitDecl()})
    for (const auto& p : d->params) allowed.push_back(p.key);
  args.checkKnownOptions(allowed);
  args.checkPositionalCount(0);
  for (const char* k : {"left", "right", "stereo"})
    if (!args.has(k))
      throwInput("seam", std::string("missing --") + k + " (the stereo form needs --left, --right and --stereo)");
  if (!args.has("output")) throwInput("seam", "missing -o SEAM.csv");
  const nlohmann::json params = args.validatedValues(vision::stereoSeamDecl(), "seam");
  const nlohmann::json fitParams = args.validatedValues(traj::bsplineFitDecl(), "seam");
  const std::string out = args.get("output");
  checkOutputs(args, {{out, "-o"}});

  const vision::StereoPair pair = vision::readStereoPair(args.get("left"), args.get("right"), args.get("stereo"));
  vision::StereoSeamOptions options = vision::stereoSeamOptionsFrom(params, fitParams);
  if (args.has("roi_image") && !args.has("roi")) throwInput("--roi-image", "needs --roi grey (the grey-level rule)");
  if (args.has("roi")) options.chains.roi = parseRoi(args, pair.left, args.get("left"));
  // Rectification problems are the calibration's; the seam's are the left image's.
  const vision::StereoSeam seam = vision::findStereoSeam(pair, options, args.get("left"), args.get("stereo"));
  AtomicFileSet files;
  files.add(out, calib::formatPointsCsv(seam.points));

  nlohmann::json j;
  j["output"] = out;
  j["method"] = params["method"];
  j["points"] = seam.points.size();
  j["matches"] = seam.matches;
  j["match_candidates"] = seam.candidates;
  j["disparity_range_px"] = {seam.min_disparity_px, seam.max_disparity_px};
  j["candidate_chains"] = seam.candidate_chains;
  j["triangulated"] = seam.triangulated.size();
  j["roi"] = roiJson(options.chains.roi, pair.left.size());
  j["rejected"] = seam.rejected;
  seamKeys(j, seam.chains, seam.fit, seam.length_mm, seam.timing_ms);
  emitJson(args, j, files);
  return kExitOk;
}

}  // namespace

std::string helpSeam() {
  return "usage: weldbench-cli seam --image I.png --cloud ORG.pcd --intrinsics CAM.yaml [--method default|paper001]\n"
         "                          [--roi x,y,w,h|grey[:TAU] [--roi-image HIGH.png]] -o SEAM.csv [--json FILE|-]\n"
         "       weldbench-cli seam --left L.png --right R.png --stereo STEREO.yaml [--method default|paper004]\n"
         "                          [--roi x,y,w,h|grey[:TAU] [--roi-image HIGH.png]] -o SEAM.csv [--json FILE|-]\n\n"
         "The seam from one frame (seed 001 §4.1-4.2): edges (two-class non-maximum suppression, hysteresis),\n"
         "edge chains (Eq. 11), each chain pixel lifted to 3-D through the organised cloud where the depth\n"
         "profile across it has its groove, a least-squares B-spline. Writes SEAM.csv (x,y,z in mm, camera frame,\n"
         "in order along the seam). JSON keys: points, chains (each pixels, length_px), curve (degree,\n"
         "control_points), fit_rms_mm, length_mm, interpolated, timing_ms.\n\n"
         "The seam from a stereo pair (seed 004 §3): rectification (cv::stereoRectify), edge chains beside the\n"
         "seam's dark line on the rectified left image, sparse NCC matching along the rows (Eq. 7) with a\n"
         "left-right check and sub-pixel disparity, triangulation (Eqs. 4-6), outliers along the chain dropped,\n"
         "the B-spline. SEAM.csv is in the LEFT camera's frame (mm). The ROI is in the left image as given.\n"
         "JSON keys: the ones above (chains in rectified left pixels) and matches, match_candidates,\n"
         "disparity_range_px.\n\n"
         "options:\n"
         "  --image <file>                 the grey or colour image\n"
         "  --cloud <file>                 its organised point map (.pcd), or a depth image (16-bit PNG, float TIFF)\n"
         "  --intrinsics <file>            the camera's YAML (camera_matrix, distortion_coefficients, size)\n"
         "  --left <file>, --right <file>  the stereo pair's images\n"
         "  --stereo <file>                the pair's calibration (K1 D1 K2 D2 R T, as cv::stereoCalibrate)\n"
         "  --roi <x,y,w,h|grey[:TAU]>     the region of interest in pixels (default: the whole image), or by seed\n"
         "                                 004's grey-level rule (§3.1.2): the image binarised below TAU (default\n"
         "                                 80), the dark region spanning the longest distance, its box + 10 px\n"
         "  --roi-image <file>             with --roi grey: the (left) image taken at high exposure, where the\n"
         "                                 plates saturate and the seam stays dark, to apply the rule to\n"
         "  --output, -o <file>            the seam points, CSV x,y,z (required)\n"
         "  --json <file|->                the JSON result (default: stdout)\n\n"
         "one frame:\n" +
         describeOptions(vision::monoSeamDecl()) + "\nstereo pair:\n" + describeOptions(vision::stereoSeamDecl()) +
         "\n" + describeOptions(traj::bsplineFitDecl());
}

int runSeam(const Args& args) {
  if (args.has("left") || args.has("right") || args.has("stereo")) {
    if (args.has("image") || args.has("cloud") || args.has("intrinsics"))
      throwInput("seam", "give --image (one frame) or --left/--right/--stereo (a stereo pair), not both");
    return runStereoSeam(args);
  }
  std::vector<std::string> allowed = {"image", "cloud", "intrinsics", "roi", "roi_image", "output"};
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
  if (args.has("roi_image") && !args.has("roi")) throwInput("--roi-image", "needs --roi grey (the grey-level rule)");
  if (args.has("roi")) options.chains.roi = parseRoi(args, frame.image, args.get("image"));
  const vision::MonoSeam seam = vision::findMonoSeam(frame, options, args.get("image"));
  AtomicFileSet files;  // the seam and the JSON, or neither
  files.add(out, calib::formatPointsCsv(seam.points));

  nlohmann::json j;
  j["output"] = out;
  j["method"] = params["method"];
  j["points"] = seam.points.size();
  j["candidate_chains"] = seam.candidate_chains;
  j["lifted"] = seam.lifted.size();
  j["roi"] = roiJson(options.chains.roi, frame.image.size());
  j["interpolated"] = seam.interpolated;
  j["rejected"] = seam.rejected;
  seamKeys(j, seam.chains, seam.fit, seam.length_mm, seam.timing_ms);
  emitJson(args, j, files);
  return kExitOk;
}

}  // namespace wb::cli
