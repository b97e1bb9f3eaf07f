#include "algorithms/planning/pipe_intersection.h"

#include <algorithm>
#include <cmath>

#include "algorithms/core/error.h"
#include "algorithms/core/math_constants.h"

namespace wb {

using Eigen::Vector3d;

const char* pipeKindName(PipeKind kind) {
  switch (kind) {
    case PipeKind::Orthogonal:
      return "orthogonal";
    case PipeKind::Oblique:
      return "oblique";
    case PipeKind::Offset:
      return "offset";
    case PipeKind::ObliqueOffset:
      return "oblique_offset";
  }
  return "orthogonal";
}

namespace {

Vector3d across(const Vector3d& v, const Vector3d& axis) { return v - v.dot(axis) * axis; }

}  // namespace

PipeIntersection::PipeIntersection(const PipeAxis& main, const PipeAxis& branch, const Vector3d& branch_side,
                                   const std::string& source)
    : main_(main), branch_(branch) {
  main_.axis.normalize();
  branch_.axis.normalize();
  const Vector3d a = main_.axis;
  Vector3d b = branch_.axis;
  const Vector3d n = a.cross(b);
  const double sine = n.norm();
  if (!(sine > std::sin(2 * kPi / 180)))
    throwInput(source, "the two pipes' axes are (nearly) parallel (" +
                           formatNumber(std::asin(std::min(1.0, sine)) * 180 / kPi) +
                           " deg apart): they do not intersect");
  e1_ = n / sine;
  // Feet of the common perpendicular: m0 + u a = c0 + v b.
  const Vector3d d = branch_.point - main_.point;
  const double ab = a.dot(b), ad = a.dot(d), bd = b.dot(d), den = 1 - ab * ab;
  const double u = (ad - ab * bd) / den, v = (ab * ad - bd) / den;
  main_.point = main_.point + u * a;
  const Vector3d c = branch_.point + v * b;
  if (b.dot(branch_side - c) < 0) b = -b;
  branch_.axis = b;
  branch_.point = c;
  e1_ = a.cross(b).normalized();
  e2_ = b.cross(e1_);
  const double e = (c - main_.point).dot(e1_);
  offset_mm_ = std::abs(e);
  axis_angle_deg_ = std::acos(std::clamp(std::abs(ab), 0.0, 1.0)) * 180 / kPi;
  const double R = main_.radius_mm, r = branch_.radius_mm;
  if (!(r > 0) || !(R > 0)) throwInput(source, "a pipe radius is not positive");
  if (r > R)
    throwInput(source, "the branch pipe (radius " + formatNumber(r) + " mm) is larger than the main pipe (radius " +
                           formatNumber(R) +
                           " mm): a saddle curve exists only where the branch is the smaller or equal pipe");
  if (offset_mm_ + r > R * (1 + 1e-9))
    throwInput(source, "offset " + formatNumber(offset_mm_) + " mm + branch radius " + formatNumber(r) +
                           " mm exceeds the main radius " + formatNumber(R) +
                           " mm: the branch overhangs the main pipe and the intersection is not closed");
}

double PipeIntersection::root(double phi) const {
  const Vector3d a = main_.axis, b = branch_.axis;
  const Vector3d g = branch_.point + branch_.radius_mm * (std::cos(phi) * e1_ + std::sin(phi) * e2_) - main_.point;
  const Vector3d gp = across(g, a), bp = across(b, a);
  const double A = bp.squaredNorm(), B = 2 * gp.dot(bp), C = gp.squaredNorm() - main_.radius_mm * main_.radius_mm;
  // The discriminant is >= 0 by construction (|offset| + r <= R); rounding
  // at a tangency may make it a hair negative.
  const double disc = std::max(0.0, B * B - 4 * A * C);
  return (-B + std::sqrt(disc)) / (2 * A);
}

Vector3d PipeIntersection::point(double phi) const {
  return branch_.point + branch_.radius_mm * (std::cos(phi) * e1_ + std::sin(phi) * e2_) + root(phi) * branch_.axis;
}

Vector3d PipeIntersection::tangent(double phi) const {
  const double h = 1e-6;
  return (point(phi + h) - point(phi - h)).normalized();
}

Vector3d PipeIntersection::mainNormal(double phi) const {
  return across(point(phi) - main_.point, main_.axis).normalized();
}

Vector3d PipeIntersection::branchNormal(double phi) const {
  return across(point(phi) - branch_.point, branch_.axis).normalized();
}

double PipeIntersection::angleAround(const Vector3d& x) const {
  const Vector3d w = x - branch_.point;
  const double phi = std::atan2(w.dot(e2_), w.dot(e1_));
  return phi < 0 ? phi + 2 * kPi : phi;
}

double PipeIntersection::closestAngle(const Vector3d& x) const {
  const double guess = angleAround(x);
  // Golden-section search: the distance is unimodal in phi this close to the curve.
  double lo = guess - 0.2, hi = guess + 0.2;
  const double g = 0.5 * (std::sqrt(5.0) - 1);
  double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo);
  double f1 = (point(x1) - x).squaredNorm(), f2 = (point(x2) - x).squaredNorm();
  for (int it = 0; it < 60 && hi - lo > 1e-12; ++it) {
    if (f1 < f2) {
      hi = x2, x2 = x1, f2 = f1, x1 = hi - g * (hi - lo), f1 = (point(x1) - x).squaredNorm();
    } else {
      lo = x1, x1 = x2, f1 = f2, x2 = lo + g * (hi - lo), f2 = (point(x2) - x).squaredNorm();
    }
  }
  double phi = 0.5 * (lo + hi);
  phi = std::fmod(phi, 2 * kPi);
  return phi < 0 ? phi + 2 * kPi : phi;
}

namespace {
constexpr int kDense = 7200;  // arc-length table: one sample every 0.05 deg
}

double PipeIntersection::length() const {
  double len = 0;
  Vector3d prev = point(0);
  for (int k = 1; k <= kDense; ++k) {
    const Vector3d q = point(2 * kPi * k / kDense);
    len += (q - prev).norm();
    prev = q;
  }
  return len;
}

std::vector<double> PipeIntersection::equalArcLengthAngles(int count) const {
  std::vector<double> cum(kDense + 1, 0.0);
  Vector3d prev = point(0);
  for (int k = 1; k <= kDense; ++k) {
    const Vector3d q = point(2 * kPi * k / kDense);
    cum[k] = cum[k - 1] + (q - prev).norm();
    prev = q;
  }
  std::vector<double> out;
  out.reserve(std::max(0, count));
  std::size_t j = 0;
  for (int i = 0; i < count; ++i) {
    const double target = cum.back() * i / count;
    while (j + 1 < cum.size() && cum[j + 1] < target) ++j;
    const double span = cum[j + 1] - cum[j];
    const double f = span > 0 ? (target - cum[j]) / span : 0;
    out.push_back(2 * kPi * (j + f) / kDense);
  }
  return out;
}

PipeKind PipeIntersection::kind(const PipeKindTolerances& tol) const {
  const bool oblique = std::abs(90 - axis_angle_deg_) > tol.angle_tolerance_deg;
  const bool offset = offset_mm_ > tol.offset_tolerance_mm;
  return oblique ? (offset ? PipeKind::ObliqueOffset : PipeKind::Oblique)
                 : (offset ? PipeKind::Offset : PipeKind::Orthogonal);
}

Eigen::Isometry3d PipeIntersection::frameTPaper() const {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear().col(0) = e1_;
  T.linear().col(1) = e2_;
  T.linear().col(2) = branch_.axis;
  T.translation() = branch_.point;
  return T;
}

}  // namespace wb
