#pragma once
// A WeldBench session file (issue 3, item 7; issue 13, item 3), without Qt:
// the scan's path and scale, every layer as its recipe from the scan, the
// shown layer and the camera. The GUI's session manager writes and reads it
// through these functions, and re-runs the layers with rerunSessionLayers.
//
// {"weldbench_session": 1, "scan": "scan.pcd" (relative to the session's
//  folder), "scan_absolute": "/abs/scan.pcd", "scan_scale": 1000,
//  "layers": [{"name": "Scan", "recipe": {"version": 1, "stages": []},
//              "visible": true, "colouring": "preview", "colour": "#ebebeb",
//              "point_size_px": 2}, ...],
//  "shown_layer": 0, "camera": {...}, "saved_at": "2026-12-24T12:00:00"}
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "algorithms/core/camera_state.h"
#include "algorithms/core/cloud.h"
#include "algorithms/core/progress.h"
#include "algorithms/recipe/recipe.h"

namespace wb {

// How a layer's points are coloured when it is shown.
enum class LayerColouring {
  Preview,  // the live preview of the chosen stage (kept/removed, distance, clusters)
  Height,   // the height colour map, whatever the stage
  Single,   // one colour (the layer's colour)
};

// One layer as the file records it: its recipe from the scan, not its points.
struct SessionLayer {
  std::string name;
  std::vector<RecipeStep> recipe;  // from the scan; empty for the scan itself
  bool visible = true;
  LayerColouring colouring = LayerColouring::Preview;
  std::string colour = "#ebebeb";  // #rrggbb
  float pointSize = 2.0f;          // pixels
};

struct SessionData {
  static constexpr int kVersion = 1;
  std::string scanPath;    // absolute
  double scanScale = 1.0;  // 1000 when the scan was scaled from metres
  std::vector<SessionLayer> layers;
  int shownLayer = 0;
  bool hasCamera = false;
  CameraState camera;
  std::string savedAt;  // ISO 8601, for the recovery bar
};

// The session file's JSON; the scan is stored relative to `sessionPath`'s
// folder as well as absolute, so a folder of scan + session can move.
nlohmann::json sessionToJson(const SessionData& session, const std::string& sessionPath);
// Parses and validates a session file's text: every recipe through the
// recipe parser, the scan's file, the colours, the camera, the layer indices.
// Throws InputError starting with `sessionPath`.
SessionData parseSession(const std::string& text, const std::string& sessionPath);

// Runs `steps` one at a time from `base`, materialising each step's result
// (the layer it makes). A stage's own error, or a step that leaves no point
// (requirePointsLeft), throws InputError starting with `source` and the step's number.
std::vector<CloudPtr> runRecipeSteps(CloudPtr base, const std::vector<RecipeStep>& steps, const std::string& source,
                                     Progress& progress = Progress::none());

// The clouds of the session's layers from its (scaled) scan: each layer from
// the layer whose recipe starts it (most recipes extend another), so shared
// steps run once. Element 0 is `scan`. Errors name `source` and the layer.
std::vector<CloudPtr> rerunSessionLayers(CloudPtr scan, const SessionData& session, const std::string& source,
                                         Progress& progress = Progress::none());

}  // namespace wb
