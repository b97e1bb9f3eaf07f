#pragma once
#include "algorithms/core/stage.h"

namespace wb {

// Replaces the points of each cubic voxel (edge leaf_mm) by their centroid,
// as pcl::VoxelGrid does; intensity, colour and normals are averaged too.
// Voxels are numbered and ordered as PCL orders them (x fastest, then y, z).
class VoxelGridStage : public Stage {
 public:
  const StageDecl& decl() const override;
  StageResult run(const InputPoints& input, const nlohmann::json& params, Progress& progress) const override;
  // Which voxels run() would keep, without their centroids: `kept` holds one
  // representative point per voxel (see voxelGridRepresentatives).
  StageResult preview(const InputPoints& input, const nlohmann::json& params, Progress& progress) const override;
};

// The two implementations, public for benchmarks and tests.
std::shared_ptr<Cloud> voxelGridFast(const InputPoints& input, double leaf_mm, int min_points, Progress& progress);
// The preview: for each voxel holding at least min_points input points, the
// input point at which its count reached min_points (a cloud index), in input
// order. Its size is the number of points voxelGridFast makes; no centroids.
Indices voxelGridRepresentatives(const InputPoints& input, double leaf_mm, int min_points, Progress& progress);
std::shared_ptr<Cloud> voxelGridPcl(const InputPoints& input, double leaf_mm, int min_points, Progress& progress);

}  // namespace wb
