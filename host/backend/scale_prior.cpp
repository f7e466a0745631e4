#include "host/backend/scale_prior.h"

#include <Eigen/Cholesky>
#include <stdexcept>

#include "host/backend/json_matrix.h"
#include "host/io/json_fields.h"

namespace odam::backend {

void ScalePrior::set(uint32_t class_id, const Eigen::Matrix3d& inverse_covariance) {
  if (!inverse_covariance.allFinite() || !inverse_covariance.isApprox(inverse_covariance.transpose(), 1e-9))
    throw std::invalid_argument("scale prior: the inverse covariance must be finite and symmetric");
  const Eigen::LLT<Eigen::Matrix3d> llt(inverse_covariance);
  if (llt.info() != Eigen::Success)
    throw std::invalid_argument("scale prior: the inverse covariance must be positive definite");
  ClassPrior p;
  p.inverse_covariance = inverse_covariance;
  p.sqrt_information = llt.matrixU();
  classes_[class_id] = p;
}

const ClassPrior* ScalePrior::find(uint32_t class_id) const {
  const auto it = classes_.find(class_id);
  return it == classes_.end() ? nullptr : &it->second;
}

ScalePrior read_scale_prior(const std::filesystem::path& path) {
  const nlohmann::json root = io::parse_json_file(path);
  const io::JsonWhere top{path.string(), ""};
  if (io::json_text(io::json_member(root, "format", top), top / "format") != "odam-scale-prior/1")
    (top / "format").fail("expected \"odam-scale-prior/1\"");
  const nlohmann::json& classes = io::json_member(root, "classes", top);
  if (!classes.is_object() || classes.empty()) (top / "classes").fail("expected an object with one entry per class");
  ScalePrior prior;
  for (const auto& [name, entry] : classes.items()) {
    const io::JsonWhere w = top / "classes" / name;
    const int64_t id = io::json_integer(io::json_member(entry, "class_id", w), w / "class_id");
    if (id < 0) (w / "class_id").fail("expected a class id >= 0");
    const Eigen::Matrix3d inv =
        json_matrix(io::json_member(entry, "inverse_covariance", w), 3, 3, w / "inverse_covariance");
    try {
      prior.set(uint32_t(id), inv);
    } catch (const std::invalid_argument&) {
      (w / "inverse_covariance").fail("expected a symmetric positive definite 3x3 matrix");
    }
  }
  return prior;
}

}  // namespace odam::backend
