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

// Reads the file; rt::Error naming the file and the key on anything malformed.
ScalePrior read_scale_prior(const std::filesystem::path& path);

// assets/scale_prior.json of the source tree odam was built from, read in place (as the CLI's
// benchmarks find tools/python/), unless $ODAM_SCALE_PRIOR names another file.
std::filesystem::path default_scale_prior_path();

}  // namespace odam::backend
