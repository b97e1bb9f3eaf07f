#pragma once
// Pieces shared by the two mesh methods (mesh_planner.cpp, mesh_paper_chain.cpp).
#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <string>

#include "algorithms/planning/mesh_planner.h"

namespace wb::mesh_detail {

// Seed 000's pass-through, background plane and radius outlier removal,
// offered as the planner's paper_* keys (declared by meshPlannerDecl()).
struct MeshPaperGroups {
  ParamGroup pass, plane, radius;
};
MeshPaperGroups& meshPaperGroups();

// Feet of the common perpendicular of the lines (pa, da) and (pb, db):
// on_a = pa + ta da, on_b = pb + tb db. False when they are parallel.
bool commonPerpendicular(const Eigen::Vector3d& pa, const Eigen::Vector3d& da, const Eigen::Vector3d& pb,
                         const Eigen::Vector3d& db, double& ta, double& tb);

// Fixes the sign conventions of the result (mesh_planner.h), orders each
// layer across its bars and numbers them: upper first.
void orderAndNumberBars(MeshResult& r);

// The paper's chain (seed 000), planMesh's "paper" method.
MeshResult planMeshPaper(const Cloud& cloud, const nlohmann::json& p, Progress& progress);

}  // namespace wb::mesh_detail
