#pragma once
// How results write a transform: a 4x4 row-major nested array (DESIGN §3: a_T_b maps b to a); other
// matrices the same way.
#include <Eigen/Core>
#include <nlohmann/json.hpp>

namespace wb {

// Any matrix as nested rows (a 3x3 rotation, a 3x4 projection).
inline nlohmann::json matrixJson(const Eigen::MatrixXd& m) {
  nlohmann::json rows = nlohmann::json::array();
  for (Eigen::Index r = 0; r < m.rows(); ++r) {
    nlohmann::json row = nlohmann::json::array();
    for (Eigen::Index c = 0; c < m.cols(); ++c) row.push_back(m(r, c));
    rows.push_back(std::move(row));
  }
  return rows;
}

inline nlohmann::json matrix4Json(const Eigen::Matrix4d& m) { return matrixJson(m); }

}  // namespace wb
