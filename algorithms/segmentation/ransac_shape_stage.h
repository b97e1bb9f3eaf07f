#pragma once
// RANSAC for the models beside the plane: line, circle (in 3D), sphere,
// cylinder and cone, built like ransac_plane (hypotheses scored on a fixed
// random subset, adaptive early stop, the best few re-scored on every point,
// then a least-squares refinement on all inliers). One stage class, one
// declaration per model type ("ransac_line", "ransac_circle",
// "ransac_sphere", "ransac_cylinder", "ransac_cone"); with max_models > 1 it
// extracts several models in a row, each from the points the earlier ones
// left (seed 000's four bars).
//
// Result: kept = the inliers of every model found (or the rest);
// scalar "distance_mm" = each point's distance to its own model, or to the
// nearest one when it belongs to none (signed, positive outside, for
// spheres, cylinders and cones; non-negative for lines and circles); labels
// = the model id of each point (-1 for none) when max_models > 1; model =
// {"models": [...], "inliers": total} with each entry as ShapeFit::toJson
// writes it.
//
// Cylinders need surface normals: two points with their normals give the
// axis (n1 x n2) and the centre (where the normal lines cross), a minimal
// sample of 2 instead of the 5 that points alone need. The cloud's normals
// are used when it has them; otherwise they are estimated (PCA of the
// normal_neighbours nearest points) for the scoring subset only, which is
// far cheaper than normals for every point. Cones too: three points with
// their normals give the apex (where the tangent planes meet) and the axis
// (algorithms/geometry/cone_model.h, shared with the UCS cone fit), 3 instead of 6; the
// distance is the exact orthogonal one. A cone's apex must lie within twice
// the points' radius of their centre: a wide cone with a distant apex is
// locally a plane and would fit any flat face.
#include <Eigen/Core>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <vector>

#include "algorithms/core/stage.h"

namespace wb {

enum class ShapeKind { Line, Circle, Sphere, Cylinder, Cone };

struct ShapeModel {
  ShapeKind kind = ShapeKind::Line;
  // Line: a point on it; circle, sphere: the centre; cylinder: a point on
  // the axis. For lines and cylinders, fitShapes puts it at the middle of
  // the inliers' extent along the axis. Cone: the apex.
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  // line, cylinder: direction; circle: plane normal; cone:
                                                    // from the apex into the opening (unit)
  double radius = 0;                                // circle, sphere, cylinder (mm)
  double half_angle_deg = 0;                        // cone
  // Distance of p to the model (signed for sphere, cylinder and cone: positive outside).
  double distance(const Eigen::Vector3d& p) const;
};

struct ShapeFitOptions {
  double distance_mm = 1.0;  // inlier threshold
  int max_iterations = 1000;
  std::uint64_t seed = 1;
  double min_radius_mm = 0;  // circle, sphere, cylinder: hypotheses outside are rejected
  double max_radius_mm = 1e6;
  double min_half_angle_deg = 5;  // cone: hypotheses outside are rejected
  double max_half_angle_deg = 80;
  int normal_neighbours = 20;   // cylinder, cone: when the cloud has no normals
  int max_models = 1;           // extracted one after another
  std::size_t min_inliers = 1;  // a second or later model with fewer inliers ends the search
  double confidence = 0.999;
  int sample_size = 4096;  // hypotheses are scored on this many random points
  int candidates = 3;      // best hypotheses re-scored on every point
  int refine_iterations = 4;
};

struct ShapeFit {
  ShapeModel model;
  std::size_t inliers = 0;      // input points within distance_mm of the model (and not taken by an earlier model)
  double rms_mm = 0;            // RMS distance of those inliers
  int iterations = 0;           // hypotheses drawn
  double t_min = 0, t_max = 0;  // line, cylinder, cone: the inliers' extent along the axis, from model.centre
  // {"type": "line", "inliers", "rms_mm", ...}: line "point", "direction",
  // "start", "end", "length_mm"; circle "centre", "normal", "radius_mm";
  // sphere "centre", "radius_mm"; cylinder "point", "direction", "radius_mm",
  // "start", "end", "length_mm" (start/end: the inliers' extent on the axis);
  // cone "apex", "axis", "half_angle_deg", "height_mm" (the farthest inlier
  // from the apex along the axis: where the cone is cut to draw it).
  nlohmann::json toJson() const;
};

// The recipe type of a model ("ransac_line", ...) and its short name ("line").
const char* shapeStageType(ShapeKind kind);
const char* shapeName(ShapeKind kind);

struct ShapeFits {
  std::vector<ShapeFit> fits;
  std::vector<int> labels;      // per input point: index into fits, -1 for none
  std::vector<float> distance;  // per input point, as the stage's scalar
};

// Fits up to options.max_models models in a row. Throws InputError (naming
// the cloud and `stage`) when the first model cannot be fitted: too few
// points, degenerate points (coincident, collinear, coplanar), no model
// within the radius (cone: half-angle) limits. Deterministic for a given seed.
ShapeFits fitShapes(ShapeKind kind, const InputPoints& input, const ShapeFitOptions& options, Progress& progress);

class RansacShapeStage : public Stage {
 public:
  explicit RansacShapeStage(ShapeKind kind) : kind_(kind) {}
  ShapeKind kind() const { return kind_; }
  const StageDecl& decl() const override;
  StageResult run(const InputPoints& input, const nlohmann::json& params, Progress& progress) const override;

 private:
  ShapeKind kind_;
};

}  // namespace wb
