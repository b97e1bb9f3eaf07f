// weldbench-cli ucs: cone-block user-frame calibration (DESIGN §4, issue 5).
#include <chrono>
#include <optional>

#include "algorithms/core/atomic_file.h"
#include "algorithms/core/error.h"
#include "algorithms/core/json_input.h"
#include "algorithms/io/cloud_io.h"
#include "algorithms/recipe/builtin_stages.h"
#include "algorithms/recipe/recipe.h"
#include "app/cli/commands.h"
#include "calibration/ucs/ucs_calibration.h"

namespace wb::cli {

std::string helpUcs() {
  return "usage: weldbench-cli ucs SCAN [--robot TAUGHT.csv] [--recipe R.json] [options] [--json FILE|-]\n\n"
         "Finds the cone calibration blocks in SCAN (remove the table plane, cluster, keep clusters the size of a\n"
         "block; or --recipe, e.g. resources/presets/seed003_cone_blocks.json), fits each cone (RANSAC start,\n"
         "Ceres refinement of the orthogonal distance, robust loss, tip and rim trimmed) and builds the user frame\n"
         "from the apexes PA, PB, PC by the three-point rule: origin PA, X towards PB, Z = (PB-PA) x (PC-PA),\n"
         "Y = Z x X (--z-rule paper: Z = (PC-PA) x (PB-PA), seed 003's order, Z and Y flipped).\n"
         "Without taught points PA -> PB is the apex triangle's longest side and PA, PB, PC run counter-clockwise\n"
         "seen from the cone openings. With --robot (CSV, header x,y,z[,name], mm in the robot base, rows PA, PB,\n"
         "PC, then further blocks) the taught triangle is matched to the apexes by its side lengths, and\n"
         "base_T_ucs, base_T_camera (least-squares rigid fit) and per-point residuals are computed; with\n"
         "--fit-points 3 the points after PC are checkpoints: camera-vs-robot error per axis of the user frame.\n"
         "--check CALIB.json (a saved result with base_T_camera) checks a calibration on a later scan of blocks\n"
         "placed elsewhere (seed 003 table 2): each taught point takes the apex nearest to it through the saved\n"
         "base_T_camera, every residual is a checkpoint.\n"
         "JSON keys: cones (each label, apex, axis, half_angle_deg, rms_mm, points, apex_std_mm, ...), camera_T_ucs,\n"
         "triangle_sides_mm; with --robot: base_T_ucs, base_T_camera, residuals_mm, residuals, rms_residual_mm,\n"
         "checkpoints, frame (name, base_T_frame, frame_T_camera: for planning and export); blocks, warnings,\n"
         "params, timing_ms. Save it with --json FILE.\n\noptions:\n"
         "  --robot <file>                 taught points (CSV x,y,z[,name]) in the robot base, mm\n"
         "  --recipe <file>                find the blocks with this recipe (its last stage: euclidean_clusters)\n"
         "  --check <file>                 check this saved calibration (needs --robot)\n" +
         describeOptions(ucs::ucsDecl()) + readOptionsHelp();
}

int runUcs(const Args& args) {
  std::vector<std::string> allowed = kReadOptionKeys;
  allowed.insert(allowed.end(), {"robot", "recipe", "check"});
  for (const auto& p : ucs::ucsDecl().params) allowed.push_back(p.key);
  args.checkKnownOptions(allowed);
  const std::string path = args.requirePositional(0, "SCAN");
  args.checkPositionalCount(1);
  checkOutputs(args);
  // Everything that can be checked is checked before the scan is read.
  ucs::UcsInput in;
  in.params = args.validatedValues(ucs::ucsDecl(), "ucs");
  if (args.has("recipe")) {
    in.recipe_source = args.get("recipe");
    in.recipe = loadRecipe(in.recipe_source, builtinStages());
  }
  if (args.has("robot")) {
    in.taught_source = args.get("robot");
    in.taught = ucs::readTaughtPoints(in.taught_source);
  }
  std::optional<ucs::SavedUcs> saved;
  const std::string check = args.get("check");
  if (!check.empty()) {
    if (!args.has("robot")) throwInput("ucs", "--check needs --robot with the checkpoint blocks' taught points");
    saved = ucs::parseUcsResult(readJsonFile(check), check);
    if (!saved->has_robot) throwInput(check, "has no base_T_camera: calibrate with --robot before checking");
  }
  const auto t0 = std::chrono::steady_clock::now();
  const auto cloud = readScan(args, path);
  if (cloud->empty()) throwInput(path, "the cloud has no finite points");
  in.scan = cloud;
  const ucs::UcsResult r = saved ? ucs::checkUcs(in, *saved, check) : ucs::calibrateUcs(in);
  const auto t1 = std::chrono::steady_clock::now();

  nlohmann::json j = ucs::ucsResultToJson(r);
  j["file"] = path;
  j.update(unitJson(args));
  j["points"] = cloud->size();
  if (args.has("robot")) j["robot"] = in.taught_source;
  if (args.has("recipe")) j["recipe"] = in.recipe_source;
  if (saved) j["check"] = check;
  j["timing_ms"]["total"] = std::chrono::duration<double, std::milli>(t1 - t0).count();
  emitJson(args, j);
  return kExitOk;
}

}  // namespace wb::cli
