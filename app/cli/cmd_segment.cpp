// weldbench-cli segment: the weld's pixels found by the segmentation network
// (seed 003 §2.1, issue 19), its ROI and confidence; with --skeleton / --points
// the skeleton's equal path-length samples and, through the frame's organised
// cloud (or depth image) and intrinsics, the seam's 3-D points.
#include <sstream>

#include "algorithms/core/atomic_file.h"
#include "algorithms/core/error.h"
#include "algorithms/io/cloud_io.h"
#include "algorithms/vision/frame_io.h"
#include "algorithms/vision/weld_segmenter.h"
#include "algorithms/vision/weld_skeleton.h"
#include "app/cli/commands.h"
#include "calibration/pose/pose_csv.h"

namespace wb::cli {

std::string helpSegment() {
  return "usage: weldbench-cli segment I.png [--model NET.onnx] -o MASK.png [--skeleton SKEL.csv]\n"
         "                             [--cloud ORG.pcd --intrinsics CAM.yaml [--points SEAM.csv] [--roi-cloud "
         "ROI.pcd]]\n"
         "                             [--json FILE|-]\n\n"
         "The weld seam's pixels found by the segmentation network (seed 003 §2.1): a small U-Net trained on\n"
         "rendered frames (resources/models/weld_unet.json says how), run through OpenCV DNN on one core.\n"
         "Writes MASK.png (8-bit, 255 = weld, the image's size). JSON keys: roi ([x, y, w, h] px: the mask's\n"
         "bounding box enlarged by roi_margin), confidence (mean weld probability over the mask), mask_pixels,\n"
         "network_input ([w, h]), model, timing_ms.\n"
         "Then (seed 003 §2.1.3) the mask's Zhang-Suen skeleton, its main path, equal path-length samples smoothed\n"
         "by a least-squares B-spline (default) or seed 003's cubic (paper003); with the frame's organised cloud\n"
         "(or depth image) and intrinsics each sample's depth is the median of its 3x3 neighbourhood, back-projected\n"
         "to the camera frame. JSON keys: skeleton_points ([u, v] px per sample), skeleton_pixels, path_length_px;\n"
         "with a frame: points (3-D samples), no_depth, roi_points.\n\n"
         "options:\n"
         "  I.png                          the grey or colour image (8- or 16-bit)\n"
         "  --model <file>                 an ONNX network of the same form (default: the shipped one)\n"
         "  --output, -o <file>            the mask, PNG (required)\n"
         "  --skeleton <file>              the samples, CSV u,v (px)\n"
         "  --cloud <file>                 the frame's organised point map (.pcd) or depth image\n"
         "  --intrinsics <file>            the camera's YAML\n"
         "  --points <file>                the seam's 3-D points, CSV x,y,z (mm, camera frame, along the seam)\n"
         "  --roi-cloud <file>             the frame's points inside the ROI, organised PCD (for vgroove, match)\n"
         "  --json <file|->                the JSON result (default: stdout)\n\n" +
         describeOptions(vision::weldSegmenterDecl()) + describeOptions(vision::weldSkeletonDecl());
}

int runSegment(const Args& args) {
  std::vector<std::string> allowed = {"model", "output", "skeleton", "cloud", "intrinsics", "points", "roi_cloud"};
  for (const auto* d : {&vision::weldSegmenterDecl(), &vision::weldSkeletonDecl()})
    for (const auto& p : d->params) allowed.push_back(p.key);
  args.checkKnownOptions(allowed);
  args.checkPositionalCount(1);
  if (!args.has("output")) throwInput("segment", "missing -o MASK.png");
  const nlohmann::json params = args.validatedValues(vision::weldSegmenterDecl(), "segment");
  const nlohmann::json skeletonParams = args.validatedValues(vision::weldSkeletonDecl(), "segment");
  const std::string imagePath = args.requirePositional(0, "I.png");
  const std::string out = args.get("output");
  if (args.has("cloud") != args.has("intrinsics")) throwInput("segment", "--cloud and --intrinsics go together");
  const bool withFrame = args.has("cloud");
  for (const char* k : {"points", "roi_cloud"})
    if (args.has(k) && !withFrame)
      throwInput("segment", std::string(k[0] == 'p' ? "--points" : "--roi-cloud") + " needs --cloud and --intrinsics");
  std::vector<NamedOutput> outputs = {{out, "-o"}};
  if (args.has("skeleton")) outputs.push_back({args.get("skeleton"), "--skeleton"});
  if (args.has("points")) outputs.push_back({args.get("points"), "--points"});
  if (args.has("roi_cloud")) outputs.push_back({args.get("roi_cloud"), "--roi-cloud"});
  checkOutputs(args, outputs);

  vision::Frame frame;
  if (withFrame) frame = vision::readFrame(imagePath, args.get("cloud"), args.get("intrinsics"));
  const cv::Mat image = withFrame ? frame.image : vision::readImage(imagePath);
  const vision::WeldSegmenter net =
      args.has("model") ? vision::WeldSegmenter(args.get("model")) : vision::WeldSegmenter();
  const vision::WeldSegmentation seg = net.segment(image, vision::weldSegmenterOptionsFrom(params));
  if (seg.mask_pixels == 0) throwInput(imagePath, "the network found no weld (no pixel reaches the mask probability)");

  nlohmann::json j;
  AtomicFileSet files;  // every output and the JSON, or none
  files.add(out, vision::encodeImage(seg.mask, ".png", out));
  // The skeleton: asked for, its failure is the command's; otherwise a warning beside the mask.
  const bool needSkeleton = args.has("skeleton") || args.has("points");
  vision::WeldSkeleton skel;
  try {
    skel = vision::extractWeldSkeleton(seg.mask, withFrame ? &frame : nullptr,
                                       vision::weldSkeletonOptionsFrom(skeletonParams), imagePath);
  } catch (const InputError& e) {
    if (needSkeleton) throw;
    j["warnings"].push_back(e.what());
  }
  nlohmann::json samples = nlohmann::json::array();
  std::ostringstream csv;
  csv.precision(10);
  csv << "u,v\n";
  for (const auto& q : skel.samples) {
    samples.push_back({q.x, q.y});
    csv << q.x << "," << q.y << "\n";
  }
  if (args.has("skeleton")) files.add(args.get("skeleton"), csv.str());
  if (args.has("points")) {
    if (skel.points.size() < 2)
      throwInput(imagePath, "only " + std::to_string(skel.points.size()) + " skeleton samples have a depth");
    files.add(args.get("points"), calib::formatPointsCsv(skel.points));
  }
  if (withFrame) {
    j["points"] = skel.points.size();
    j["no_depth"] = skel.no_depth;
    const auto cloud = vision::frameCloud(frame);
    const Indices inside = vision::roiPointIndices(*cloud, seg.roi);
    j["roi_points"] = inside.size();
    if (args.has("roi_cloud")) {
      std::ostringstream pcd;
      writePcd(*cloud->subset(inside), pcd, PcdEncoding::Binary, PcdLayout::Organised);
      files.add(args.get("roi_cloud"), pcd.str());
    }
  }
  j["output"] = out;
  j["model"] = net.source();
  j["roi"] = {seg.roi.x, seg.roi.y, seg.roi.width, seg.roi.height};
  j["confidence"] = seg.confidence;
  j["mask_pixels"] = seg.mask_pixels;
  j["network_input"] = {seg.network_input.width, seg.network_input.height};
  j["skeleton_points"] = std::move(samples);
  j["skeleton_pixels"] = skel.skeleton_px;
  j["path_length_px"] = skel.path_length_px;
  nlohmann::json timing = seg.timing_ms;
  for (const auto& [k, v] : skel.timing_ms) timing[k] = v;
  j["timing_ms"] = std::move(timing);
  emitJson(args, j, files);
  return kExitOk;
}

}  // namespace wb::cli
