// weldbench-cli stereo-calibrate: a stereo pair's calibration from image
// pairs of a calibration target (issue 14 item 3, seed 004 §3.1.3), written
// as the stereo.yaml that `seam --stereo` reads, with Bouguet's rectification
// beside K1 D1 K2 D2 R T.
#include "algorithms/core/atomic_file.h"
#include "algorithms/core/error.h"
#include "algorithms/core/json_output.h"
#include "algorithms/vision/frame_io.h"
#include "app/cli/commands.h"
#include "calibration/handeye/handeye_images.h"
#include "calibration/stereo/stereo_calibration.h"

namespace wb::cli {

namespace {

nlohmann::json cameraJson(const vision::CameraIntrinsics& c) {
  return {{"fx", c.fx()}, {"fy", c.fy()}, {"cx", c.cx()}, {"cy", c.cy()}, {"distortion", c.distortion}};
}

}  // namespace

std::string helpStereoCalibrate() {
  return "usage: weldbench-cli stereo-calibrate --left L.txt --right R.txt --grid KIND:ROWSxCOLS:PITCH_MM\n"
         "                                      -o STEREO.yaml [--skip-undetected true] [--json FILE|-]\n\n"
         "A stereo pair's calibration from images of a calibration target seen by both cameras at once\n"
         "(seed 004 §3.1.3): the target found in both images of each pair, each camera's intrinsics\n"
         "(cv::calibrateCamera, k3 fixed), the pair (cv::stereoCalibrate, first with the intrinsics fixed,\n"
         "then all refined together) and Bouguet's rectification (cv::stereoRectify). L.txt and R.txt list\n"
         "the left and right images, one path per line (relative to the list's folder), paired line by line.\n"
         "STEREO.yaml holds K1 D1 K2 D2, R and T (right_T_left: a left-camera point p is R p + T in the right\n"
         "camera, T in mm) as `seam --stereo` reads them, and the rectification R1 R2 P1 P2 Q.\n"
         "JSON keys: output, pairs, used, skipped, rms_px, per_view (left, right, left_rms_px, right_rms_px),\n"
         "baseline_mm, R, T_mm, left, right (fx, fy, cx, cy, distortion), intrinsics_rms_px (left, right),\n"
         "rectification (R1, R2, P1, P2, Q), warnings.\n\n"
         "options:\n"
         "  --left <file>                  the left camera's image list\n"
         "  --right <file>                 the right camera's image list, in the same order\n"
         "  --grid <KIND:ROWSxCOLS:PITCH_MM[:MARKER_MM[:DICT]]>  the target: chessboard (inner corners),\n"
         "                                 circles, acircles, modified, charuco (as handeye --grid)\n"
         "  --skip-undetected <true|false> leave out pairs where either image misses the target (default false:\n"
         "                                 such a pair is an error naming the image)\n"
         "  --output, -o <file>            the stereo calibration YAML (required)\n"
         "  --json <file|->                the JSON result (default: stdout)\n";
}

int runStereoCalibrate(const Args& args) {
  args.checkKnownOptions({"left", "right", "grid", "skip_undetected", "output"});
  args.checkPositionalCount(0);
  for (const char* k : {"left", "right"})
    if (!args.has(k)) throwInput("stereo-calibrate", std::string("missing --") + k + " LIST.txt (one image per line)");
  if (!args.has("grid"))
    throwInput("stereo-calibrate", "missing --grid KIND:ROWSxCOLS:PITCH_MM (e.g. chessboard:6x9:25)");
  if (!args.has("output")) throwInput("stereo-calibrate", "missing -o STEREO.yaml");
  const calib::GridSpec grid = calib::parseGridSpec(args.get("grid"), "--grid");
  const bool skip = parseBoolOption(args, "skip_undetected", false);
  const std::string out = args.get("output");
  checkOutputs(args, {{out, "-o"}});

  const std::vector<std::string> left = calib::readImageList(args.get("left"));
  const std::vector<std::string> right = calib::readImageList(args.get("right"));
  const calib::StereoCalibrationResult r = calib::calibrateStereoFromImages(left, right, grid, skip, args.get("left"));
  AtomicFileSet files;
  files.add(out, vision::stereoText(r.stereo, out));

  nlohmann::json j;
  j["output"] = out;
  j["grid"] = grid.text;
  j["pairs"] = left.size();
  j["used"] = r.per_view.size();
  j["skipped"] = r.skipped;
  j["rms_px"] = r.rms_px;
  nlohmann::json views = nlohmann::json::array();
  for (const auto& v : r.per_view)
    views.push_back(
        {{"left", v.left}, {"right", v.right}, {"left_rms_px", v.left_rms_px}, {"right_rms_px", v.right_rms_px}});
  j["per_view"] = std::move(views);
  j["baseline_mm"] = r.baselineMm();
  j["R"] = matrixJson(r.stereo.R);
  j["T_mm"] = {r.stereo.T.x(), r.stereo.T.y(), r.stereo.T.z()};
  j["left"] = cameraJson(r.stereo.left);
  j["right"] = cameraJson(r.stereo.right);
  j["intrinsics_rms_px"] = {{"left", r.left_intrinsics_rms_px}, {"right", r.right_intrinsics_rms_px}};
  const vision::StereoRectification& q = *r.stereo.rectification;
  j["rectification"] = {{"R1", matrixJson(q.R1)},
                        {"R2", matrixJson(q.R2)},
                        {"P1", matrixJson(q.P1)},
                        {"P2", matrixJson(q.P2)},
                        {"Q", matrixJson(q.Q)}};
  j["warnings"] = r.warnings;
  emitJson(args, j, files);
  return kExitOk;
}

}  // namespace wb::cli
