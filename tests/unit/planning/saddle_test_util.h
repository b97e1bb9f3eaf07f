#pragma once
// Pipe-saddle tests' shared pieces: a simulated pipe scan, and the errors of
// a saddle result against the simulator's truth (its pipes and its curve,
// 3600 points computed by the simulator, not by the planner).
#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "algorithms/core/math_constants.h"
#include "algorithms/planning/saddle_planner.h"
#include "algorithms/planning/torch_frame.h"
#include "algorithms/simulation/scan_simulator.h"

namespace wbtest {

inline wb::SimulatedScan simulatePipe(double axis_angle_deg, double offset_mm, double R, double r, double noise_mm,
                                      double spacing_mm, int seed) {
  const nlohmann::json p = {{"axis_angle_deg", axis_angle_deg},
                            {"offset_mm", offset_mm},
                            {"main_radius_mm", R},
                            {"branch_radius_mm", r},
                            {"noise_mm", noise_mm},
                            {"spacing_mm", spacing_mm},
                            {"seed", seed}};
  return wb::simulate("pipe", p);
}

inline Eigen::Vector3d jvec(const nlohmann::json& j) {
  return {j[0].get<double>(), j[1].get<double>(), j[2].get<double>()};
}

// Signed distance of x to a truth pipe {"point", "axis", "radius_mm"} (positive outside).
inline double truthDistance(const nlohmann::json& pipe, const Eigen::Vector3d& x) {
  const Eigen::Vector3d a = jvec(pipe["axis"]).normalized(), w = x - jvec(pipe["point"]);
  return (w - w.dot(a) * a).norm() - pipe["radius_mm"].get<double>();
}

// Nearest point of the closed truth polyline: its distance and the index of the nearest vertex.
inline double polylineDistance(const std::vector<Eigen::Vector3d>& poly, const Eigen::Vector3d& x, std::size_t* at) {
  std::size_t best = 0;
  double bd = 1e300;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const double d = (poly[i] - x).squaredNorm();
    if (d < bd) bd = d, best = i;
  }
  double out = std::sqrt(bd);
  for (const std::size_t j : {(best + poly.size() - 1) % poly.size(), (best + 1) % poly.size()}) {
    const Eigen::Vector3d s = poly[j] - poly[best];
    const double t = std::clamp((x - poly[best]).dot(s) / s.squaredNorm(), 0.0, 1.0);
    out = std::min(out, (poly[best] + t * s - x).norm());
  }
  if (at) *at = best;
  return out;
}

struct SaddleErrors {
  double radius_mm = 0, axis_angle_deg = 0, offset_mm = 0;
  double curve_rms_mm = 0;  // the model curve's samples to the truth curve
  double path_rms_mm = 0;   // the poses' seam points to the truth curve
  double path_mean_mm = 0, path_sd_mm = 0;
  double attitude_rms_rad = 0, attitude_max_rad = 0;  // torch axis against the truth's (same angles)
};

inline SaddleErrors saddleErrors(const wb::SaddleResult& r, const nlohmann::json& truth, const nlohmann::json& params) {
  using Eigen::Vector3d;
  const nlohmann::json p = wb::validateParams(wb::saddlePlannerDecl(), params, "test");
  SaddleErrors e;
  const nlohmann::json& tm = truth["pipes"][0];
  const nlohmann::json& tb = truth["pipes"][1];
  e.radius_mm = std::max(std::abs(r.main.pipe.radius_mm - tm["radius_mm"].get<double>()),
                         std::abs(r.branch.pipe.radius_mm - tb["radius_mm"].get<double>()));
  auto axisErr = [](const Vector3d& a, const Vector3d& b) {
    return std::acos(std::min(1.0, std::abs(a.normalized().dot(b.normalized())))) * wb::kRadToDeg;
  };
  e.axis_angle_deg =
      std::max(axisErr(r.main.pipe.axis, jvec(tm["axis"])), axisErr(r.branch.pipe.axis, jvec(tb["axis"])));
  e.axis_angle_deg =
      std::max(e.axis_angle_deg, std::abs(r.curve.axisAngleDeg() - truth["axis_angle_deg"].get<double>()));
  e.offset_mm = std::abs(r.curve.offsetMm() - std::abs(truth["offset_mm"].get<double>()));
  std::vector<Vector3d> poly;
  for (const auto& q : truth["curve"]) poly.push_back(jvec(q));
  double sq = 0;
  for (const auto& x : r.model_samples) sq += std::pow(polylineDistance(poly, x, nullptr), 2);
  e.curve_rms_mm = std::sqrt(sq / double(r.model_samples.size()));
  const double work = p["work_angle_deg"].get<double>() * wb::kDegToRad;
  const double travel = p["travel_angle_deg"].get<double>() * wb::kDegToRad;
  double psq = 0, psum = 0, asq = 0;
  for (const auto& sp : r.poses) {
    std::size_t i = 0;
    const double d = polylineDistance(poly, sp.seam, &i);
    psq += d * d;
    psum += d;
    const Vector3d q = poly[i];
    Vector3d t = (poly[(i + 1) % poly.size()] - poly[(i + poly.size() - 1) % poly.size()]).normalized();
    const Vector3d x_axis = sp.pose.q * Vector3d::UnitX();
    if (t.dot(x_axis) < 0) t = -t;
    auto normal = [&](const nlohmann::json& pipe) {
      const Vector3d a = jvec(pipe["axis"]).normalized(), w = q - jvec(pipe["point"]);
      return Vector3d((w - w.dot(a) * a).normalized());
    };
    wb::SeamCorner c;
    double w = 0;
    if (!wb::seamCorner(t, normal(tm), normal(tb), c) || !wb::workAngle(c, work, w)) continue;
    const Vector3d truth_axis = wb::torchAxis(c, t, w, travel);
    const double ang = std::atan2(truth_axis.cross(sp.axis).norm(), truth_axis.dot(sp.axis));
    asq += ang * ang;
    e.attitude_max_rad = std::max(e.attitude_max_rad, ang);
  }
  const double n = double(r.poses.size());
  e.path_rms_mm = std::sqrt(psq / n);
  e.path_mean_mm = psum / n;
  e.path_sd_mm = std::sqrt(std::max(0.0, psq / n - e.path_mean_mm * e.path_mean_mm));
  e.attitude_rms_rad = std::sqrt(asq / n);
  return e;
}

// Issue 16's bounds, 2x better than seed 001 Table 4 (RMS 0.1789 mm, attitude 0.195 rad at the ends).
inline void expectWithinIssue16Bounds(const wb::SaddleResult& r, const SaddleErrors& e, const nlohmann::json& truth) {
  EXPECT_EQ(std::string(wb::pipeKindName(r.kind)), truth["kind"].get<std::string>());
  EXPECT_LE(e.radius_mm, 0.05);
  EXPECT_LE(e.axis_angle_deg, 0.05);
  EXPECT_LE(e.offset_mm, 0.1);
  EXPECT_LE(e.curve_rms_mm, 0.05);
  EXPECT_LE(e.path_rms_mm, 0.09);
  EXPECT_LE(e.attitude_rms_rad, 0.05);
  EXPECT_LE(e.attitude_max_rad, 0.1);
  EXPECT_LE(r.max_step_deg, 0.2);
}

}  // namespace wbtest
