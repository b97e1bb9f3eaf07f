#pragma once
// Recipes (DESIGN §3): {"version": 1, "stages": [{"type": "pass_through",
// "field": "z", ...}, ...]}. The GUI saves them, the CLI runs them, with the
// same parser and the same runner.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "algorithms/core/stage.h"

namespace wb {

struct RecipeStep {
  std::string type;
  nlohmann::json params;  // validated, every key present
};

struct Recipe {
  static constexpr int kVersion = 1;
  // Far beyond any recipe a cell runs (a few to a few dozen stages); a file of 2 M stages (52 MB) ran for 16
  // minutes and aborted at 2.7 GB (issue 20 §3). The file itself is refused beyond kMaxBytes before parsing.
  static constexpr std::size_t kMaxStages = 1000;
  static constexpr std::size_t kMaxBytes = std::size_t(16) << 20;
  std::vector<RecipeStep> stages;
};

// Parses and validates recipe text; `source` (the file name) starts every
// error message. Unknown stage types and keys, wrong types and out-of-range
// values throw InputError.
Recipe parseRecipe(const std::string& text, const std::string& source, const StageRegistry& registry);
// Reads and parses a recipe file.
Recipe loadRecipe(const std::string& path, const StageRegistry& registry);
nlohmann::json recipeToJson(const Recipe& recipe);
// Writes the recipe atomically (temporary file, then rename).
void saveRecipe(const Recipe& recipe, const std::string& path);

struct StageRun {
  std::string type;
  std::size_t points_in = 0;
  std::size_t points_out = 0;
  double ms = 0;
  bool grid_kept = false;  // the output still has the input's pixel grid (Cloud::isOrganised)
  nlohmann::json model;
  nlohmann::json diagnostics;
};

struct RecipeRun {
  CloudPtr cloud;  // the result
  std::vector<StageRun> stages;
};

// Runs the stages in order. Mask stages narrow an index list; only a stage
// that makes new points (or the end) materialises a cloud.
RecipeRun runRecipe(const Recipe& recipe, CloudPtr input, const StageRegistry& registry,
                    Progress& progress = Progress::none());

// The rule the CLI and the GUI share: a stage that leaves no point is an
// error (there is nothing to write, to show or to run the next stage on).
// Throws InputError "<source>: stage <number> (<type>) left no points<consequence>"
// when `run` kept none.
void requirePointsLeft(const StageRun& run, std::size_t number, const std::string& source,
                       const std::string& consequence = "");

// The `stages` array of the CLI's `filter` JSON.
nlohmann::json stageRunsToJson(const std::vector<StageRun>& runs);

}  // namespace wb
