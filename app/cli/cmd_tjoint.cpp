// weldbench-cli tjoint: T-joint fillet weld inspection (issue 6, DESIGN §4).
#include <chrono>
#include <ctime>
#include <filesystem>

#include "algorithms/core/atomic_file.h"
#include "algorithms/core/error.h"
#include "algorithms/core/json_input.h"
#include "algorithms/core/param_flags.h"
#include "algorithms/inspection/tjoint_inspection.h"
#include "algorithms/inspection/tjoint_report.h"
#include "algorithms/inspection/weld_standards.h"
#include "algorithms/io/cloud_io.h"
#include "algorithms/recipe/builtin_stages.h"
#include "algorithms/recipe/recipe.h"
#include "app/cli/commands.h"

namespace wb::cli {

namespace {

// The declarations whose keys are tjoint's options, in --help order.
std::vector<const StageDecl*> tjointDecls() { return {&tjointDecl(), &gradingDecl(), &tjointPaperDecl()}; }

bool isParameterBlock(const std::string& type) {
  for (const StageDecl* d : tjointDecls())
    if (d->type == type) return true;
  return false;
}

struct RecipeParts {
  Recipe preprocessing;
  std::map<std::string, nlohmann::json> blocks;  // tjoint / weld_grading / tjoint_paper parameters
};

// A recipe for tjoint may carry the inspection's own parameters as stages of
// type tjoint, weld_grading or tjoint_paper (after its filters); the rest runs
// before the inspection.
RecipeParts loadTJointRecipe(const std::string& path) {
  RecipeParts parts;
  const std::string text = readFile(path);
  nlohmann::json j = parseJson(text, path);
  bool any = false;
  if (j.is_object() && j.contains("stages") && j["stages"].is_array()) {
    nlohmann::json rest = nlohmann::json::array();
    for (std::size_t i = 0; i < j["stages"].size(); ++i) {
      const auto& st = j["stages"][i];
      const std::string type = st.is_object() ? st.value("type", "") : "";
      if (!isParameterBlock(type)) {
        rest.push_back(st);
        continue;
      }
      any = true;
      if (parts.blocks.count(type))
        throwInput(path, "stages[" + std::to_string(i) + "]: a second '" + type + "' block");
      parts.blocks[type] = st;
    }
    j["stages"] = rest;
  }
  // Without inspection blocks the recipe is parsed as written, so that
  // messages point into the file as it is.
  parts.preprocessing = parseRecipe(any ? j.dump() : text, path, builtinStages());
  return parts;
}

std::string today() {
  const std::time_t t = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%d %H:%M", std::localtime(&t));
  return buf;
}

}  // namespace

std::string helpTJoint() {
  std::string h =
      "usage: weldbench-cli tjoint SCAN [--recipe R.json] [--method default|paper] [--level B|C|D]\n"
      "       [--nominal-throat-mm A] [--nominal-leg-mm L] [--csv SLICES.csv] [--report REPORT.html]\n"
      "       [--json FILE|-] [options below]\n\n"
      "Measures a T-joint fillet weld along its whole length: welding angle, leg height h (root line to the toe\n"
      "on the rib), leg width b (root line to the toe on the base), throat, convexity, toe angles, area and\n"
      "asymmetry per slice, graded against ISO 5817 (levels B, C, D) and AWS D1.1 limit tables.\n"
      "JSON keys: angle_deg, leg_height_mm, leg_width_mm, throat_mm, convexity_mm (means along the weld),\n"
      "angle_uncertainty_deg, rib_plane, base_plane ([a,b,c,d], unit normals out of the material on the weld\n"
      "side), joint_line (point = root at the weld start, direction), weld_length_mm, summary (per metric n,\n"
      "mean, min, max, std, std_error), slices (s_mm and every metric per slice, root/toe points, iso5817\n"
      "verdicts), iso5817, aws_d1_1, timing_ms, noise_mm, spacing_mm, warnings, diagnostics.\n\noptions:\n"
      "  --recipe <file>                filters run first; may also hold tjoint / weld_grading / tjoint_paper\n"
      "                                 stages with this command's parameters (flags override them)\n"
      "  --csv <file>                   one row per slice\n"
      "  --report <file.html>           a self-contained HTML report (charts, cross-section, verdicts)\n" +
      readOptionsHelp();
  for (const StageDecl* d : tjointDecls()) {
    h += "\n" + d->type + ": " + d->label + ". " + d->help + "\n";
    h += describeOptions(*d);
  }
  return h;
}

int runTJoint(const Args& args) {
  using Clock = std::chrono::steady_clock;
  std::vector<std::string> allowed = kReadOptionKeys;
  allowed.insert(allowed.end(), {"recipe", "csv", "report"});
  for (const StageDecl* d : tjointDecls())
    for (const auto& p : d->params) allowed.push_back(p.key);
  args.checkKnownOptions(allowed);
  const std::string path = args.requirePositional(0, "SCAN");
  args.checkPositionalCount(1);

  // Everything that can be checked before the long work: recipe, parameters, outputs.
  RecipeParts recipe;
  const std::string recipe_path = args.get("recipe");
  if (args.has("recipe")) recipe = loadTJointRecipe(recipe_path);
  std::map<std::string, nlohmann::json> params;
  for (const StageDecl* d : tjointDecls()) {
    // The recipe's values are checked alone first, so that a bad one is named by its JSON key in the recipe;
    // then the flags over them, a bad one named by its flag.
    nlohmann::json given = recipe.blocks.count(d->type) ? validateParams(*d, recipe.blocks[d->type], recipe_path)
                                                        : nlohmann::json::object();
    const nlohmann::json flags = args.declaredValues(*d);
    for (const auto& [k, v] : flags.items()) given[k] = v;
    params[d->type] = validateFlags(*d, given, "tjoint");
  }
  const std::string csv = args.get("csv"), report = args.get("report");
  std::vector<NamedOutput> outputs;
  if (args.has("csv")) outputs.push_back({csv, "--csv"});
  if (args.has("report")) {
    const auto ext = std::filesystem::path(report).extension().string();
    if (ext != ".html" && ext != ".htm") throwInput(report, "the report is HTML: its name must end in .html");
    outputs.push_back({report, "--report"});
  }
  checkOutputs(args, outputs);

  const auto t0 = Clock::now();
  std::shared_ptr<const Cloud> cloud = readScan(args, path);
  if (cloud->empty()) throwInput(path, "the cloud has no finite points");
  const double read_ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
  double recipe_ms = 0;
  if (!recipe.preprocessing.stages.empty()) {
    const auto t1 = Clock::now();
    const RecipeRun run = runRecipe(recipe.preprocessing, cloud, builtinStages());
    for (std::size_t i = 0; i < run.stages.size(); ++i) requirePointsLeft(run.stages[i], i + 1, recipe_path);
    auto kept = std::make_shared<Cloud>(*run.cloud);
    kept->source = path;  // messages name the scan
    cloud = kept;
    recipe_ms = std::chrono::duration<double, std::milli>(Clock::now() - t1).count();
  }

  const bool paper = isPaperMethod(params["tjoint"][tjoint_params::method().key].get<std::string>());
  TJointResult result =
      paper ? inspectTJointPaper(*cloud, params["tjoint_paper"]) : inspectTJoint(*cloud, params["tjoint"]);
  const auto t2 = Clock::now();
  const TJointGrades grades = gradeTJoint(result, gradingOptionsFrom(params["weld_grading"]));
  const double grade_ms = std::chrono::duration<double, std::milli>(Clock::now() - t2).count();

  nlohmann::json j = tjointToJson(result, grades);
  j["file"] = path;
  j.update(unitJson(args));
  if (args.has("recipe")) j["recipe"] = recipe_path;
  j["parameters"] = params[paper ? "tjoint_paper" : "tjoint"];
  j["parameters"]["method"] = params["tjoint"]["method"];
  nlohmann::json timing = {{"read", read_ms}};
  if (recipe_ms > 0) timing["recipe"] = recipe_ms;
  for (const auto& [step, ms] : result.timing_ms) timing[step == "total" ? "inspection" : step] = ms;
  timing["grading"] = grade_ms;

  AtomicFileSet files;  // the CSV, the report and the JSON, or none
  if (args.has("csv")) {
    files.add(csv, tjointCsv(result, grades));
    j["csv"] = csv;
  }
  if (args.has("report")) {
    const auto t3 = Clock::now();
    ReportInfo info;
    info.scan_name = std::filesystem::path(path).filename().string();
    info.date = today();
    files.add(report, tjointHtmlReport(result, grades, info));
    j["report"] = report;
    timing["report"] = std::chrono::duration<double, std::milli>(Clock::now() - t3).count();
  }
  timing["total"] = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
  j["timing_ms"] = timing;
  emitJson(args, j, files);
  return kExitOk;
}

}  // namespace wb::cli
