#include <chrono>
#include <cstdlib>

#include "algorithms/core/error.h"
#include "algorithms/features/cloud_spacing.h"
#include "algorithms/io/cloud_io.h"
#include "app/cli/commands.h"

namespace wb::cli {

const std::vector<std::string> kReadOptionKeys = {"columns", "delimiter", "format", "max_coordinate", "drop_zeros"};

std::string readOptionsHelp() {
  return "  --columns <list>               text clouds: column order, e.g. x,y,z,intensity (skip = ignore)\n"
         "  --delimiter <char>             text clouds: delimiter (, ; tab space); detected by default\n"
         "  --format <name>                pcd, ply, xyz, csv, asc, pts, txt; by extension by default\n"
         "  --max-coordinate <number>      points with a coordinate beyond this (file units) are dropped and counted\n"
         "                                 (default 1e7)\n"
         "  --drop-zeros                   drop points at exactly (0, 0, 0), the invalid-pixel value of many cameras\n";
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
    char* end = nullptr;
    o.max_coordinate = std::strtod(t.c_str(), &end);
    if (t.empty() || *end != '\0' || !(o.max_coordinate > 0))
      throwInput(args.command, "--max-coordinate '" + t + "' is not a positive number");
  }
  o.drop_zeros = args.flag("drop_zeros");
  return o;
}

std::string helpInfo() {
  return "usage: weldbench-cli info SCAN [--json FILE|-]\n\n"
         "Counts, bounds (mm), fields, mean nearest-neighbour spacing d1 (mm), non-finite points dropped,\n"
         "and a unit guess (a cloud whose extent is under 5 is probably in metres).\n"
         "JSON keys: file, points, dropped, bounds_min, bounds_max, extent_mm, spacing_mm, fields, unit_guess,\n"
         "warnings, read_ms.\n\noptions:\n" +
         readOptionsHelp();
}

int runInfo(const Args& args) {
  args.checkKnownOptions(kReadOptionKeys);
  const std::string path = args.requirePositional(0, "SCAN");
  args.checkPositionalCount(1);
  checkOutputs(args);
  const auto t0 = std::chrono::steady_clock::now();
  const auto cloud = readCloud(path, readOptionsFrom(args));
  const auto t1 = std::chrono::steady_clock::now();
  const Bounds b = computeBounds(*cloud);
  nlohmann::json j;
  j["file"] = path;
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
                       ", under 5 units: it is probably in metres (scale by 1000 to get mm)");
  j["warnings"] = warnings;
  emitJson(args, j);
  return kExitOk;
}

}  // namespace wb::cli
