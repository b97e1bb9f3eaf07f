#pragma once
// The torch at a seam where two surfaces meet (a fillet's plates, a pipe
// saddle's two pipes), one geometry for every planner.
//
// In the cross-section perpendicular to the travel direction t, u_first runs
// from the seam along the first surface, u_second along the second (each
// pointing away from the other surface: u_first . n_second > 0); the
// opening angle is phi = angle(u_first, u_second). The work angle w is
// measured from the first surface towards the second (w = phi/2: the
// bisector); the travel angle tau tilts the torch along the travel, positive
// = push (the wire points ahead, the torch body leans back). The torch axis,
// from the wire tip up the torch, is
//   a = normalize(cos(tau) (cos(w) u_first + sin(w) v) - sin(tau) t),
// v the unit part of u_second perpendicular to u_first. The tool frame:
// Z = -a (towards the work), X along t made perpendicular to Z.
#include <Eigen/Geometry>

namespace wb {

struct SeamCorner {
  Eigen::Vector3d u_first = Eigen::Vector3d::UnitX(), u_second = Eigen::Vector3d::UnitZ();
  double opening_rad = 0;  // phi
};

// `t` the travel direction, `n_first` / `n_second` the surfaces' unit
// normals pointing out of the material (into the weld side). False when a
// normal is (nearly) along t or the two surfaces are (nearly) parallel.
bool seamCorner(const Eigen::Vector3d& t, const Eigen::Vector3d& n_first, const Eigen::Vector3d& n_second,
                SeamCorner& out);

// The work angle to use (radians): `work_rad`, or the bisector when it is 0.
// False when it lies outside the opening (0, phi); `w` is set either way.
bool workAngle(const SeamCorner& corner, double work_rad, double& w);

// The torch axis a for work angle w and travel angle tau (radians).
Eigen::Vector3d torchAxis(const SeamCorner& corner, const Eigen::Vector3d& t, double work_rad, double travel_rad);

// The tool orientation: Z = -axis, X along t (made perpendicular to Z).
Eigen::Quaterniond toolOrientation(const Eigen::Vector3d& axis, const Eigen::Vector3d& t);

}  // namespace wb
