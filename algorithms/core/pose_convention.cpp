#include "algorithms/core/pose_convention.h"

#include <Eigen/SVD>
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "algorithms/core/error.h"
#include "algorithms/core/math_constants.h"
#include "algorithms/core/number_text.h"

namespace wb {
namespace {

constexpr double kDeg = kPi / 180.0;

struct NamedConvention {
  const char* name;
  PoseConvention convention;
};
constexpr NamedConvention kNames[] = {
    {"quat", PoseConvention::Quaternion}, {"abb", PoseConvention::Quaternion}, {"kuka", PoseConvention::Kuka},
    {"fanuc", PoseConvention::Rpy},       {"yaskawa", PoseConvention::Rpy},    {"rpy", PoseConvention::Rpy},
    {"ur", PoseConvention::UR},           {"matrix", PoseConvention::Matrix},
};

}  // namespace

PoseConvention parsePoseConvention(const std::string& name, const std::string& source) {
  std::string lower = name;
  std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return std::tolower(c); });
  for (const auto& n : kNames)
    if (lower == n.name) return n.convention;
  throwInput(source, "unknown pose convention '" + name + "' (known: " + knownPoseConventionNames() + ")");
}

std::string poseConventionName(PoseConvention c) {
  switch (c) {
    case PoseConvention::Quaternion:
      return "quat";
    case PoseConvention::Kuka:
      return "kuka";
    case PoseConvention::Rpy:
      return "rpy";
    case PoseConvention::UR:
      return "ur";
    case PoseConvention::Matrix:
      return "matrix";
  }
  return "?";
}

std::string knownPoseConventionNames() {
  std::string s;
  for (const auto& n : kNames) s += (s.empty() ? "" : ", ") + std::string(n.name);
  return s;
}

std::size_t poseValueCount(PoseConvention c) {
  switch (c) {
    case PoseConvention::Quaternion:
      return 7;
    case PoseConvention::Matrix:
      return 16;
    default:
      return 6;
  }
}

std::vector<std::string> poseValueNames(PoseConvention c) {
  switch (c) {
    case PoseConvention::Quaternion:
      return {"x", "y", "z", "qw", "qx", "qy", "qz"};
    case PoseConvention::Kuka:
      return {"x", "y", "z", "a", "b", "c"};
    case PoseConvention::Rpy:
      return {"x", "y", "z", "w", "p", "r"};
    case PoseConvention::UR:
      return {"x", "y", "z", "rx", "ry", "rz"};
    case PoseConvention::Matrix: {
      std::vector<std::string> n;
      for (int r = 0; r < 4; ++r)
        for (int k = 0; k < 4; ++k) n.push_back("m" + std::to_string(r) + std::to_string(k));
      return n;
    }
  }
  return {};
}

Eigen::Vector3d zyxAnglesDeg(const Eigen::Matrix3d& R) {
  // Two steps instead of the textbook atan2 triple so that the result stays
  // exact near gimbal lock: take z from the first column, remove it, then
  // read y and x from M = Rz(z)^T·R = Ry(y)·Rx(x), whose row 1 is [0, cos x, -sin x]
  // and whose column 0 is [cos y, 0, -sin y] whatever z was.
  const double c0 = std::hypot(R(0, 0), R(1, 0));                    // |cos y|
  const double z = c0 > 1e-12 ? std::atan2(R(1, 0), R(0, 0)) : 0.0;  // at lock x takes it all
  const Eigen::Matrix3d M = Eigen::AngleAxisd(-z, Eigen::Vector3d::UnitZ()).toRotationMatrix() * R;
  const double y = std::atan2(-M(2, 0), M(0, 0));
  const double x = std::atan2(-M(1, 2), M(1, 1));
  // atan2 gives -180 for a -0 input: write half turns as +180 so equal rotations print alike.
  auto half = [](double deg) { return deg <= -180.0 ? deg + 360.0 : deg; };
  return {half(z / kDeg), std::clamp(y / kDeg, -90.0, 90.0), half(x / kDeg)};
}

Eigen::Matrix3d rotationFromZyxDeg(double z_deg, double y_deg, double x_deg) {
  return (Eigen::AngleAxisd(z_deg * kDeg, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(y_deg * kDeg, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(x_deg * kDeg, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

Eigen::Quaterniond canonicalQuaternion(const Eigen::Quaterniond& q) {
  // Components below 1e-12 count as zero: a half turn read from a matrix has
  // a w of ±1e-17 whose sign is rounding noise.
  Eigen::Quaterniond u = q.normalized();
  const double c[4] = {u.w(), u.x(), u.y(), u.z()};
  for (double v : c) {
    if (v > 1e-12) return u;
    if (v < -1e-12) return Eigen::Quaterniond(-u.w(), -u.x(), -u.y(), -u.z());
  }
  return u;
}

Eigen::Vector3d rotationVectorRad(const Eigen::Matrix3d& R) {
  // Eigen's matrix -> quaternion picks the largest diagonal term, so it stays
  // accurate near 180°, where the trace formula loses the axis.
  const Eigen::Quaterniond q = canonicalQuaternion(Eigen::Quaterniond(R));
  const double s = q.vec().norm();
  if (s == 0) return Eigen::Vector3d::Zero();
  const double angle = 2.0 * std::atan2(s, q.w());  // w >= 0: angle in [0, π]
  return q.vec() / s * angle;
}

Eigen::Matrix3d rotationFromRotationVectorRad(const Eigen::Vector3d& v) {
  const double angle = v.norm();
  if (angle == 0) return Eigen::Matrix3d::Identity();
  return Eigen::AngleAxisd(angle, v / angle).toRotationMatrix();
}

double rotationAngleBetweenDeg(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  const Eigen::Quaterniond q(a.transpose() * b);
  return 2.0 * std::atan2(q.vec().norm(), std::abs(q.w())) / kDeg;
}

std::vector<double> poseToValues(const Eigen::Isometry3d& pose, PoseConvention c) {
  const Eigen::Vector3d t = pose.translation();
  const Eigen::Matrix3d R = pose.linear();
  switch (c) {
    case PoseConvention::Quaternion: {
      const Eigen::Quaterniond q = canonicalQuaternion(Eigen::Quaterniond(R));
      return {t.x(), t.y(), t.z(), q.w(), q.x(), q.y(), q.z()};
    }
    case PoseConvention::Kuka: {
      const Eigen::Vector3d zyx = zyxAnglesDeg(R);
      return {t.x(), t.y(), t.z(), zyx[0], zyx[1], zyx[2]};  // A (z), B (y), C (x)
    }
    case PoseConvention::Rpy: {
      const Eigen::Vector3d zyx = zyxAnglesDeg(R);
      return {t.x(), t.y(), t.z(), zyx[2], zyx[1], zyx[0]};  // W (x), P (y), R (z)
    }
    case PoseConvention::UR: {
      const Eigen::Vector3d r = rotationVectorRad(R);
      return {t.x() / 1000.0, t.y() / 1000.0, t.z() / 1000.0, r.x(), r.y(), r.z()};
    }
    case PoseConvention::Matrix: {
      std::vector<double> v;
      const Eigen::Matrix4d m = pose.matrix();
      for (int r = 0; r < 4; ++r)
        for (int k = 0; k < 4; ++k) v.push_back(m(r, k));
      return v;
    }
  }
  return {};
}

Eigen::Isometry3d poseFromValues(const std::vector<double>& v, PoseConvention c, const std::string& source) {
  const std::size_t n = poseValueCount(c);
  if (v.size() != n)
    throwInput(source, "a " + poseConventionName(c) + " pose has " + std::to_string(n) + " values, got " +
                           std::to_string(v.size()));
  for (std::size_t i = 0; i < v.size(); ++i)
    if (!std::isfinite(v[i]))
      throwInput(source, "value " + std::to_string(i + 1) + " (" + poseValueNames(c)[i] + ") is not a finite number");
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  switch (c) {
    case PoseConvention::Quaternion: {
      const Eigen::Quaterniond q(v[3], v[4], v[5], v[6]);
      const double norm = q.norm();
      if (norm == 0) throwInput(source, "zero quaternion");
      if (std::abs(norm - 1.0) > 1e-3)
        throwInput(source, "quaternion is not unit length (norm " + formatNumber(norm) + "; expected 1 ± 0.001)");
      pose.linear() = q.normalized().toRotationMatrix();
      pose.translation() = Eigen::Vector3d(v[0], v[1], v[2]);
      break;
    }
    case PoseConvention::Kuka:
      pose.linear() = rotationFromZyxDeg(v[3], v[4], v[5]);
      pose.translation() = Eigen::Vector3d(v[0], v[1], v[2]);
      break;
    case PoseConvention::Rpy:
      pose.linear() = rotationFromZyxDeg(v[5], v[4], v[3]);
      pose.translation() = Eigen::Vector3d(v[0], v[1], v[2]);
      break;
    case PoseConvention::UR:
      pose.linear() = rotationFromRotationVectorRad(Eigen::Vector3d(v[3], v[4], v[5]));
      pose.translation() = Eigen::Vector3d(v[0], v[1], v[2]) * 1000.0;
      break;
    case PoseConvention::Matrix: {
      Eigen::Matrix4d m;
      for (int r = 0; r < 4; ++r)
        for (int k = 0; k < 4; ++k) m(r, k) = v[std::size_t(r * 4 + k)];
      if (std::abs(m(3, 0)) > 1e-9 || std::abs(m(3, 1)) > 1e-9 || std::abs(m(3, 2)) > 1e-9 ||
          std::abs(m(3, 3) - 1) > 1e-9)
        throwInput(source, "the last row of a pose matrix must be 0 0 0 1");
      const Eigen::Matrix3d R = m.block<3, 3>(0, 0);
      const double off = (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
      if (off > 1e-3 || R.determinant() <= 0)
        throwInput(source, "the rotation part is not a rotation (R^T·R differs from I by " + formatNumber(off) +
                               ", det " + formatNumber(R.determinant()) + ")");
      // Nearest rotation (polar decomposition): matrices printed with few decimals are slightly off.
      Eigen::JacobiSVD<Eigen::Matrix3d> svd(R, Eigen::ComputeFullU | Eigen::ComputeFullV);
      pose.linear() = svd.matrixU() * svd.matrixV().transpose();
      pose.translation() = m.block<3, 1>(0, 3);
      break;
    }
  }
  const double far = pose.translation().cwiseAbs().maxCoeff();
  if (far > kMaxPoseTranslationMm)
    throwInput(source, "translation " + formatNumber(far) + " mm is beyond the " + formatNumber(kMaxPoseTranslationMm) +
                           " mm (10 km) a robot cell can hold");
  return pose;
}

Eigen::Isometry3d poseFromText(const std::string& text, std::optional<PoseConvention> c, const std::string& source) {
  std::vector<double> values;
  std::string field;
  std::istringstream in(text);
  while (std::getline(in, field, ',')) {
    // Spaces around a value are what people type after a comma.
    while (!field.empty() && std::isspace(static_cast<unsigned char>(field.back()))) field.pop_back();
    while (!field.empty() && std::isspace(static_cast<unsigned char>(field.front()))) field.erase(0, 1);
    double v = 0;  // as the files read numbers: no hex
    if (!parseNumberText(field, v))
      throwInput(source, "'" + field +
                             "' is not a number (expected comma-separated values, e.g. "
                             "\"-272.08,647.67,419.28,-174.76,3.37,20.09\")");
    values.push_back(v);
  }
  if (!c) {
    if (values.size() == 7)
      c = PoseConvention::Quaternion;
    else if (values.size() == 16)
      c = PoseConvention::Matrix;
    else
      throwInput(source,
                 std::to_string(values.size()) + " values need --convention (" + knownPoseConventionNames() + ")");
  }
  return poseFromValues(values, *c, source);
}

}  // namespace wb
