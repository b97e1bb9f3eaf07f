#pragma once
// A stage is a pure function: (cloud, the points to work on, validated
// parameters) -> result (kept points or a new cloud, models, diagnostics).
// It reports progress and honours cancellation through wb::Progress.
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "algorithms/core/cloud.h"
#include "algorithms/core/params.h"
#include "algorithms/core/progress.h"

namespace wb {

struct StageResult {
  // Mask stages: the points kept, as indices into the input cloud, in the
  // order of the stage's input (so ascending when the input was ascending).
  Indices kept;
  // Stages that make new points (voxel grid centroids) set this instead.
  std::shared_ptr<Cloud> produced;
  // Optional per-input-point data for previews, aligned with the input
  // (one value per input point, in input order): a label such as a cluster
  // id (-1 = none) and a scalar such as the signed distance to a model.
  std::vector<int> labels;
  std::vector<float> scalar;
  std::string scalar_name;  // e.g. "distance_mm"
  // Set by a preview of a stage that makes points: `kept` then says which
  // input points represent the new ones (their count is the count run()
  // gives) and `produced` is empty; run() makes the points.
  bool preview_only = false;
  nlohmann::json model = nlohmann::json::object();        // fitted model(s), e.g. {"plane": [a,b,c,d]}
  nlohmann::json diagnostics = nlohmann::json::object();  // counts, iterations, ...
  // Number of points the stage passes on.
  std::size_t pointsOut() const { return produced ? produced->size() : kept.size(); }
};

// The points a stage works on: all of the cloud's points, or a list of them.
class InputPoints {
 public:
  explicit InputPoints(const Cloud& cloud, const Indices* idx = nullptr) : cloud_(cloud), idx_(idx) {}
  std::size_t size() const { return idx_ ? idx_->size() : cloud_.size(); }
  // Index into the cloud of the k-th input point.
  int operator[](std::size_t k) const { return idx_ ? (*idx_)[k] : static_cast<int>(k); }
  const Cloud& cloud() const { return cloud_; }
  const Indices* indices() const { return idx_; }
  // Materialised index list (allocates when the input is "all points").
  Indices toIndices() const;

 private:
  const Cloud& cloud_;
  const Indices* idx_;
};

class Stage {
 public:
  virtual ~Stage() = default;
  virtual const StageDecl& decl() const = 0;
  // `params` has passed validateParams(decl(), ...). Throws InputError for
  // problems with this cloud (a field it lacks, too few points) and
  // Cancelled when progress.isCancelled().
  virtual StageResult run(const InputPoints& input, const nlohmann::json& params, Progress& progress) const = 0;
  // What a live preview needs (counts, masks, labels), for the GUI while a
  // value is being dragged. Stages that make points may skip making them
  // (StageResult::preview_only); the others give run()'s result.
  virtual StageResult preview(const InputPoints& input, const nlohmann::json& params, Progress& progress) const {
    return run(input, params, progress);
  }
};

class StageRegistry {
 public:
  void add(std::unique_ptr<Stage> stage);
  const Stage* find(const std::string& type) const;  // nullptr when unknown
  std::vector<const Stage*> all() const;
  std::string knownTypes() const;  // "pass_through, crop_box, ..." for messages

 private:
  std::vector<std::unique_ptr<Stage>> stages_;
};

}  // namespace wb
