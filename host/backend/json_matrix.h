#pragma once
// A matrix of finite numbers from and to JSON, for the back-end's readers (K, T_wc, inverse covariances):
// nested arrays [[...], ...], errors naming the file and key as host/io/json_fields.h does.
#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "host/io/json_fields.h"

namespace odam::backend {

// rows x cols; "expected a 3x3 array of numbers" (or "..., all finite") otherwise.
Eigen::MatrixXd json_matrix(const nlohmann::json& v, int rows, int cols, const io::JsonWhere& w);
// The other way: nested arrays, one per row.
nlohmann::json matrix_to_json(const Eigen::MatrixXd& m);

}  // namespace odam::backend
