#pragma once
// The 2D box term of an object as one Ceres cost functor with automatic derivatives: for every
// view, the fixed surface samples are moved to the camera (K T_cw T_wo), those at depth <= 0.5 m
// are dropped, and the min/max of their pixels are compared with the detected box's kept sides.
//
// The min and max are taken in double first and only the extreme points are then evaluated with
// Jets: the derivative of a min is the derivative of the point that attains it, so this gives the
// derivatives of the whole expression at a few points per view instead of a thousand.
#include <ceres/rotation.h>

#include <Eigen/Core>
#include <array>
#include <limits>
#include <vector>

#include "host/backend/side_loss.h"
#include "host/core/superquadric.h"

namespace odam::backend {

// One view as the cost needs it: world-to-camera, the detected box, which sides are kept.
struct ViewGeometry {
  Eigen::Matrix3d r_cw = Eigen::Matrix3d::Identity();
  Eigen::Vector3d t_cw = Eigen::Vector3d::Zero();
  std::array<double, 4> box{};  // x1, y1, x2, y2 px
  std::array<bool, 4> kept{};   // false: truncated at the border (or a degenerate box)
};

// The object's rotation from its parameter block: yaw about world z (1 value) or an
// angle-axis vector (3 values).
template <int kRotationSize, typename T>
Eigen::Matrix<T, 3, 3> rotation_matrix(const T* r) {
  static_assert(kRotationSize == 1 || kRotationSize == 3);
  Eigen::Matrix<T, 3, 3> m;
  if constexpr (kRotationSize == 1) {
    using std::cos;
    using std::sin;
    const T c = cos(r[0]), s = sin(r[0]);
    m << c, -s, T(0), s, c, T(0), T(0), T(0), T(1);
  } else {
    ceres::AngleAxisToRotationMatrix(r, m.data());  // column major, as Eigen stores it
  }
  return m;
}

// The pixel coordinate a box side s measures (0, 2: u; 1, 3: v) of camera point q, for an
// upper-triangular k.
template <typename T>
T side_pixel(const Eigen::Matrix3d& k, const Eigen::Matrix<T, 3, 1>& q, int s) {
  return s % 2 == 0 ? (k(0, 0) * q.x() + k(0, 1) * q.y()) / q.z() + k(0, 2) : k(1, 1) * q.y() / q.z() + k(1, 2);
}

template <int kRotationSize>
class BoxSidesCost {
 public:
  // k: upper-triangular intrinsics (k(2, 2) == 1).
  BoxSidesCost(std::vector<SurfaceAngle> angles, std::vector<ViewGeometry> views, const Eigen::Matrix3d& k,
               SideLoss loss, double min_depth)
      : angles_(std::move(angles)), views_(std::move(views)), k_(k), loss_(loss), min_depth_(min_depth) {}

  int num_residuals() const { return int(4 * views_.size()); }

  // Parameter blocks: center (3), rotation (kRotationSize), semi-axes (3), exponents (2).
  template <typename T>
  bool operator()(const T* center, const T* rotation, const T* axes, const T* epsilon, T* residuals) const {
    using Vec3 = Eigen::Matrix<T, 3, 1>;
    double c_d[3], r_d[kRotationSize], a_d[3], e_d[2];
    for (int i = 0; i < 3; ++i) c_d[i] = scalar(center[i]), a_d[i] = scalar(axes[i]);
    for (int i = 0; i < kRotationSize; ++i) r_d[i] = scalar(rotation[i]);
    for (int i = 0; i < 2; ++i) e_d[i] = scalar(epsilon[i]);
    const size_t n = angles_.size();
    Eigen::Matrix<double, 3, Eigen::Dynamic> p_o(3, Eigen::Index(n));
    for (size_t i = 0; i < n; ++i) p_o.col(Eigen::Index(i)) = surface_point<double>(angles_[i], a_d, e_d);
    const Eigen::Matrix3d r_wo_d = rotation_matrix<kRotationSize>(r_d);
    const Eigen::Vector3d c_vec(c_d[0], c_d[1], c_d[2]);

    const Eigen::Matrix<T, 3, 3> r_wo = rotation_matrix<kRotationSize>(rotation);
    const Vec3 t_wo(center[0], center[1], center[2]);
    std::vector<int> slot(n, -1);  // surface points evaluated with T, on demand
    std::vector<Vec3> jets;
    auto point = [&](int i) -> const Vec3& {
      if (slot[size_t(i)] < 0) {
        slot[size_t(i)] = int(jets.size());
        jets.push_back(surface_point<T>(angles_[size_t(i)], axes, epsilon));
      }
      return jets[size_t(slot[size_t(i)])];
    };

    Eigen::Matrix<double, 3, Eigen::Dynamic> p_c;
    for (size_t v = 0; v < views_.size(); ++v) {
      const ViewGeometry& view = views_[v];
      T* out = residuals + 4 * v;
      for (int s = 0; s < 4; ++s) out[s] = T(0);
      if (!(view.kept[0] || view.kept[1] || view.kept[2] || view.kept[3])) continue;
      p_c = (view.r_cw * r_wo_d) * p_o;
      p_c.colwise() += view.r_cw * c_vec + view.t_cw;
      const std::array<int, 4> extreme = extremes(p_c);
      if (extreme[0] < 0) continue;  // nothing in front of the camera
      const Eigen::Matrix<T, 3, 3> r_co = view.r_cw.cast<T>() * r_wo;
      const Vec3 t_co = view.r_cw.cast<T>() * t_wo + view.t_cw.cast<T>();
      for (int s = 0; s < 4; ++s) {
        if (!view.kept[size_t(s)]) continue;
        const Vec3 q = r_co * point(extreme[size_t(s)]) + t_co;
        out[s] = loss_.side_residual(side_pixel(k_, q, s) - view.box[size_t(s)], s);
      }
    }
    return true;
  }

 private:
  // Indices of the points giving min u, min v, max u, max v among those in front of the camera;
  // all -1 when there are none.
  std::array<int, 4> extremes(const Eigen::Matrix<double, 3, Eigen::Dynamic>& p_c) const {
    constexpr double inf = std::numeric_limits<double>::infinity();
    const Eigen::ArrayXd z = p_c.row(2).transpose().array();
    const Eigen::ArrayXd u =
        (k_(0, 0) * p_c.row(0).transpose().array() + k_(0, 1) * p_c.row(1).transpose().array()) / z;
    const Eigen::ArrayXd v = k_(1, 1) * p_c.row(1).transpose().array() / z;
    const auto front = z > min_depth_;
    std::array<int, 4> idx{-1, -1, -1, -1};
    Eigen::Index i = 0;
    if (front.select(u, inf).minCoeff(&i) == inf) return idx;
    idx[0] = int(i);
    front.select(v, inf).minCoeff(&i);
    idx[1] = int(i);
    front.select(u, -inf).maxCoeff(&i);
    idx[2] = int(i);
    front.select(v, -inf).maxCoeff(&i);
    idx[3] = int(i);
    return idx;
  }

  std::vector<SurfaceAngle> angles_;
  std::vector<ViewGeometry> views_;
  Eigen::Matrix3d k_;
  SideLoss loss_;
  double min_depth_;
};

}  // namespace odam::backend
