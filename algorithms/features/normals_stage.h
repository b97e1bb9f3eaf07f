#pragma once
#include <Eigen/Core>
#include <vector>

#include "algorithms/core/stage.h"

namespace wb {

// Surface normals by PCA of each point's neighbourhood (k nearest, or all
// within radius_mm), oriented towards a viewpoint, as
// pcl::NormalEstimationOMP computes them. Produces the input points with
// their normals filled; scalar = surface curvature (lambda0 / sum of lambdas).
class NormalsStage : public Stage {
 public:
  const StageDecl& decl() const override;
  StageResult run(const InputPoints& input, const nlohmann::json& params, Progress& progress) const override;
};

struct NormalsOptions {
  int k = 30;            // neighbours, used when radius_mm == 0
  double radius_mm = 0;  // > 0: every neighbour within this distance
  Eigen::Vector3f viewpoint = Eigen::Vector3f::Zero();
  bool use_pcl = false;  // pcl::NormalEstimationOMP instead of our loop (same maths)
  int threads = 0;       // 0 = all
  // When set (k nearest, not PCL): filled with each point's k nearest input
  // positions, k per point (itself among them), for a caller that needs them
  // too (region growing) and would otherwise search again.
  std::vector<int>* neighbours_out = nullptr;
};

struct NormalsResult {
  std::vector<Eigen::Vector3f> normals;  // one per input point; zero where too few neighbours
  std::vector<float> curvature;          // one per input point; 0 where too few neighbours
  std::size_t invalid = 0;               // points with too few neighbours for a normal
};

// The smallest eigenvalue of a symmetric positive semi-definite 3x3 matrix
// and a unit eigenvector of it (what pcl::eigen33 gives, in double and by
// Newton's method on the characteristic polynomial instead of trigonometry).
// False when the matrix is zero or not finite.
bool smallestEigenpair(const Eigen::Matrix3d& matrix, double& value, Eigen::Vector3d& vector);

// Neighbours are searched among the input points only.
NormalsResult estimateNormals(const InputPoints& input, const NormalsOptions& options, Progress& progress);

}  // namespace wb
