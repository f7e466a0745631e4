#include "host/backend/json_matrix.h"

#include <cmath>
#include <string>

namespace odam::backend {

Eigen::MatrixXd json_matrix(const nlohmann::json& v, int rows, int cols, const io::JsonWhere& w) {
  const std::string shape = "a " + std::to_string(rows) + "x" + std::to_string(cols) + " array of numbers";
  if (!v.is_array() || v.size() != size_t(rows)) w.fail("expected " + shape);
  Eigen::MatrixXd m(rows, cols);
  for (int r = 0; r < rows; ++r) {
    const nlohmann::json& row = v[size_t(r)];
    if (!row.is_array() || row.size() != size_t(cols)) w.fail("expected " + shape);
    for (int c = 0; c < cols; ++c) {
      if (!row[size_t(c)].is_number()) w.fail("expected " + shape);
      m(r, c) = row[size_t(c)].get<double>();
      if (!std::isfinite(m(r, c))) w.fail("expected " + shape + ", all finite");
    }
  }
  return m;
}

nlohmann::json matrix_to_json(const Eigen::MatrixXd& m) {
  nlohmann::json rows = nlohmann::json::array();
  for (Eigen::Index r = 0; r < m.rows(); ++r) {
    nlohmann::json row = nlohmann::json::array();
    for (Eigen::Index c = 0; c < m.cols(); ++c) row.push_back(m(r, c));
    rows.push_back(row);
  }
  return rows;
}

}  // namespace odam::backend
