#pragma once
// The 2D box term of an exact cuboid (`--representation cuboid`): in every view the image bounds
// of the box are those of its 8 corners in front of the camera and of the points where its 12
// edges cross the near plane (z = min_depth), the hull of the clipped solid's projection
// (host/core/box_corners.h, as the amodal boxes of the oracle). As in
// BoxSidesCost, the extreme points are found in double and only they are evaluated with Jets.
// The exponents block is unused: a cuboid has none.
#include <Eigen/Core>
#include <array>
#include <limits>
#include <vector>

#include "host/backend/box_cost.h"
#include "host/backend/side_loss.h"
#include "host/core/box_corners.h"

namespace odam::backend {

template <int kRotationSize>
class CuboidSidesCost {
 public:
  CuboidSidesCost(std::vector<ViewGeometry> views, const Eigen::Matrix3d& k, SideLoss loss, double min_depth)
      : views_(std::move(views)), k_(k), loss_(loss), min_depth_(min_depth) {}

  int num_residuals() const { return int(4 * views_.size()); }

  // Parameter blocks: center (3), rotation (kRotationSize), semi-axes (3), exponents (2, unused).
  template <typename T>
  bool operator()(const T* center, const T* rotation, const T* axes, const T* /*epsilon*/, T* residuals) const {
    using Vec3 = Eigen::Matrix<T, 3, 1>;
    const Eigen::Matrix<T, 3, 3> r_wo = rotation_matrix<kRotationSize>(rotation);
    const Vec3 t_wo(center[0], center[1], center[2]);
    for (size_t v = 0; v < views_.size(); ++v) {
      const ViewGeometry& view = views_[v];
      T* out = residuals + 4 * v;
      for (int s = 0; s < 4; ++s) out[s] = T(0);
      if (!(view.kept[0] || view.kept[1] || view.kept[2] || view.kept[3])) continue;
      const Eigen::Matrix<T, 3, 3> r_co = view.r_cw.cast<T>() * r_wo;
      const Vec3 t_co = view.r_cw.cast<T>() * t_wo + view.t_cw.cast<T>();
      std::array<Vec3, 8> corner;
      std::array<Eigen::Vector3d, 8> corner_d;
      for (size_t i = 0; i < 8; ++i) {
        // Corner i as box_corners numbers it: bit a picks + or - semi-axis a.
        const Vec3 s((i & 1 ? axes[0] : -axes[0]), (i & 2 ? axes[1] : -axes[1]), (i & 4 ? axes[2] : -axes[2]));
        corner[i] = r_co * s + t_co;
        for (int c = 0; c < 3; ++c) corner_d[i][c] = scalar(corner[i][c]);
      }
      constexpr double inf = std::numeric_limits<double>::infinity();
      std::array<double, 4> best{inf, inf, -inf, -inf};
      std::array<ClippedPoint, 4> pick{};
      bool any = false;
      for_each_clipped_point(corner_d, min_depth_, [&](const Eigen::Vector3d& q, ClippedPoint c) {
        const double u = (k_(0, 0) * q.x() + k_(0, 1) * q.y()) / q.z(), w = k_(1, 1) * q.y() / q.z();
        const double value[4] = {u, w, u, w};
        for (int s = 0; s < 4; ++s)
          if (s < 2 ? value[s] < best[size_t(s)] : value[s] > best[size_t(s)])
            best[size_t(s)] = value[s], pick[size_t(s)] = c;
        any = true;
      });
      if (!any) continue;  // the box is wholly behind the near plane
      for (int s = 0; s < 4; ++s)
        if (view.kept[size_t(s)])
          out[s] = loss_.side_residual(
              side_pixel(k_, clipped_point(corner, pick[size_t(s)], min_depth_), s) - view.box[size_t(s)], s);
    }
    return true;
  }

 private:
  std::vector<ViewGeometry> views_;
  Eigen::Matrix3d k_;
  SideLoss loss_;
  double min_depth_;
};

}  // namespace odam::backend
