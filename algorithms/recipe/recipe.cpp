#include "algorithms/recipe/recipe.h"

#include <chrono>
#include <limits>

#include "algorithms/core/atomic_file.h"
#include "algorithms/core/error.h"
#include "algorithms/core/json_input.h"
#include "algorithms/core/json_output.h"

namespace wb {

Recipe parseRecipe(const std::string& text, const std::string& source, const StageRegistry& registry) {
  if (text.size() > Recipe::kMaxBytes)
    throwInput(source, "is " + std::to_string(text.size() >> 20) + " MiB; a recipe is at most " +
                           std::to_string(Recipe::kMaxBytes >> 20) + " MiB (" + std::to_string(Recipe::kMaxStages) +
                           " stages)");
  nlohmann::json j = parseJson(text, source);
  if (!j.is_object()) throwInput(source, "a recipe must be a JSON object with \"version\" and \"stages\"");
  if (!j.contains("version")) throwInput(source, "missing \"version\" (expected 1)");
  if (!j["version"].is_number_integer() || j["version"].get<long long>() != Recipe::kVersion)
    throwInput(source, "unsupported recipe version " + j["version"].dump() + " (expected 1)");
  if (!j.contains("stages") || !j["stages"].is_array()) throwInput(source, "missing \"stages\" array");
  if (j["stages"].size() > Recipe::kMaxStages)
    throwInput(source, "has " + std::to_string(j["stages"].size()) + " stages; a recipe holds at most " +
                           std::to_string(Recipe::kMaxStages));
  for (auto it = j.begin(); it != j.end(); ++it)
    if (it.key() != "version" && it.key() != "stages" && it.key() != "name" && it.key() != "description")
      throwInput(source, "unknown top-level key '" + it.key() + "' (expected version, stages, name, description)");
  Recipe r;
  std::size_t n = 0;
  for (const auto& s : j["stages"]) {
    const std::string at = source + ": stage " + std::to_string(n++ + 1);
    if (!s.is_object()) throwInput(at, "is not a JSON object");
    if (!s.contains("type") || !s["type"].is_string()) throwInput(at, "has no \"type\" string");
    const std::string type = s["type"].get<std::string>();
    const Stage* stage = registry.find(type);
    if (!stage) throwInput(at, "unknown stage type '" + type + "' (known: " + registry.knownTypes() + ")");
    r.stages.push_back({type, validateParams(stage->decl(), s, source)});
  }
  return r;
}

Recipe loadRecipe(const std::string& path, const StageRegistry& registry) {
  return parseRecipe(readFile(path), path, registry);
}

nlohmann::json recipeToJson(const Recipe& recipe) {
  nlohmann::json stages = nlohmann::json::array();
  for (const auto& s : recipe.stages) {
    nlohmann::json o = nlohmann::json::object();
    o["type"] = s.type;
    for (auto it = s.params.begin(); it != s.params.end(); ++it) o[it.key()] = it.value();
    stages.push_back(o);
  }
  return {{"version", Recipe::kVersion}, {"stages", stages}};
}

void saveRecipe(const Recipe& recipe, const std::string& path) {
  writeFileAtomically(path, dumpJson(recipeToJson(recipe)) + "\n");
}

void requirePointsLeft(const StageRun& run, std::size_t number, const std::string& source,
                       const std::string& consequence) {
  if (run.points_out == 0)
    throwInput(source, "stage " + std::to_string(number) + " (" + run.type + ") left no points" + consequence);
}

RecipeRun runRecipe(const Recipe& recipe, CloudPtr input, const StageRegistry& registry, Progress& progress) {
  RecipeRun run;
  CloudPtr current = std::move(input);
  Indices active;
  bool narrowed = false;  // false: every point of `current` is active
  // What the stages found, per point of `current` (empty: nothing yet): the
  // label and distance fields of the result (Cloud::label, Cloud::distance).
  std::vector<std::uint32_t> label;
  std::vector<float> distance;
  const std::size_t n = recipe.stages.size();
  for (std::size_t i = 0; i < n; ++i) {
    const auto& step = recipe.stages[i];
    const Stage* stage = registry.find(step.type);
    if (!stage) throw InputError("unknown stage type '" + step.type + "'");
    progress.checkCancelled();
    progress.setStep(step.type);
    SubProgress sub(progress, double(i) / double(n), double(i + 1) / double(n));
    const InputPoints in(*current, narrowed ? &active : nullptr);
    const auto t0 = std::chrono::steady_clock::now();
    StageResult res = stage->run(in, step.params, sub);
    const auto t1 = std::chrono::steady_clock::now();
    StageRun rec;
    rec.type = step.type;
    rec.points_in = in.size();
    rec.points_out = res.pointsOut();
    rec.ms = std::chrono::duration<double, std::milli>(t1 - t0).count();
    rec.model = std::move(res.model);
    rec.diagnostics = std::move(res.diagnostics);
    // Mask stages keep the grid (subset keeps the pixels); a stage that makes points keeps it only if they have pixels.
    rec.grid_kept = res.produced ? res.produced->isOrganised() : current->isOrganised();
    run.stages.push_back(std::move(rec));
    if (!res.produced) {
      if (!res.labels.empty()) {  // a later stage's labels replace an earlier one's (or the file's)
        label.assign(current->size(), 0);
        for (std::size_t k = 0; k < in.size() && k < res.labels.size(); ++k)
          label[std::size_t(in[k])] = res.labels[k] >= 0 ? std::uint32_t(res.labels[k]) + 1 : 0;
      }
      if (!res.scalar.empty() && res.scalar_name == "distance_mm") {
        distance.assign(current->size(), std::numeric_limits<float>::quiet_NaN());
        for (std::size_t k = 0; k < in.size() && k < res.scalar.size(); ++k)
          distance[std::size_t(in[k])] = res.scalar[k];
      }
    }
    if (res.produced) {
      current = std::move(res.produced);
      active.clear();
      narrowed = false;
      label.clear();  // new points: what the earlier stages found was about the old ones
      distance.clear();
    } else {
      active = std::move(res.kept);
      narrowed = true;
    }
  }
  if (label.empty() && distance.empty()) {
    run.cloud = narrowed ? CloudPtr(current->subset(active)) : current;
  } else {
    std::shared_ptr<Cloud> out = narrowed ? current->subset(active) : std::make_shared<Cloud>(*current);
    auto pick = [&](const auto& src, auto& dst) {
      if (src.empty()) return;
      dst.resize(out->size());
      for (std::size_t k = 0; k < out->size(); ++k) dst[k] = src[narrowed ? std::size_t(active[k]) : k];
    };
    pick(label, out->label);
    pick(distance, out->distance);
    run.cloud = out;
  }
  progress.setProgress(1.0);
  return run;
}

nlohmann::json stageRunsToJson(const std::vector<StageRun>& runs) {
  nlohmann::json a = nlohmann::json::array();
  for (const auto& r : runs) {
    nlohmann::json o = {{"type", r.type}, {"points_in", r.points_in}, {"points_out", r.points_out}, {"ms", r.ms}};
    if (!r.model.empty()) o["model"] = r.model;
    if (!r.diagnostics.empty()) o["diagnostics"] = r.diagnostics;
    a.push_back(o);
  }
  return a;
}

}  // namespace wb
