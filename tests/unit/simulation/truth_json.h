#pragma once
// Reading the simulator's truth JSON in the simulation tests: a 3-vector and a
// 4x4 row-major transform (DESIGN §3), shared by test_simulation and test_frames.
#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

namespace wb::test {

inline Eigen::Vector3d vec(const nlohmann::json& j) {
  return Eigen::Vector3d(j[0].get<double>(), j[1].get<double>(), j[2].get<double>());
}

inline Eigen::Isometry3d pose(const nlohmann::json& m) {
  Eigen::Matrix4d a;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) a(r, c) = m[r][c].get<double>();
  Eigen::Isometry3d t;
  t.matrix() = a;
  return t;
}

}  // namespace wb::test
