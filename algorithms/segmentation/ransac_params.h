#pragma once
// The parameters every model-fitting stage shares (ransac_plane and the
// ransac_<shape> stages), declared once, and their typed reading.
#include <string>
#include <vector>

#include "algorithms/core/params.h"

namespace wb {

struct RansacParams {
  double distance_mm = 1.0;  // inlier threshold
  int max_iterations = 1000;
  std::string keep = "inliers";  // "inliers" or "outliers"
  int max_models = 1;
  long long min_inliers = 100;  // a second or later model with fewer inliers ends the search
  long long seed = 1;
};

// distance_mm, max_iterations, keep, max_models, min_inliers and seed, in
// that order; `distanceDefaultMm` is the stage's own default threshold (a
// line through a bar's points is wider than a plane's noise).
std::vector<ParamDecl> ransacParams(double distanceDefaultMm);
// The shared values of validated parameters.
RansacParams readRansacParams(const nlohmann::json& validated);

}  // namespace wb
