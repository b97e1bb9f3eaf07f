#pragma once
// How results write a transform: a 4x4 row-major nested array (DESIGN §3: a_T_b maps b to a).
#include <Eigen/Core>
#include <nlohmann/json.hpp>

namespace wb {

inline nlohmann::json matrix4Json(const Eigen::Matrix4d& m) {
  nlohmann::json rows = nlohmann::json::array();
  for (int r = 0; r < 4; ++r) rows.push_back({m(r, 0), m(r, 1), m(r, 2), m(r, 3)});
  return rows;
}

}  // namespace wb
