#pragma once
// The scale prior terms as Ceres cost functors on the semi-axes (fit_options.h, PriorKind).
// Ceres minimises 0.5 |f|^2, so f = L d gives 0.5 d^T Sigma^-1 d for L^T L = Sigma^-1.
#include <Eigen/Core>
#include <cmath>

namespace odam::backend {

// The paper's MAP prior: the full dimensions 2a around the detector average mu0.
struct PaperPriorCost {
  Eigen::Matrix3d sqrt_information;
  Eigen::Vector3d mean_dims;
  template <typename T>
  bool operator()(const T* axes, T* residuals) const {
    const Eigen::Matrix<T, 3, 1> d(T(2.0) * axes[0] - mean_dims[0], T(2.0) * axes[1] - mean_dims[1],
                                   T(2.0) * axes[2] - mean_dims[2]);
    Eigen::Map<Eigen::Matrix<T, 3, 1>> out(residuals);
    out = sqrt_information.cast<T>() * d;
    return true;
  }
};

// The released prior: 20 (s0 - s)^T Sigma^-1 (s0 - s) on the scale parameters s = sqrt(a).
struct ReleasedPriorCost {
  static constexpr double kWeight = 20;
  Eigen::Matrix3d sqrt_information;
  Eigen::Vector3d initial_scales;  // s0 = sqrt(mu0 / 2)
  template <typename T>
  bool operator()(const T* axes, T* residuals) const {
    using std::sqrt;
    const Eigen::Matrix<T, 3, 1> d(initial_scales[0] - sqrt(axes[0]), initial_scales[1] - sqrt(axes[1]),
                                   initial_scales[2] - sqrt(axes[2]));
    Eigen::Map<Eigen::Matrix<T, 3, 1>> out(residuals);
    out = (std::sqrt(2 * kWeight) * sqrt_information).cast<T>() * d;
    return true;
  }
};

// The detections anchor (FitOptions::anchor): each full dimension 2a log-normal around the
// detector average mu0, with sigma `size_rel` (0.05: 5 %).
struct SizeAnchorCost {
  Eigen::Vector3d mean_dims;
  double size_rel;
  template <typename T>
  bool operator()(const T* axes, T* residuals) const {
    using std::log;
    for (int i = 0; i < 3; ++i) residuals[i] = log(T(2.0) * axes[i] / mean_dims[i]) / size_rel;
    return true;
  }
};

// The floor (FitOptions::floor): the lowest point of an upright shape, its centre's height less
// its vertical semi-axis, at the floor's height, with sigma `sigma` metres.
struct FloorCost {
  double floor, sigma;
  template <typename T>
  bool operator()(const T* center, const T* axes, T* residual) const {
    residual[0] = (center[2] - axes[2] - floor) / sigma;
    return true;
  }
};

}  // namespace odam::backend
