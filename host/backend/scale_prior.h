#pragma once
// The per-class scale prior (assets/scale_prior.json, format "odam-scale-prior/1"): the inverse
// covariance of an object's full box dimensions (depth, width, height; metres) for each class.
#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <map>

namespace odam::backend {

struct ClassPrior {
  Eigen::Matrix3d inverse_covariance = Eigen::Matrix3d::Identity();
  Eigen::Matrix3d sqrt_information = Eigen::Matrix3d::Identity();  // upper triangular L, L^T L = inverse_covariance
};

class ScalePrior {
 public:
  void set(uint32_t class_id, const Eigen::Matrix3d& inverse_covariance);  // must be symmetric positive definite
  // nullptr for a class the table does not cover (such objects are fitted without a prior).
  const ClassPrior* find(uint32_t class_id) const;
  size_t size() const { return classes_.size(); }

 private:
  std::map<uint32_t, ClassPrior> classes_;
};

// Reads the file (the bundled one is io::asset_path("scale_prior.json")); Error naming the
// file and the key on anything malformed.
ScalePrior read_scale_prior(const std::filesystem::path& path);

}  // namespace odam::backend
