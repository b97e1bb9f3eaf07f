// weldbench-cli match: an observed seam matched to the library's CAD seams
// (DESIGN §4.1, seed 004 §3.5), and --add-model to grow the library.
#include <filesystem>

#include "algorithms/core/atomic_file.h"
#include "algorithms/core/error.h"
#include "algorithms/core/json_output.h"
#include "algorithms/planning/seam_matcher.h"
#include "app/cli/commands.h"
#include "calibration/pose/pose_csv.h"

namespace wb::cli {
namespace {

bool endsWith(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// match --add-model NAME FILE --models MODELS.json: FILE is a plan (.json)
// or seam points (CSV x,y,z); the library is created when it does not exist.
int addModel(const Args& args) {
  const StageDecl& decl = seamModelFromPlanDecl();
  std::vector<std::string> allowed = {"add_model", "models"};
  for (const auto& p : decl.params) allowed.push_back(p.key);
  args.checkKnownOptions(allowed);
  const std::string name = args.get("add_model");
  const std::string from = args.requirePositional(0, "PLAN.json or SEAM.csv (the model's seam)");
  args.checkPositionalCount(1);
  if (!args.has("models")) throwInput("match", "missing --models MODELS.json (the library to add the model to)");
  const std::string lib_path = args.get("models");
  if (name.empty()) throwInput("--add-model", "the model needs a name");
  const nlohmann::json options = args.validatedValues(decl, "match --add-model");
  const double standoff = options[decl.params[0].key].get<double>();
  std::error_code ec;
  if (std::filesystem::is_directory(lib_path, ec))
    throwInput(lib_path, "--add-model writes one library file, not a folder");
  SeamModelLibrary lib;
  lib.source = lib_path;
  if (std::filesystem::exists(lib_path, ec)) lib = loadSeamModelLibrary(lib_path);
  if (lib.find(name)) throwInput(lib_path, "a model named \"" + name + "\" is already in the library");
  const SeamModel m = endsWith(from, ".json") ? seamModelFromPlan(loadPlan(from), name, standoff)
                                              : seamModelFromPoints(calib::readPointsCsv(from), name, from);
  lib.models.push_back(m);
  AtomicFileSet files;
  checkOutputs(args, {{lib_path, "--models"}});
  files.add(lib_path, dumpJson(seamModelLibraryToJson(lib)) + "\n");
  nlohmann::json j = {{"models", lib_path},
                      {"added", name},
                      {"points", m.points.size()},
                      {"poses", m.poses.size()},
                      {"library_models", lib.models.size()}};
  emitJson(args, j, files);
  return kExitOk;
}

}  // namespace

std::string helpMatch() {
  return "usage: weldbench-cli match OBSERVED.csv --models MODELS.json [--preset paper004] [--method "
         "default|paper004]\n"
         "                         [--plan PLAN.json] [--pose \"x,y,z,a,b,c\" --convention C --hand-eye X.json | --ucs "
         "U.json]\n"
         "                         [--json FILE|-]\n"
         "       weldbench-cli match --add-model NAME (PLAN.json | SEAM.csv) --models MODELS.json [--standoff-mm S]\n\n"
         "Matches an observed seam (CSV x,y,z in mm, camera frame, in order along the seam; from `seam`, a\n"
         "planner or a CAD tool) to every model seam of the library (a JSON file or a folder of them; see the\n"
         "README's file formats) and chooses the one it is (seed 004 §3.5): the observation slid along each\n"
         "model's arc length for a global start, ICP on the distance to the model curve with robust weights,\n"
         "the truncated Dist (Eq. 26) as the score. The chosen model's complete path, moved onto the part, is\n"
         "the plan. --preset paper004 runs seed 004's point-to-point ICP and Dist for comparison.\n"
         "--add-model NAME adds a model to the library file (created when missing): from a plan, its first arc\n"
         "weld (the seam --standoff-mm below the wire tip along the tool's Z), or from seam points.\n"
         "JSON keys: model, scores (each name, score, dist_mm2, rms_mm, inliers, inlier_fraction, coverage,\n"
         "iterations, refined, model_T_observed), model_T_observed, observed_T_model, rms_mm, iterations,\n"
         "inliers, observed_points, outliers_removed, inlier_fraction, coverage, poses, residuals_mm,\n"
         "warnings, timing_ms, method, and with --plan: plan, plan_frame.\n\noptions:\n"
         "  --models <file|folder>         the model library\n"
         "  --preset <name>                paper004: seed 004's method\n"
         "  --add-model <name>             add the positional PLAN.json or SEAM.csv to --models as this "
         "model\n" +
         describeOptions(seamModelFromPlanDecl()) +
         planFrameHelp("the chosen model's path moved onto the part, as a plan (DESIGN §4)") +
         describeOptions(seamMatcherDecl());
}

int runMatch(const Args& args) {
  if (args.has("add_model")) return addModel(args);
  const StageDecl& decl = seamMatcherDecl();
  std::vector<std::string> allowed = kPlanFrameKeys;
  for (const char* k : {"models", "preset"}) allowed.push_back(k);
  for (const auto& p : decl.params) allowed.push_back(p.key);
  args.checkKnownOptions(allowed);
  const std::string path = args.requirePositional(0, "OBSERVED.csv (the observed seam, x,y,z)");
  args.checkPositionalCount(1);
  if (!args.has("models")) throwInput("match", "missing --models MODELS.json (the model library)");
  nlohmann::json params = args.validatedValues(decl, "match");
  if (args.has("preset")) {
    if (args.get("preset") != "paper004")
      throwInput("match", "--preset " + args.get("preset") + ": unknown preset (paper004)");
    const nlohmann::json preset = seamMatcherPaperPreset();  // items() must not outlive it
    for (const auto& [k, v] : preset.items())
      if (!args.has(k)) params[k] = v;
    params = validateParams(decl, params, "match");
  }
  const PlanFrame frame = planFrameFrom(args, "match");
  planOutputFrom(args);

  const SeamModelLibrary lib = loadSeamModelLibrary(args.get("models"));
  const std::vector<Eigen::Vector3d> observed = calib::readPointsCsv(path);
  const SeamMatchResult r = matchSeam(observed, lib, params, path, Progress::none());
  nlohmann::json j = seamMatchResultToJson(r);
  j["file"] = path;
  j["models"] = args.get("models");
  if (args.has("preset")) j["preset"] = args.get("preset");
  AtomicFileSet files;  // no result, no plan
  addPlanOutput(args, j, files, [&] { return seamMatchPlan(r, lib, frame); });
  emitJson(args, j, files);
  return kExitOk;
}

}  // namespace wb::cli
