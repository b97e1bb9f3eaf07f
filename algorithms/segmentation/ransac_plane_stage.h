#pragma once
#include <Eigen/Core>
#include <cstdint>

#include "algorithms/core/stage.h"

namespace wb {

// Finds the dominant plane by RANSAC and keeps its inliers (or the rest).
// model: {"plane": [a, b, c, d] (unit normal, a x + b y + c z + d = 0, the
// viewpoint on the positive side), "inliers": n, "rms_mm"}; scalar = signed
// distance of every input point to the plane ("distance_mm").
// With max_models > 1 it extracts several planes in a row, each from the
// points the earlier ones left: "plane" and "rms_mm" stay the first
// (dominant) plane's, "inliers" counts every plane's points (the mask),
// "planes" lists each as {"plane", "inliers", "rms_mm"}; labels = each
// point's plane id (-1 for none); the scalar is the distance to a point's
// own plane, or to the nearest one.
class RansacPlaneStage : public Stage {
 public:
  const StageDecl& decl() const override;
  StageResult run(const InputPoints& input, const nlohmann::json& params, Progress& progress) const override;
};

struct PlaneFitOptions {
  double distance_mm = 1.0;  // inlier threshold
  int max_iterations = 1000;
  std::uint64_t seed = 1;
  Eigen::Vector3d viewpoint = Eigen::Vector3d::Zero();  // lies on the plane's positive side
  // fast only:
  double confidence = 0.999;  // for the adaptive iteration count
  int sample_size = 4096;     // hypotheses are scored on this many random points
  int candidates = 3;         // best hypotheses re-scored on every point
  int refine_iterations = 3;  // least-squares refits on all inliers
};

struct PlaneFit {
  Eigen::Vector4d plane = Eigen::Vector4d::Zero();  // [a, b, c, d], unit normal
  std::size_t inliers = 0;                          // input points within distance_mm of `plane`
  double rms_mm = 0;                                // RMS distance of those inliers
  int iterations = 0;                               // hypotheses drawn
};

// Ours: hypotheses from 3 random points scored on a fixed random subset,
// adaptive early stop, the best few re-scored on all points, then refined by
// PCA on all inliers. Deterministic for a given seed.
PlaneFit fitPlaneFast(const InputPoints& input, const PlaneFitOptions& options, Progress& progress);
// The papers' way: pcl::SACSegmentation (SACMODEL_PLANE, SAC_RANSAC,
// optimised coefficients), kept for comparison.
PlaneFit fitPlanePcl(const InputPoints& input, const PlaneFitOptions& options, Progress& progress);

}  // namespace wb
