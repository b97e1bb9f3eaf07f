#pragma once
// Reading plan-like JSON with messages "<source>: <json path>: <problem>":
// the plan parser's checks, shared with the files that carry poses of their
// own (the seam model library).
#include <Eigen/Geometry>
#include <cmath>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "algorithms/core/error.h"
#include "algorithms/core/pose_convention.h"
#include "algorithms/planning/plan.h"

namespace wb {

// Positions beyond 100 m are a unit mistake (metres read as mm are the other
// way round) or garbage; no welding cell is that big.
constexpr double kMaxCoordinateMm = 1e5;

class PlanReader {
 public:
  explicit PlanReader(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void fail(const std::string& path, const std::string& problem) const {
    throwInput(source_, path.empty() ? problem : path + ": " + problem);
  }

  void onlyKeys(const nlohmann::json& o, const std::string& path, const std::vector<std::string>& allowed) const {
    for (auto it = o.begin(); it != o.end(); ++it) {
      bool ok = false;
      for (const auto& a : allowed) ok = ok || a == it.key();
      if (!ok) {
        std::string list;
        for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
        fail(path.empty() ? it.key() : path + "." + it.key(), "unknown key (expected one of " + list + ")");
      }
    }
  }

  const nlohmann::json& member(const nlohmann::json& o, const std::string& path, const std::string& key,
                               const char* what) const {
    if (!o.contains(key)) fail(path, "missing \"" + key + "\" (" + what + ")");
    return o.at(key);
  }

  double number(const nlohmann::json& v, const std::string& path) const {
    if (!v.is_number()) fail(path, "expected a number, got " + v.dump());
    const double d = v.get<double>();
    if (!std::isfinite(d)) fail(path, "not a finite number");
    return d;
  }

  int integer(const nlohmann::json& v, const std::string& path, int lo, int hi) const {
    if (!v.is_number_integer()) fail(path, "expected a whole number, got " + v.dump());
    const long long i = v.get<long long>();
    if (i < lo || i > hi)
      fail(path, std::to_string(i) + " is out of range [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    return int(i);
  }

  std::string text(const nlohmann::json& v, const std::string& path) const {
    if (!v.is_string()) fail(path, "expected a string, got " + v.dump());
    return v.get<std::string>();
  }

  std::vector<double> numbers(const nlohmann::json& v, const std::string& path, std::size_t n) const {
    if (!v.is_array() || v.size() != n)
      fail(path, "expected an array of " + std::to_string(n) + " numbers, got " + v.dump());
    std::vector<double> out;
    for (std::size_t i = 0; i < n; ++i) out.push_back(number(v[i], path + "[" + std::to_string(i) + "]"));
    return out;
  }

  Eigen::Isometry3d transform(const nlohmann::json& v, const std::string& path) const {
    if (!v.is_array() || v.size() != 4) fail(path, "expected a 4x4 row-major nested array");
    std::vector<double> m;
    for (std::size_t r = 0; r < 4; ++r) {
      const auto row = numbers(v[r], path + "[" + std::to_string(r) + "]", 4);
      m.insert(m.end(), row.begin(), row.end());
    }
    for (int i : {3, 7, 11})
      if (std::abs(m[std::size_t(i)]) > kMaxCoordinateMm)
        fail(path, "translation " + formatNumber(m[std::size_t(i)]) + " mm is beyond 100 m (units must be mm)");
    try {
      return poseFromValues(m, PoseConvention::Matrix, "");
    } catch (const InputError& e) {
      fail(path, e.what());
    }
  }

  PlanPose pose(const nlohmann::json& v, const std::string& path) const {
    if (!v.is_object()) fail(path, "expected an object {\"p\": [x,y,z], \"q\": [w,x,y,z]}");
    onlyKeys(v, path, {"p", "q", "v"});
    PlanPose out;
    const auto p = numbers(member(v, path, "p", "position [x,y,z] in mm"), path + ".p", 3);
    for (std::size_t i = 0; i < 3; ++i)
      if (std::abs(p[i]) > kMaxCoordinateMm)
        fail(path + ".p[" + std::to_string(i) + "]", formatNumber(p[i]) + " mm is beyond 100 m (units must be mm)");
    out.p = Eigen::Vector3d(p[0], p[1], p[2]);
    const auto q = numbers(member(v, path, "q", "unit quaternion [w,x,y,z]"), path + ".q", 4);
    const Eigen::Quaterniond quat(q[0], q[1], q[2], q[3]);
    const double norm = quat.norm();
    if (norm == 0) fail(path + ".q", "zero quaternion");
    if (std::abs(norm - 1.0) > 1e-3)
      fail(path + ".q", "quaternion is not unit length (norm " + formatNumber(norm) + "; expected 1 ± 0.001)");
    out.q = quat.normalized();
    if (v.contains("v")) {
      out.v = number(v["v"], path + ".v");
      if (out.v <= 0)
        fail(path + ".v", formatNumber(out.v) + " must be > 0 (mm/s; leave \"v\" out for the weld's speed)");
    }
    return out;
  }

 private:
  std::string source_;
};

}  // namespace wb
