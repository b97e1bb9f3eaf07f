#pragma once
// The cone model (one nappe), shared by the RANSAC cone stage and the
// cone-block UCS fit (calibration/ucs/cone_fit.h): the exact orthogonal
// point-to-cone distance (seed 003 §3.1, Eq. 7: PV·u = |PV| cos θ), the
// cone through three points with their surface normals (the minimal
// sample) and a least-squares refit on that distance (the UCS fit refines
// with Ceres instead: calibration/ucs/cone_refine.cpp).
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <vector>

namespace wb::geometry {

struct Cone {
  Eigen::Vector3d apex = Eigen::Vector3d::Zero();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  // unit, from the apex towards the opening
  double half_angle_deg = 45;
  // Signed orthogonal distance of p to the surface (> 0 away from the axis).
  double distance(const Eigen::Vector3d& p) const;
};
using ConeModel = Cone;

// Where a point lies relative to a cone, in the half-plane through the axis.
struct ConePointCoordinates {
  double distance_mm = 0;  // signed orthogonal distance to the surface: > 0 away from the axis
  double slant_mm = 0;     // distance from the apex to the foot of the perpendicular, along the surface
};

// The formula behind coneCoordinates, for any scalar (the RANSAC scoring
// loops run it in float with cos/sin of the half-angle computed once):
// w = p - apex, axis unit. With h = w·axis and rho = |w - h axis|, the
// surface line is rho cos θ = h sin θ, so the in-plane distance is
// rho cos θ - h sin θ and the foot lies at h cos θ + rho sin θ along it.
// Behind the apex (slant < 0) the nearest surface point is the apex itself.
template <typename T>
inline void coneDistanceSlant(const Eigen::Matrix<T, 3, 1>& w, const Eigen::Matrix<T, 3, 1>& axis, T cosHalf, T sinHalf,
                              T& distance, T& slant) {
  const T h = w.dot(axis);
  const T rho = std::sqrt(std::max(T(0), w.squaredNorm() - h * h));
  slant = h * cosHalf + rho * sinHalf;
  distance = rho * cosHalf - h * sinHalf;
  if (slant < 0) distance = (distance < 0 ? T(-1) : T(1)) * w.norm();
}

// Exact orthogonal distance to the nappe on the axis' positive side; behind
// the apex (slant < 0) the distance is the one to the apex, with the sign of
// the in-plane expression.
ConePointCoordinates coneCoordinates(const Cone& cone, const Eigen::Vector3d& p);

// The cone through three points p[i] with unit surface normals n[i]: the
// apex where the three tangent planes meet, the axis normal to the plane
// through the tips of the three unit directions from the apex, the
// half-angle their mean angle to the axis. False when the sample does not
// define one (nearly coplanar normals: a plane, a cylinder; a point at the apex).
bool coneFromOrientedTriple(const Eigen::Vector3d* p, const Eigen::Vector3d* n, Cone& cone);

// Least-squares refit from `cone` on at least six points: Levenberg-Marquardt
// on the axis tilt (2), the apex shift (3) and the half-angle; false when degenerate.
bool refitCone(const std::vector<Eigen::Vector3d>& points, Cone& cone);

}  // namespace wb::geometry
