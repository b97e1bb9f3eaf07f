#pragma once
// Robot pose conventions (DESIGN §3). One place that knows how each vendor
// writes an orientation, shared by program export, hand-eye calibration and
// the CLI `transform` command. A pose is an Eigen::Isometry3d with its
// translation in mm; the values of a convention are in that convention's own
// units (mm and degrees, except UR: metres and radians).
//
//   quat / abb                 x,y,z, qw,qx,qy,qz   (ABB q1..q4, q1 the scalar part)
//   kuka                       x,y,z, A,B,C         R = Rz(A)·Ry(B)·Rx(C)
//   fanuc / yaskawa / rpy      x,y,z, W,P,R         R = Rz(R)·Ry(P)·Rx(W) (about the fixed X, Y, Z)
//   ur                         x,y,z [m], rx,ry,rz  rotation vector [rad]
//   matrix                     m00..m33             4x4 row-major, translation in mm
#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

namespace wb {

enum class PoseConvention { Quaternion, Kuka, Rpy, UR, Matrix };

// "quat", "abb", "kuka", "fanuc", "yaskawa", "rpy", "ur", "matrix" (case-insensitive).
// Throws InputError "<source>: unknown pose convention 'x' (known: ...)".
PoseConvention parsePoseConvention(const std::string& name, const std::string& source);
// The canonical name: quat, kuka, rpy, ur, matrix.
std::string poseConventionName(PoseConvention c);
// "quat, abb, kuka, fanuc, yaskawa, rpy, ur, matrix".
std::string knownPoseConventionNames();
// 7, 6, 6, 6 or 16.
std::size_t poseValueCount(PoseConvention c);
// 10 km: no cell is larger, and solvers fed 1e200 mm overflowed (hand-eye's
// covariance crashed).
constexpr double kMaxPoseTranslationMm = 1e7;

// Column names for pose CSV files: x,y,z,qw,qx,qy,qz / x,y,z,a,b,c / x,y,z,w,p,r / x,y,z,rx,ry,rz / m00..m33.
std::vector<std::string> poseValueNames(PoseConvention c);

// Pose -> values. Quaternions come out unit length with qw >= 0; Euler angles
// with the y angle in [-90, 90] and the others in (-180, 180]; at gimbal lock
// (y angle = ±90°) the x angle carries the whole remaining rotation and the
// z angle is 0; the rotation vector has its angle in [0, π].
std::vector<double> poseToValues(const Eigen::Isometry3d& pose, PoseConvention c);
// Values -> pose. Throws InputError naming `source` for a wrong count,
// NaN/Inf, a translation beyond kMaxPoseTranslationMm, a zero or
// far-from-unit quaternion, or a matrix that is not a rigid transform
// (tolerance 1e-3 on R^T·R = I; slightly off matrices, e.g. printed with 4
// decimals, are re-orthonormalised).
Eigen::Isometry3d poseFromValues(const std::vector<double>& values, PoseConvention c, const std::string& source);
// Pose text as --pose and the GUI's pose fields take it: comma-separated
// numbers of convention `c`; without one, 7 values are a quaternion pose and
// 16 a matrix (6 values are ambiguous). Throws InputError naming `source`.
Eigen::Isometry3d poseFromText(const std::string& text, std::optional<PoseConvention> c, const std::string& source);

// Building blocks (angles in degrees, rotation vectors in radians).
// Angles (z, y, x) with R = Rz(z)·Ry(y)·Rx(x); exact to rounding also near
// and at gimbal lock.
Eigen::Vector3d zyxAnglesDeg(const Eigen::Matrix3d& rotation);
Eigen::Matrix3d rotationFromZyxDeg(double z_deg, double y_deg, double x_deg);
// Rotation vector (axis · angle) with the angle in [0, π], via Eigen::AngleAxisd
// (stable near 180°).
Eigen::Vector3d rotationVectorRad(const Eigen::Matrix3d& rotation);
Eigen::Matrix3d rotationFromRotationVectorRad(const Eigen::Vector3d& rotation_vector);
// Unit quaternion with the sign fixed: w > 0, or w == 0 and the first non-zero
// of x, y, z positive. `q` must not be zero.
Eigen::Quaterniond canonicalQuaternion(const Eigen::Quaterniond& q);
// Angle of the rotation a^-1·b in degrees (0..180), for tests and residuals.
double rotationAngleBetweenDeg(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b);

}  // namespace wb
