#include "host/core/sampling.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>
#include <stdexcept>

namespace odam {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kHalfPi = kPi / 2;

double signed_pow(double c, double e) { return SignedLog::of(c).pow(e); }

// The arc (x, y) of the xy section and the z profile of a super-quadric.
struct Curves {
  SuperellipseArc section;  // (a1, a2, e2), omega in [-pi, pi]
  SuperellipseArc profile;  // (mean section radius, a3, e1), eta in [-pi/2, pi/2]
  double section_length;
};

Curves curves(const Eigen::Vector3d& axes, const Eigen::Vector2d& epsilon) {
  if (!(axes.minCoeff() > 0) || !axes.allFinite())
    throw std::invalid_argument("super-quadric sampling: semi-axes must be positive and finite");
  if (!(epsilon.minCoeff() > 0) || !epsilon.allFinite())
    throw std::invalid_argument("super-quadric sampling: exponents must be positive and finite");
  SuperellipseArc section(axes[0], axes[1], epsilon[1], -kPi, kPi);
  const double length = section.length();
  // The profile is measured with the section's mean radius, so that distances along a meridian
  // and along a ring are on the same scale.
  SuperellipseArc profile(length / (2 * kPi), axes[2], epsilon[0], -kHalfPi, kHalfPi);
  return {std::move(section), std::move(profile), length};
}

}  // namespace

SuperellipseArc::SuperellipseArc(double a, double b, double e, double t0, double t1) {
  const double tolerance = 1e-3 * std::max(a, b);
  auto point = [&](double t) {
    return Eigen::Vector2d(a * signed_pow(std::cos(t), e), b * signed_pow(std::sin(t), e));
  };
  t_.push_back(t0);
  s_.push_back(0);
  // Split each of 16 starting pieces until its chords are short: near the axes, where |c|^e
  // with small e moves fast, the pieces become very short in t.
  auto refine = [&](auto&& self, double ta, const Eigen::Vector2d& pa, double tb, const Eigen::Vector2d& pb,
                    int depth) -> void {
    if ((pb - pa).norm() <= tolerance || depth >= 40) {
      t_.push_back(tb);
      s_.push_back(s_.back() + (pb - pa).norm());
      return;
    }
    const double tm = (ta + tb) / 2;
    const Eigen::Vector2d pm = point(tm);
    self(self, ta, pa, tm, pm, depth + 1);
    self(self, tm, pm, tb, pb, depth + 1);
  };
  constexpr int kPieces = 16;
  for (int k = 0; k < kPieces; ++k) {
    const double ta = t0 + (t1 - t0) * k / kPieces, tb = t0 + (t1 - t0) * (k + 1) / kPieces;
    refine(refine, ta, point(ta), tb, point(tb), 0);
  }
}

double SuperellipseArc::angle_at(double s) const {
  s = std::clamp(s, 0.0, length());
  const size_t hi = size_t(std::upper_bound(s_.begin(), s_.end(), s) - s_.begin());
  if (hi >= s_.size()) return t_.back();
  const size_t lo = hi - 1;
  const double w = s_[hi] > s_[lo] ? (s - s_[lo]) / (s_[hi] - s_[lo]) : 0;
  return t_[lo] + w * (t_[hi] - t_[lo]);
}

std::vector<SurfaceAngle> sample_surface(const Eigen::Vector3d& axes, const Eigen::Vector2d& epsilon, int count) {
  if (count < 4) throw std::invalid_argument("super-quadric sampling: expected at least 4 points");
  const Curves c = curves(axes, epsilon);
  const double profile = c.profile.length();

  // Rings at profile spacing D hold circumference / D points each (at least one, at the poles);
  // take the number of rings whose total first reaches `count`.
  std::vector<double> etas, ideal;
  for (int intervals = 2;; ++intervals) {
    const double spacing = profile / intervals;
    etas.clear();
    ideal.clear();
    double total = 0;
    for (int i = 0; i <= intervals; ++i) {
      const double eta = i == 0 ? -kHalfPi : i == intervals ? kHalfPi : c.profile.angle_at(i * spacing);
      etas.push_back(eta);
      ideal.push_back(std::max(1.0, std::abs(signed_pow(std::cos(eta), epsilon[0])) * c.section_length / spacing));
      total += ideal.back();
    }
    if (total >= count || intervals >= count) break;
  }

  // Exactly `count` points: proportional shares, at least one per ring, largest remainders first.
  const double sum = std::accumulate(ideal.begin(), ideal.end(), 0.0);
  std::vector<int> n(ideal.size());
  std::vector<double> remainder(ideal.size());
  int assigned = 0;
  for (size_t i = 0; i < ideal.size(); ++i) {
    const double share = count * ideal[i] / sum;
    n[i] = std::max(1, int(share));
    remainder[i] = share - n[i];
    assigned += n[i];
  }
  std::vector<size_t> order(ideal.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return remainder[a] > remainder[b]; });
  for (size_t k = 0; assigned < count; k = (k + 1) % order.size(), ++assigned) ++n[order[k]];
  for (size_t k = order.size(); assigned > count;) {  // only when the one-per-ring floor overshot
    k = (k == 0 ? order.size() : k) - 1;
    if (n[order[k]] > 1) {
      --n[order[k]];
      --assigned;
    }
  }

  std::vector<SurfaceAngle> angles;
  angles.reserve(size_t(count));
  for (size_t i = 0; i < etas.size(); ++i) {
    const double phase = (i % 2) ? 0.5 : 0.0;  // stagger neighbouring rings
    for (int k = 0; k < n[i]; ++k) {
      const double omega = n[i] == 1 ? 0.0 : c.section.angle_at((k + phase) / n[i] * c.section_length);
      angles.push_back(SurfaceAngle::of(etas[i], omega));
    }
  }
  return angles;
}

SurfaceGrid equal_distance_grid(const Eigen::Vector3d& axes, const Eigen::Vector2d& epsilon, int rings, int segments) {
  if (rings < 2 || segments < 3)
    throw std::invalid_argument("super-quadric grid: expected >= 2 rings and >= 3 segments");
  const Curves c = curves(axes, epsilon);
  SurfaceGrid g;
  for (int i = 0; i <= rings; ++i)
    g.etas.push_back(i == 0 ? -kHalfPi : i == rings ? kHalfPi : c.profile.angle_at(c.profile.length() * i / rings));
  for (int j = 0; j < segments; ++j) g.omegas.push_back(c.section.angle_at(c.section_length * j / segments));
  return g;
}

}  // namespace odam
