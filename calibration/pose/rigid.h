#pragma once
// Small rigid-transform helpers shared by the calibration code. Transforms are
// Eigen::Isometry3d written a_T_b (maps frame b to frame a, DESIGN §3);
// translations in mm, angles in degrees at every interface.
#include <Eigen/Geometry>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "algorithms/core/math_constants.h"

namespace wb::calib {

using Pose = Eigen::Isometry3d;
using PoseList = std::vector<Pose, Eigen::aligned_allocator<Pose>>;

using wb::kPi;  // algorithms/core/math_constants.h
inline double deg(double rad) { return rad * 180.0 / kPi; }
inline double rad(double deg) { return deg * kPi / 180.0; }

// Rotation vector (axis * angle, radians) of R, and its inverse.
Eigen::Vector3d logRotation(const Eigen::Matrix3d& R);
Eigen::Matrix3d expRotation(const Eigen::Vector3d& w);

// Angle of the rotation R in degrees, in [0, 180].
double rotationAngleDeg(const Eigen::Matrix3d& R);
// Angle between two rotations in degrees.
double rotationDistanceDeg(const Eigen::Matrix3d& A, const Eigen::Matrix3d& B);

Pose makePose(const Eigen::Matrix3d& R, const Eigen::Vector3d& t);

// The rotation closest (Frobenius) to the mean of `rotations` (chordal L2 mean).
Eigen::Matrix3d meanRotation(const std::vector<Eigen::Matrix3d>& rotations);
// Projects a nearly orthonormal matrix onto SO(3).
Eigen::Matrix3d orthonormalize(const Eigen::Matrix3d& M);

// JSON 4x4 row-major nested array (DESIGN §3) and back. `source` names the
// input for the InputError thrown by poseFromJson (not 4x4 numbers, not rigid).
nlohmann::json poseToJson(const Pose& p);
Pose poseFromJson(const nlohmann::json& j, const std::string& source);

// Checks that a 4x4 matrix is a rigid transform (orthonormal rotation with
// det +1 within `tol`, last row 0 0 0 1); returns an empty string or the problem.
std::string rigidProblem(const Eigen::Matrix4d& m, double tol = 1e-3);

}  // namespace wb::calib
