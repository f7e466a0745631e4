#include "host/core/box_iou.h"

#include <algorithm>

namespace odam {
namespace {

double overlap(double a_lo, double a_hi, double b_lo, double b_hi) {
  return std::max(0.0, std::min(a_hi, b_hi) - std::max(a_lo, b_lo));
}

double ratio(double inter, double uni) { return uni > 0 ? inter / uni : 0.0; }

}  // namespace

double iou_2d(const std::array<double, 4>& a, const std::array<double, 4>& b) {
  const double inter = overlap(a[0], a[2], b[0], b[2]) * overlap(a[1], a[3], b[1], b[3]);
  const double area_a = std::max(0.0, a[2] - a[0]) * std::max(0.0, a[3] - a[1]);
  const double area_b = std::max(0.0, b[2] - b[0]) * std::max(0.0, b[3] - b[1]);
  return ratio(inter, area_a + area_b - inter);
}

double iou_3d(const std::array<double, 3>& ca, const std::array<double, 3>& sa, const std::array<double, 3>& cb,
              const std::array<double, 3>& sb) {
  double inter = 1, vol_a = 1, vol_b = 1;
  for (int i = 0; i < 3; ++i) {
    const double ea = std::max(0.0, sa[i]) / 2, eb = std::max(0.0, sb[i]) / 2;
    inter *= overlap(ca[i] - ea, ca[i] + ea, cb[i] - eb, cb[i] + eb);
    vol_a *= 2 * ea, vol_b *= 2 * eb;
  }
  return ratio(inter, vol_a + vol_b - inter);
}

}  // namespace odam
