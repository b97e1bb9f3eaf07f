#pragma once
// The fitted models of a RANSAC stage's result drawn as a CloudView overlay
// (cloud_overlay.h): a plane patch over the inliers' extent (one per plane
// when there are several), a line segment
// over the inliers, a cylinder over the inliers' length, a cone from its
// apex to its farthest inlier, a sphere as a marker of the fitted radius, a
// circle as a closed polyline. Plain data, so the workbench builds it on its
// worker thread with the preview.
#include <QColor>
#include <QString>
#include <nlohmann/json.hpp>

#include "algorithms/core/stage.h"
#include "widgets/view/cloud_overlay.h"

namespace wb {

// The colour every model is drawn in: white, which neither the distance
// and height colour map (saturated blue .. red) nor the cluster colours
// (saturation 0.85) nor the removed grey produce, so the model stands out.
inline QColor modelOverlayColour() { return QColor(255, 255, 255); }

// `result` came from running a model-fitting stage on every point of `cloud`
// with the inlier threshold `inlierThresholdMm` (the parameter whose role is
// ParamRole::InlierThreshold); empty for a result without a model.
Overlay modelOverlay(const Cloud& cloud, const StageResult& result, double inlierThresholdMm);

// The fitted values, one line per model, for the panel: "Cylinder 1: radius
// 6.000 mm, axis (…), through (…), length 120.0 mm, 7200 inliers, RMS 0.05 mm".
// At most `maxLines` models, then "… and N more". Empty without a model.
QString describeModels(const nlohmann::json& model, int maxLines = 6);

}  // namespace wb
