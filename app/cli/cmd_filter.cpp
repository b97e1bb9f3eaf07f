#include <cctype>
#include <chrono>

#include "algorithms/core/error.h"
#include "algorithms/io/cloud_io.h"
#include "algorithms/recipe/builtin_stages.h"
#include "algorithms/recipe/recipe.h"
#include "app/cli/commands.h"

namespace wb::cli {

std::string helpFilter() {
  std::string h =
      "usage: weldbench-cli filter SCAN --recipe R.json -o OUT.pcd|OUT.ply [--keep-organized] [--json FILE|-]\n\n"
      "Runs a recipe ({\"version\": 1, \"stages\": [{\"type\": ..., key: value, ...}]}) and writes the cloud.\n"
      "JSON keys: points_in, points_out, stages (each type, points_in, points_out, ms, model, diagnostics),\n"
      "output, total_ms; with --keep-organized width and height.\n\noptions:\n"
      "  --recipe <file>                the recipe (required)\n"
      "  --output, -o <file>            the result cloud, .pcd (binary) or .ply (binary) (required)\n"
      "  --keep-organized               write an organised input's grid: WIDTH x HEIGHT as read, removed points\n"
      "                                 as NaN (PCL's convention); .pcd only, and only stages that keep pixels\n" +
      readOptionsHelp() +
      "\nrecipe stages and their keys (in the stage's JSON object, e.g. {\"type\": \"voxel_grid\", \"leaf_mm\": "
      "0.5}; they are not command-line options of filter):\n";
  for (const Stage* s : builtinStages().all()) {
    h += "\n" + s->decl().type + ": " + s->decl().label + ". " + s->decl().help + "\n";
    h += describeOptions(s->decl(), KeyStyle::RecipeKey);
  }
  return h;
}

int runFilter(const Args& args) {
  std::vector<std::string> allowed = kReadOptionKeys;
  allowed.insert(allowed.end(), {"recipe", "output", "keep_organized"});
  args.checkKnownOptions(allowed);
  const std::string path = args.requirePositional(0, "SCAN");
  args.checkPositionalCount(1);
  if (!args.has("recipe")) throwInput("filter", "missing --recipe R.json");
  if (!args.has("output")) throwInput("filter", "missing -o OUT.pcd");
  const std::string recipePath = args.get("recipe");
  const std::string out = args.get("output");
  // Check everything we can before the long work: recipe first, then the outputs.
  const Recipe recipe = loadRecipe(recipePath, builtinStages());
  checkCloudOutputName(out);
  checkOutputs(args, {{out, "-o"}});
  const bool keepOrganised = args.flag("keep_organized");
  const std::size_t dot = out.find_last_of('.');
  std::string ext = dot == std::string::npos ? "" : out.substr(dot);
  for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  if (keepOrganised && ext != ".pcd") throwInput(out, "--keep-organized writes an organised PCD; a .ply has no grid");

  const auto t0 = std::chrono::steady_clock::now();
  const auto cloud = readScan(args, path);
  if (cloud->empty()) throwInput(path, "the cloud has no finite points");
  if (keepOrganised && !cloud->isOrganised())
    throwInput(path, "--keep-organized needs an organised cloud (a PCD with HEIGHT > 1); this one is a list of " +
                         std::to_string(cloud->size()) + " points");
  const RecipeRun run = runRecipe(recipe, cloud, builtinStages());
  for (std::size_t i = 0; i < run.stages.size(); ++i) {
    requirePointsLeft(run.stages[i], i + 1, recipePath, "; nothing written");
    if (keepOrganised && !run.stages[i].grid_kept)
      throwInput(recipePath, "stage " + std::to_string(i + 1) + " (" + run.stages[i].type +
                                 ") makes new points, which have no pixels: --keep-organized cannot keep the grid");
  }
  AtomicFileSet files;  // the cloud and the JSON, or neither
  if (keepOrganised)
    files.add(out, [&](std::ostream& o) { writePcd(*run.cloud, o, PcdEncoding::Binary, PcdLayout::Organised); });
  else
    writeCloud(*run.cloud, out, files);
  const auto t1 = std::chrono::steady_clock::now();

  nlohmann::json j;
  j["file"] = path;
  j.update(unitJson(args));
  j["recipe"] = recipePath;
  j["output"] = out;
  j["points_in"] = cloud->size();
  j["points_out"] = run.cloud->size();
  if (keepOrganised) {
    j["width"] = run.cloud->width;
    j["height"] = run.cloud->height;
  }
  j["stages"] = stageRunsToJson(run.stages);
  j["total_ms"] = std::chrono::duration<double, std::milli>(t1 - t0).count();
  emitJson(args, j, files);
  return kExitOk;
}

}  // namespace wb::cli
