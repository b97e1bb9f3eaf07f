#include "algorithms/recipe/builtin_stages.h"

#include "algorithms/features/normals_stage.h"
#include "algorithms/filters/crop_box_stage.h"
#include "algorithms/filters/pass_through_stage.h"
#include "algorithms/filters/radius_outlier_stage.h"
#include "algorithms/filters/statistical_outlier_stage.h"
#include "algorithms/filters/voxel_grid_stage.h"
#include "algorithms/segmentation/euclidean_clusters_stage.h"
#include "algorithms/segmentation/ransac_plane_stage.h"
#include "algorithms/segmentation/ransac_shape_stage.h"
#include "algorithms/segmentation/region_growing_stage.h"

namespace wb {

const StageRegistry& builtinStages() {
  static const StageRegistry registry = [] {
    StageRegistry r;
    // In pipeline order, as the GUI lists them.
    r.add(std::make_unique<PassThroughStage>());
    r.add(std::make_unique<CropBoxStage>());
    r.add(std::make_unique<VoxelGridStage>());
    r.add(std::make_unique<StatisticalOutlierStage>());
    r.add(std::make_unique<RadiusOutlierStage>());
    r.add(std::make_unique<NormalsStage>());
    r.add(std::make_unique<RansacPlaneStage>());
    for (ShapeKind kind : {ShapeKind::Line, ShapeKind::Circle, ShapeKind::Sphere, ShapeKind::Cylinder, ShapeKind::Cone})
      r.add(std::make_unique<RansacShapeStage>(kind));
    r.add(std::make_unique<EuclideanClustersStage>());
    r.add(std::make_unique<RegionGrowingStage>());
    return r;
  }();
  return registry;
}

}  // namespace wb
