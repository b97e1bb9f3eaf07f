#include "algorithms/recipe/session.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>

#include "algorithms/core/error.h"
#include "algorithms/core/json_input.h"
#include "algorithms/recipe/builtin_stages.h"

namespace wb {

namespace {

namespace fs = std::filesystem;

const char* colouringName(LayerColouring c) {
  switch (c) {
    case LayerColouring::Height:
      return "height";
    case LayerColouring::Single:
      return "single";
    case LayerColouring::Preview:
      break;
  }
  return "preview";
}

nlohmann::json vec3(const double v[3]) { return nlohmann::json::array({v[0], v[1], v[2]}); }

void readVec3(const nlohmann::json& j, const std::string& key, const std::string& at, double out[3]) {
  if (!j.contains(key) || !j[key].is_array() || j[key].size() != 3) throwInput(at, "\"" + key + "\" must be [x, y, z]");
  for (int k = 0; k < 3; ++k) {
    if (!j[key][std::size_t(k)].is_number() || !std::isfinite(j[key][std::size_t(k)].get<double>()))
      throwInput(at, "\"" + key + "\" must hold three finite numbers");
    out[k] = j[key][std::size_t(k)].get<double>();
  }
}

// The folder of the session file, absolute and without "." or "..".
fs::path folderOf(const std::string& sessionPath) {
  std::error_code ec;
  fs::path p = fs::absolute(fs::path(sessionPath), ec);
  if (ec) p = fs::path(sessionPath);
  return p.lexically_normal().parent_path();
}

bool exists(const std::string& path) {
  std::error_code ec;
  return fs::exists(fs::path(path), ec);
}

// "#rgb" or "#rrggbb" (any case) as "#rrggbb"; empty when it is neither.
std::string normalColour(const std::string& text) {
  if (text.empty() || text[0] != '#' || (text.size() != 4 && text.size() != 7)) return {};
  std::string out = "#";
  for (std::size_t i = 1; i < text.size(); ++i) {
    const char c = char(std::tolower(static_cast<unsigned char>(text[i])));
    if (!std::isxdigit(static_cast<unsigned char>(c))) return {};
    out += c;
    if (text.size() == 4) out += c;
  }
  return out;
}

}  // namespace

// ---------------------------------------------------------------- the file

nlohmann::json sessionToJson(const SessionData& session, const std::string& sessionPath) {
  nlohmann::json layers = nlohmann::json::array();
  for (const SessionLayer& layer : session.layers) {
    Recipe recipe;
    recipe.stages = layer.recipe;
    layers.push_back({{"name", layer.name},
                      {"recipe", recipeToJson(recipe)},
                      {"visible", layer.visible},
                      {"colouring", colouringName(layer.colouring)},
                      {"colour", layer.colour},
                      {"point_size_px", layer.pointSize}});
  }
  const fs::path scan = fs::path(session.scanPath).lexically_normal();
  nlohmann::json j = {{"weldbench_session", SessionData::kVersion},
                      {"scan", scan.lexically_relative(folderOf(sessionPath)).generic_string()},
                      {"scan_absolute", session.scanPath},
                      {"scan_scale", session.scanScale},
                      {"layers", layers},
                      {"shown_layer", session.shownLayer},
                      {"saved_at", session.savedAt}};
  if (session.hasCamera) {
    const CameraState& c = session.camera;
    j["camera"] = {{"position", vec3(c.position)}, {"focal_point", vec3(c.focalPoint)},
                   {"view_up", vec3(c.viewUp)},    {"view_angle_deg", c.viewAngleDeg},
                   {"parallel", c.parallel},       {"parallel_scale", c.parallelScale}};
  }
  return j;
}

SessionData parseSession(const std::string& text, const std::string& sessionPath) {
  const std::string& source = sessionPath;
  const nlohmann::json j = parseJson(text, source);
  if (!j.is_object() || !j.contains("weldbench_session"))
    throwInput(source, "not a WeldBench session (no \"weldbench_session\" key)");
  if (!j["weldbench_session"].is_number_integer() || j["weldbench_session"].get<int>() != SessionData::kVersion)
    throwInput(source, "unsupported session version " + j["weldbench_session"].dump() + " (expected 1)");
  SessionData s;
  if (!j.contains("scan") || !j["scan"].is_string() || j["scan"].get<std::string>().empty())
    throwInput(source, "missing \"scan\" (the scan's file)");
  // The path beside the session first (the folder may have moved), then the absolute one.
  const std::string relative =
      (folderOf(sessionPath) / fs::path(j["scan"].get<std::string>())).lexically_normal().string();
  const std::string absolute =
      j.contains("scan_absolute") && j["scan_absolute"].is_string() ? j["scan_absolute"].get<std::string>() : "";
  s.scanPath = exists(relative) || absolute.empty() ? relative : absolute;
  if (!exists(s.scanPath)) throwInput(source, "the scan " + s.scanPath + " does not exist");
  if (j.contains("scan_scale")) {
    if (!j["scan_scale"].is_number() || !(j["scan_scale"].get<double>() > 0))
      throwInput(source, "\"scan_scale\" must be a number > 0");
    s.scanScale = j["scan_scale"].get<double>();
  }
  if (!j.contains("layers") || !j["layers"].is_array() || j["layers"].empty())
    throwInput(source, "missing \"layers\" (at least the scan)");
  std::size_t n = 0;
  for (const auto& l : j["layers"]) {
    const std::string at = source + ": layer " + std::to_string(++n);
    if (!l.is_object()) throwInput(at, "is not a JSON object");
    SessionLayer layer;
    if (!l.contains("name") || !l["name"].is_string() || l["name"].get<std::string>().empty())
      throwInput(at, "has no \"name\"");
    layer.name = l["name"].get<std::string>();
    if (!l.contains("recipe")) throwInput(at, "has no \"recipe\"");
    layer.recipe = parseRecipe(l["recipe"].dump(), at, builtinStages()).stages;
    if (n == 1 && !layer.recipe.empty()) throwInput(at, "must be the scan itself (a recipe with no stages)");
    if (n > 1 && layer.recipe.empty()) throwInput(at, "has an empty recipe (only the first layer is the scan)");
    if (l.contains("visible")) {
      if (!l["visible"].is_boolean()) throwInput(at, "\"visible\" must be true or false");
      layer.visible = l["visible"].get<bool>();
    }
    if (l.contains("colouring")) {
      const std::string c = l["colouring"].is_string() ? l["colouring"].get<std::string>() : std::string();
      if (c == "preview")
        layer.colouring = LayerColouring::Preview;
      else if (c == "height")
        layer.colouring = LayerColouring::Height;
      else if (c == "single")
        layer.colouring = LayerColouring::Single;
      else
        throwInput(at, "\"colouring\" must be one of preview, height, single");
    }
    if (l.contains("colour")) {
      layer.colour = normalColour(l["colour"].is_string() ? l["colour"].get<std::string>() : "");
      if (layer.colour.empty()) throwInput(at, "\"colour\" must be a colour such as \"#e0e0e0\"");
    }
    if (l.contains("point_size_px")) {
      if (!l["point_size_px"].is_number() || l["point_size_px"].get<double>() < 1 ||
          l["point_size_px"].get<double>() > 10)
        throwInput(at, "\"point_size_px\" must be in [1, 10]");
      layer.pointSize = l["point_size_px"].get<float>();
    }
    s.layers.push_back(std::move(layer));
  }
  if (j.contains("shown_layer")) {
    if (!j["shown_layer"].is_number_integer() || j["shown_layer"].get<long long>() < 0 ||
        j["shown_layer"].get<long long>() >= static_cast<long long>(s.layers.size()))
      throwInput(source, "\"shown_layer\" must be a layer index in [0, " + std::to_string(s.layers.size() - 1) + "]");
    s.shownLayer = j["shown_layer"].get<int>();
  }
  if (j.contains("camera")) {
    const auto& c = j["camera"];
    const std::string at = source + ": camera";
    if (!c.is_object()) throwInput(at, "is not a JSON object");
    readVec3(c, "position", at, s.camera.position);
    readVec3(c, "focal_point", at, s.camera.focalPoint);
    readVec3(c, "view_up", at, s.camera.viewUp);
    const double dx = s.camera.position[0] - s.camera.focalPoint[0], dy = s.camera.position[1] - s.camera.focalPoint[1],
                 dz = s.camera.position[2] - s.camera.focalPoint[2];
    if (dx * dx + dy * dy + dz * dz <= 0) throwInput(at, "the position equals the focal point");
    if (c.contains("view_angle_deg")) {
      if (!c["view_angle_deg"].is_number() || !(c["view_angle_deg"].get<double>() > 0) ||
          !(c["view_angle_deg"].get<double>() < 180))
        throwInput(at, "\"view_angle_deg\" must be in (0, 180)");
      s.camera.viewAngleDeg = c["view_angle_deg"].get<double>();
    }
    if (c.contains("parallel") && c["parallel"].is_boolean()) s.camera.parallel = c["parallel"].get<bool>();
    if (c.contains("parallel_scale") && c["parallel_scale"].is_number() && c["parallel_scale"].get<double>() > 0)
      s.camera.parallelScale = c["parallel_scale"].get<double>();
    s.hasCamera = true;
  }
  if (j.contains("saved_at") && j["saved_at"].is_string()) s.savedAt = j["saved_at"].get<std::string>();
  return s;
}

// ---------------------------------------------------------------- re-running

std::vector<CloudPtr> runRecipeSteps(CloudPtr base, const std::vector<RecipeStep>& steps, const std::string& source,
                                     Progress& progress) {
  std::vector<CloudPtr> out;
  CloudPtr current = std::move(base);
  const std::size_t n = steps.size();
  for (std::size_t i = 0; i < n; ++i) {
    Recipe one;
    one.stages = {steps[i]};
    SubProgress sub(progress, double(i) / double(n), double(i + 1) / double(n));
    RecipeRun run;
    try {
      run = runRecipe(one, current, builtinStages(), sub);
    } catch (const InputError& e) {
      throwInput(source + ": stage " + std::to_string(i + 1) + " (" + steps[i].type + ")", e.what());
    }
    requirePointsLeft(run.stages.front(), i + 1, source, "; nothing changed");
    current = run.cloud;
    out.push_back(current);
  }
  return out;
}

std::vector<CloudPtr> rerunSessionLayers(CloudPtr scan, const SessionData& session, const std::string& source,
                                         Progress& progress) {
  const std::size_t n = session.layers.size();
  std::vector<CloudPtr> clouds(n);
  if (n == 0) return clouds;
  clouds[0] = std::move(scan);
  for (std::size_t i = 1; i < n; ++i) {
    const auto& recipe = session.layers[i].recipe;
    std::size_t from = 0, done = 0;
    for (std::size_t k = 1; k < i; ++k) {
      const auto& r = session.layers[k].recipe;
      if (r.size() > done && r.size() <= recipe.size() &&
          std::equal(r.begin(), r.end(), recipe.begin(),
                     [](const RecipeStep& a, const RecipeStep& b) { return a.type == b.type && a.params == b.params; }))
        from = k, done = r.size();
    }
    SubProgress sub(progress, double(i - 1) / double(n), double(i) / double(n));
    const std::vector<RecipeStep> rest(recipe.begin() + std::ptrdiff_t(done), recipe.end());
    const std::string at = source + ": layer " + std::to_string(i + 1);
    clouds[i] = rest.empty() ? clouds[from] : runRecipeSteps(clouds[from], rest, at, sub).back();
  }
  progress.checkCancelled();
  return clouds;
}

}  // namespace wb
