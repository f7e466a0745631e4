#pragma once
// The loss on one box side, as a residual f(r) whose 0.5 f^2 is the loss of the pixel error r.
// All the view residuals of an object then sit in one Ceres residual block (box_cost.h), and
// each side still gets its own loss, which a Ceres LossFunction (one per block) could not give.
#include <cmath>
#include <type_traits>

#include "host/backend/fit_options.h"

namespace odam::backend {

// The value of a double or of a Ceres Jet, for decisions that do not take derivatives.
template <typename T>
double scalar(const T& x) {
  if constexpr (std::is_same_v<T, double>)
    return x;
  else
    return x.a;
}

struct SideLoss {
  LossKind kind = LossKind::Gaussian;
  double sigma = 1;         // px
  double l1_weight = 1;     // per side: 1 / (number of views), as the released mean over frames
  double cauchy_scale = 3;  // sigmas
  // The loss of a side that falls short, lying inside the object's projection, is this times
  // the loss of one that overshoots. A short side may be occlusion or the image border cutting
  // the box; an overshooting one cannot be (docs/backend.md, "Short sides").
  double short_weight = 1;

  static constexpr double kL1Smoothing = 0.5;  // px: |r| becomes quadratic below this

  // The residual of box side s (0: x1, 1: y1, 2: x2, 3: y2) from r = projected - detected pixel:
  // the detection falls short when it starts after (x1, y1) or ends before (x2, y2) the projection.
  template <typename T>
  T side_residual(const T& r, int s) const {
    const bool short_side = s < 2 ? scalar(r) < 0 : scalar(r) > 0;
    return short_side && short_weight != 1 ? residual(r) * std::sqrt(short_weight) : residual(r);
  }

  template <typename T>
  T residual(const T& r) const {
    using std::log1p;
    using std::sqrt;
    switch (kind) {
      case LossKind::Gaussian: return r / sigma;
      case LossKind::L1: {
        // 0.5 f^2 = w (sqrt(r^2 + d^2) - d), written without dividing by r.
        const T root = sqrt(r * r + kL1Smoothing * kL1Smoothing);
        return r * sqrt(2 * l1_weight / (root + kL1Smoothing));
      }
      case LossKind::Robust: {
        // 0.5 f^2 = (c^2 / 2) log(1 + u), u = (r / (c sigma))^2: f = (r / sigma) sqrt(log1p(u) / u).
        const double c = cauchy_scale * sigma;
        const T u = r * r / (c * c);
        const T ratio = scalar(u) < 1e-8 ? T(1.0) - u / 2.0 : T(log1p(u) / u);
        return r / sigma * sqrt(ratio);
      }
    }
    return r;
  }
};

}  // namespace odam::backend
