#pragma once
// Least-squares fitting of a round bar (an infinite cylinder) to the visible
// part of its surface, for the steel-mesh planner. Written by hand (no Ceres
// in algorithms/): a robust start from circles in the bar's cross-section,
// then Levenberg-Marquardt on the true point-to-surface distance
// | (x - p) x d | - r with the radius fixed (given by the operator) or free.
#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "algorithms/geometry/cylinder_model.h"

namespace wb {

// The cylinder model is the geometry module's (distance, the least-squares refit).
using geometry::CylinderModel;

struct CylinderFitOptions {
  double radius = 0;        // > 0: fixed (given); 0: fitted
  double min_radius = 0.5;  // bounds for a fitted radius (mm)
  double max_radius = 60;
  double tolerance_mm = 0.5;  // final inlier band |residual| <= tolerance (mm); the fit narrows to it
  int ransac_hypotheses = 200;
  int max_points = 8000;  // the least-squares rounds use at most this many points (an even stride)
  std::uint64_t seed = 1;
  // Towards the camera (unit), or zero when unknown. A camera sees a bar's
  // near half only: points more than a fifth of the radius on the far side
  // of the axis (a support under the bar, the bar below a crossing) are not
  // the bar's, which keeps a larger cylinder through the bar's top and a
  // support's edge from fitting.
  Eigen::Vector3d view = Eigen::Vector3d::Zero();
};

struct CylinderFit {
  bool ok = false;
  CylinderModel model;
  std::vector<int> inliers;     // indices into the given points, |residual| <= tolerance_mm
  double rms_mm = 0;            // of the inliers
  double arc_span_deg = 0;      // angular coverage of the inliers around the axis (10 degree bins)
  double t_min = 0, t_max = 0;  // extent of the inliers along the axis, from model.point (robust percentiles)
  double coverage = 0;          // fraction of [t_min, t_max] (in bins of a radius) that holds inliers
};

// Fits a cylinder whose axis runs roughly along `direction_hint` (unit) to
// `points` (which may contain other surfaces and outliers). The result's
// model.point is the axis point at the middle of [t_min, t_max] and
// model.direction has a non-negative dot product with direction_hint.
CylinderFit fitCylinder(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& direction_hint,
                        const CylinderFitOptions& options);

}  // namespace wb
