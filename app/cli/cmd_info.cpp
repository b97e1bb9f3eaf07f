#include <chrono>
#include <cstdlib>

#include "algorithms/core/error.h"
#include "algorithms/core/number_text.h"
#include "algorithms/features/cloud_spacing.h"
#include "algorithms/io/cloud_io.h"
#include "algorithms/vision/frame_io.h"
#include "app/cli/commands.h"

namespace wb::cli {

const std::vector<std::string> kReadOptionKeys = {"columns",        "delimiter",  "format",
                                                  "max_coordinate", "drop_zeros", "unit"};

namespace {
// The length units a cloud may be written in, and their millimetres.
const std::vector<std::pair<std::string, double>> kUnits = {{"m", 1000.0}, {"cm", 10.0}, {"mm", 1.0}, {"in", 25.4}};
}  // namespace

std::string readOptionsHelp() {
  return "  --columns <list>               text clouds: column order, e.g. x,y,z,intensity (skip = ignore)\n"
         "  --delimiter <char>             text clouds: delimiter (, ; tab space); detected by default\n"
         "  --format <name>                pcd, ply, xyz, csv, asc, pts, txt; by extension by default\n"
         "  --max-coordinate <number>      points with a coordinate beyond this (file units) are dropped and counted\n"
         "                                 (default 1e7)\n"
         "  --drop-zeros                   drop points at exactly (0, 0, 0), the invalid-pixel value of many cameras\n"
         "  --unit <m|cm|mm|in>            the cloud's length unit: its points are scaled to mm on reading (default\n"
         "                                 mm); the JSON says it (unit, unit_scale)\n";
}

CloudReadOptions readOptionsFrom(const Args& args) {
  CloudReadOptions o;
  o.columns = args.get("columns");
  o.format = args.get("format");
  const std::string d = args.get("delimiter");
  if (d == "tab" || d == "\\t")
    o.delimiter = '\t';
  else if (d == "space")
    o.delimiter = ' ';
  else if (d.size() == 1)
    o.delimiter = d[0];
  else if (!d.empty())
    throwInput(args.command, "--delimiter '" + d + "' is not one character, tab or space");
  if (args.has("max_coordinate")) {
    const std::string t = args.get("max_coordinate");
    if (!parseNumberText(t, o.max_coordinate) || !(o.max_coordinate > 0))
      throwInput(args.command, "--max-coordinate '" + t + "' is not a positive number");
  }
  o.drop_zeros = args.flag("drop_zeros");
  return o;
}

double unitScaleFrom(const Args& args) {
  if (!args.has("unit")) return 1.0;
  for (const auto& [name, mm] : kUnits)
    if (args.get("unit") == name) return mm;
  throwInput(args.command, "--unit '" + args.get("unit") + "' is not a length unit (expected m, cm, mm or in)");
}

std::shared_ptr<Cloud> readScan(const Args& args, const std::string& path) {
  const double scale = unitScaleFrom(args);  // checked before the file is read
  auto cloud = readCloud(path, readOptionsFrom(args));
  if (scale != 1.0)
    for (auto& p : cloud->points->points) {
      p.x = float(p.x * scale);
      p.y = float(p.y * scale);
      p.z = float(p.z * scale);
    }
  return cloud;
}

nlohmann::json unitJson(const Args& args) {
  return {{"unit", args.has("unit") ? args.get("unit") : "mm"}, {"unit_scale", unitScaleFrom(args)}};
}

std::string helpInfo() {
  return "usage: weldbench-cli info SCAN [--json FILE|-]\n"
         "       weldbench-cli info --image I.png (--cloud ORG.pcd | --depth D.png|D.tiff) --intrinsics CAM.yaml\n"
         "       weldbench-cli info --left L.png --right R.png --stereo STEREO.yaml\n\n"
         "Counts, bounds (mm), fields, mean nearest-neighbour spacing d1 (mm), non-finite points dropped,\n"
         "and a unit guess (a cloud whose extent is under 5 is probably in metres).\n"
         "JSON keys: file, unit, unit_scale, points, dropped, bounds_min, bounds_max, extent_mm, spacing_mm, fields,\n"
         "unit_guess, organized (and width, height when organised), warnings, read_ms.\n"
         "A frame (DESIGN 4.1; every size must agree): image, width, height, image_type, points, dropped\n"
         "(pixels without a point), bounds_min, bounds_max, camera_matrix. A stereo pair: width, height,\n"
         "baseline_mm (|T|), R, T.\n\noptions:\n" +
         readOptionsHelp() +
         "  --image, --cloud, --depth, --intrinsics <file>   a frame: image, organised PCD or depth image, YAML\n"
         "  --left, --right, --stereo <file>                 a stereo pair: the two images and stereo.yaml\n";
}

namespace {

std::string imageType(const cv::Mat& m) {
  if (m.type() == CV_8UC1) return "grey8";
  if (m.type() == CV_16UC1) return "grey16";
  return "bgr8";
}

nlohmann::json matrixJson(const Eigen::MatrixXd& m) {
  nlohmann::json j = nlohmann::json::array();
  for (int r = 0; r < m.rows(); ++r) {
    nlohmann::json row = nlohmann::json::array();
    for (int c = 0; c < m.cols(); ++c) row.push_back(m(r, c));
    j.push_back(row);
  }
  return j;
}

int infoFrame(const Args& args) {
  const bool cloud = args.has("cloud"), depth = args.has("depth");
  if (cloud == depth) throwInput("info", "a frame needs one of --cloud ORG.pcd or --depth D.png");
  if (!args.has("intrinsics")) throwInput("info", "a frame needs --intrinsics CAM.yaml");
  const auto t0 = std::chrono::steady_clock::now();
  const vision::Frame f =
      vision::readFrame(args.get("image"), args.get(cloud ? "cloud" : "depth"), args.get("intrinsics"));
  const auto t1 = std::chrono::steady_clock::now();
  const auto points = vision::frameCloud(f);
  const Bounds b = computeBounds(*points);
  nlohmann::json j;
  j["image"] = args.get("image");
  j[cloud ? "cloud" : "depth"] = args.get(cloud ? "cloud" : "depth");
  j["intrinsics"] = args.get("intrinsics");
  j["width"] = f.image.cols;
  j["height"] = f.image.rows;
  j["image_type"] = imageType(f.image);
  j["points"] = points->size();
  j["dropped"] = points->dropped;
  j["bounds_min"] = vec3(b.min.x(), b.min.y(), b.min.z());
  j["bounds_max"] = vec3(b.max.x(), b.max.y(), b.max.z());
  j["camera_matrix"] = matrixJson(f.intrinsics.K);
  j["read_ms"] = std::chrono::duration<double, std::milli>(t1 - t0).count();
  emitJson(args, j);
  return kExitOk;
}

int infoStereo(const Args& args) {
  for (const char* key : {"left", "right", "stereo"})
    if (!args.has(key)) throwInput("info", "a stereo pair needs --left L.png --right R.png --stereo STEREO.yaml");
  const vision::StereoPair p = vision::readStereoPair(args.get("left"), args.get("right"), args.get("stereo"));
  nlohmann::json j;
  j["left"] = args.get("left");
  j["right"] = args.get("right");
  j["stereo"] = args.get("stereo");
  j["width"] = p.left.cols;
  j["height"] = p.left.rows;
  j["baseline_mm"] = p.calibration.T.norm();
  j["R"] = matrixJson(p.calibration.R);
  j["T"] = vec3(p.calibration.T.x(), p.calibration.T.y(), p.calibration.T.z());
  emitJson(args, j);
  return kExitOk;
}

}  // namespace

int runInfo(const Args& args) {
  std::vector<std::string> allowed = kReadOptionKeys;
  allowed.insert(allowed.end(), {"image", "cloud", "depth", "intrinsics", "left", "right", "stereo"});
  args.checkKnownOptions(allowed);
  const bool frame = args.has("image"), stereo = args.has("left") || args.has("right") || args.has("stereo");
  if ((frame || stereo) && args.has("unit"))
    throwInput("info", "--unit applies to a SCAN: a frame's organised cloud and depth are in mm");
  if (frame) return infoFrame(args);
  if (stereo) return infoStereo(args);
  const std::string path = args.requirePositional(0, "SCAN");
  args.checkPositionalCount(1);
  checkOutputs(args);
  const auto t0 = std::chrono::steady_clock::now();
  const auto cloud = readScan(args, path);
  const auto t1 = std::chrono::steady_clock::now();
  const Bounds b = computeBounds(*cloud);
  nlohmann::json j;
  j["file"] = path;
  j.update(unitJson(args));
  j["points"] = cloud->size();
  j["dropped"] = cloud->dropped;
  j["dropped_far"] = cloud->dropped_far;
  j["dropped_zero"] = cloud->dropped_zero;
  j["bounds_min"] = vec3(b.min.x(), b.min.y(), b.min.z());
  j["bounds_max"] = vec3(b.max.x(), b.max.y(), b.max.z());
  j["extent_mm"] = b.extent();
  j["spacing_mm"] = meanNeighbourSpacing(*cloud);
  j["fields"] = cloud->fieldNames();
  j["unit_guess"] = guessUnit(b);
  j["organized"] = cloud->isOrganised();
  if (cloud->isOrganised()) {
    j["width"] = cloud->width;
    j["height"] = cloud->height;
  }
  j["read_ms"] = std::chrono::duration<double, std::milli>(t1 - t0).count();
  nlohmann::json warnings = nlohmann::json::array();
  std::size_t zeros = 0;
  for (const auto& p : cloud->points->points) zeros += p.x == 0 && p.y == 0 && p.z == 0;
  if (zeros > 1)
    warnings.push_back(std::to_string(zeros) +
                       " points lie at exactly (0, 0, 0), the invalid-pixel value of many cameras: "
                       "--drop-zeros drops them");
  if (cloud->empty())
    warnings.push_back("the cloud has no finite points");
  else if (guessUnit(b) == "m")
    warnings.push_back("the cloud's extent is " + formatNumber(b.extent()) +
                       ", under 5 units: it is probably in metres (--unit m reads it in mm)");
  j["warnings"] = warnings;
  emitJson(args, j);
  return kExitOk;
}

}  // namespace wb::cli
