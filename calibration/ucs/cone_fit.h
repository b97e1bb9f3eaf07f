#pragma once
// Fitting the concave cone of a calibration block (seed 003 §3.1, Eq. 7:
// PV·u = |PV| cos θ). A RANSAC start from oriented point triples, then a
// Ceres least-squares refinement in double precision on the orthogonal
// point-to-cone distance, with a robust loss scaled to the sensor noise and
// the tip and rim of the cone trimmed away (scanners misbehave at both).
//
// Why not pcl::SampleConsensusModelCone: it needs normals for every point,
// optimises in float on an algebraic residual (biased, PCL PR #6338/#3466,
// issue #5633). tests/bench/bench_cones.cpp compares the two.
#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "algorithms/geometry/cone_model.h"

namespace wb::ucs {

using Points3d = std::vector<Eigen::Vector3d>;

// The cone and its exact point-to-cone distance are the geometry module's
// (algorithms/geometry/cone_model.h, shared with the ransac_cone stage).
using geometry::Cone;
using geometry::coneCoordinates;
using geometry::coneFromOrientedTriple;
using geometry::ConePointCoordinates;

struct ConeFitOptions {
  std::string source = "cone fit";  // names the data in messages (file, cluster)
  // RANSAC start.
  double ransac_distance_mm = 0.5;   // inlier band of a hypothesis, and the widest band fitted
  int ransac_iterations = 1000;      // upper bound; stops early at 99.9 % confidence
  int ransac_sample_points = 3000;   // points (with normals) hypotheses are drawn from and scored on
  int normal_neighbours = 30;        // k of the PCA normals the hypotheses are built from
  double normal_tolerance_deg = 20;  // a scored point's normal must agree with the cone's within this
  std::uint64_t seed = 1;
  // The direction the block's axis is known to be near (the table's normal:
  // blocks stand on the table); zero = unknown. With it, only planes normal
  // to it count as the top face, and cone hypotheses and the final axis
  // must lie within axis_hint_tolerance_deg of it.
  Eigen::Vector3d axis_hint = Eigen::Vector3d::Zero();
  double axis_hint_tolerance_deg = 15;
  // Refinement.
  double noise_mm = 0;              // sensor noise (1 sigma); 0 = estimated from the residuals (MAD)
  double loss_scale = 2.0;          // Huber loss at loss_scale x noise
  double inlier_sigmas = 5.0;       // points farther than this many noise sigmas (or the RANSAC band) are not fitted
  double fixed_half_angle_deg = 0;  // > 0: the machined half-angle, held fixed
  double trim_tip_mm = 1.0;         // points closer than this to the apex (along the surface) are not fitted
  double trim_rim_mm = 1.0;         // nor points within this of the cone's rim
  double min_half_angle_deg = 5, max_half_angle_deg = 80;
  int min_points = 50;  // fewer fitted points than this is "no cone"
  int max_rounds = 8;   // refit / reselect rounds (on at most 4000 points) before the final fit on all
};

struct ConeFit {
  Cone cone;
  double rms_mm = 0;               // RMS orthogonal distance of the fitted points
  std::size_t points = 0;          // points in the final fit
  std::size_t ransac_inliers = 0;  // inliers of the RANSAC start among all points
  int ransac_iterations = 0;
  double noise_mm = 0;                                        // the noise used (given or estimated)
  double slant_min_mm = 0, slant_max_mm = 0;                  // fitted extent along the surface (after trimming)
  double rim_slant_mm = 0;                                    // where the cone's rim was found (before trimming)
  Eigen::Matrix3d apex_covariance = Eigen::Matrix3d::Zero();  // mm^2, from the Ceres covariance x residual variance
  Eigen::Vector3d apex_std_mm = Eigen::Vector3d::Zero();
  double axis_std_deg = 0;        // largest standard deviation of the axis direction
  double half_angle_std_deg = 0;  // 0 when fixed
  int ceres_iterations = 0;       // summed over the rounds
  int rounds = 0;
  std::vector<int> inliers;  // indices into the input points of the final fit
};

// The whole fit: RANSAC start, then refineCone. Throws InputError naming
// options.source when there are too few points or no cone is found.
ConeFit fitCone(const Points3d& points, const ConeFitOptions& options);

// The RANSAC start alone (hypotheses from three points and their PCA
// normals: the apex where the three tangent planes meet, the axis normal to
// the circle of unit directions from the apex), drawn and scored without the
// points of the dominant plane (a block's flat top, which a wide flat cone
// would otherwise fit); the apex must lie among the points. With an axis
// hint the top face is the dominant plane normal to the hint, the side wall
// (normals across the top's) is left out too, and the axis must be within
// 15 degrees of the top's normal and the hint. nullopt when no hypothesis
// has enough support. `inliers` (optional) receives the count among all points.
std::optional<Cone> ransacCone(const Points3d& points, const ConeFitOptions& options, std::size_t* inliers = nullptr,
                               int* iterations = nullptr);

// The Ceres refinement from a start (RANSAC or any other). Throws InputError
// when fewer than options.min_points survive the band and the trimming.
ConeFit refineCone(const Points3d& points, const Cone& start, const ConeFitOptions& options);

}  // namespace wb::ucs
