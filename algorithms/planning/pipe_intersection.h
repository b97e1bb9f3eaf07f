#pragma once
// Two intersecting pipes (seed 001 §3-4) and the curve where they meet, for
// every kind of intersection: orthogonal, oblique (the axes at an angle other
// than 90 deg), offset (the axes do not meet) and both.
//
// The general curve, parametrised by the angle phi around the branch pipe:
// with e1 the axes' common perpendicular (main axis x branch axis), e2 =
// b x e1 and c the branch axis' foot of that perpendicular, the branch's
// generator g(phi) = c + r (cos phi e1 + sin phi e2) + s b meets the main
// cylinder where |P_a (g - m)| = R, a quadratic in s; the larger root is the
// outer sheet, where the branch leaves the main pipe (b points out of it).
// With the axes at 90 deg and no offset this is seed 001's Eqs. 4-7 in the
// frame (e1, a, b); seed 001's equations stay available as `paper001` for
// that case (saddle_curve.h) and are checked against this one.
//
// The curve exists all the way round only when the branch is the smaller or
// equal pipe and fits inside the main one (|offset| + r <= R); a larger
// branch is refused with that reason.
#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace wb {

enum class PipeKind { Orthogonal, Oblique, Offset, ObliqueOffset };
// "orthogonal", "oblique", "offset", "oblique_offset" (DESIGN §4.1's `kind`).
const char* pipeKindName(PipeKind kind);

struct PipeAxis {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();  // on the axis
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  // unit
  double radius_mm = 0;
};

// Classification tolerances: an axis angle within angle_tolerance_deg of 90
// is orthogonal, an offset up to offset_tolerance_mm is none.
struct PipeKindTolerances {
  double angle_tolerance_deg = 0.5;
  double offset_tolerance_mm = 0.5;
};

class PipeIntersection {
 public:
  PipeIntersection() = default;
  // `branch` must end at `main`: its axis is oriented here to point out of
  // the main pipe at the side where `branch_side` (a point on the branch,
  // e.g. its points' centroid) lies. Throws InputError naming `source` for
  // parallel axes, a branch larger than the main pipe or one that overhangs it.
  PipeIntersection(const PipeAxis& main, const PipeAxis& branch, const Eigen::Vector3d& branch_side,
                   const std::string& source);

  const PipeAxis& main() const { return main_; }
  const PipeAxis& branch() const { return branch_; }  // axis out of the main pipe, point = c (the foot)
  // Acute angle between the axes, deg (90 = perpendicular).
  double axisAngleDeg() const { return axis_angle_deg_; }
  // Length of the axes' common perpendicular, mm (>= 0).
  double offsetMm() const { return offset_mm_; }
  PipeKind kind(const PipeKindTolerances& tol = {}) const;

  // The curve point, unit tangent (increasing phi) and the two outward
  // surface normals at angle phi.
  Eigen::Vector3d point(double phi) const;
  Eigen::Vector3d tangent(double phi) const;
  Eigen::Vector3d mainNormal(double phi) const;
  Eigen::Vector3d branchNormal(double phi) const;
  // The angle of x round the branch axis (the curve's parameter of the
  // branch generator through x), in [0, 2 pi).
  double angleAround(const Eigen::Vector3d& x) const;
  // The angle of the curve point nearest to x, for x near the curve (within
  // a tenth of the branch radius): a search within 0.2 rad of angleAround(x).
  double closestAngle(const Eigen::Vector3d& x) const;

  // `count` angles round the curve at equal arc length, from phi = 0; the
  // curve's length.
  std::vector<double> equalArcLengthAngles(int count) const;
  double length() const;

  // Seed 001's frame: x = e1, y = the main axis, z = the branch axis, origin
  // where the axes meet (orthogonal, no offset); frame_T_paper maps Eqs. 4-7's
  // coordinates into this frame.
  Eigen::Isometry3d frameTPaper() const;

 private:
  double root(double phi) const;  // s of the outer sheet
  PipeAxis main_, branch_;
  Eigen::Vector3d e1_ = Eigen::Vector3d::UnitX(), e2_ = Eigen::Vector3d::UnitY();
  double axis_angle_deg_ = 90, offset_mm_ = 0;
};

}  // namespace wb
