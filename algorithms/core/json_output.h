#pragma once
// How results write a transform: a 4x4 row-major nested array (DESIGN §3: a_T_b maps b to a); other
// matrices the same way. And how a result becomes text.
#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <string>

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

// `text` as valid UTF-8: valid sequences kept, every other byte written as the four characters \xHH. A
// file name is bytes on Linux, and JSON holds only Unicode (issue 20 §3: a name with byte 0xFF failed the
// JSON writer after the command's other outputs were written).
std::string validUtf8(const std::string& text);

// j.dump(indent), every string and key passed through validUtf8 first: never throws for its text.
std::string dumpJson(const nlohmann::json& j, int indent = 2);

}  // namespace wb
