#include "reference/eltwise.h"

#include <Eigen/Core>
#include <cmath>

namespace odam::ref {

std::vector<double> eltwise(Elt op, const std::vector<float>& a, const std::vector<float>& b) {
  const auto n = static_cast<Eigen::Index>(a.size());
  Eigen::ArrayXd x = Eigen::Map<const Eigen::ArrayXf>(a.data(), n).cast<double>();
  Eigen::ArrayXd y = Eigen::ArrayXd::Zero(n);
  if (!b.empty()) {
    const auto nb = static_cast<Eigen::Index>(b.size());
    const Eigen::ArrayXd bb = Eigen::Map<const Eigen::ArrayXf>(b.data(), nb).cast<double>();
    for (Eigen::Index i = 0; i < n; i += nb) y.segment(i, nb) = bb;  // broadcast over rows
  }
  Eigen::ArrayXd r;
  switch (op) {
    case Elt::Add: r = x + y; break;
    case Elt::Mul: r = x * y; break;
    case Elt::Relu: r = x.max(0.0); break;
    case Elt::Sigmoid: r = 1.0 / (1.0 + (-x).exp()); break;
    case Elt::AddRelu: r = (x + y).max(0.0); break;
  }
  return {r.data(), r.data() + r.size()};
}

}  // namespace odam::ref
