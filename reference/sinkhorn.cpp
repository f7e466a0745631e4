#include "reference/sinkhorn.h"

#include <Eigen/Core>
#include <cmath>

namespace odam::ref {
namespace {

using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using RowMajorF = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// log(sum(exp(x))) of each row, shifted by the row's max.
Eigen::VectorXd logsumexp_rows(const RowMajor& x) {
  const Eigen::VectorXd top = x.rowwise().maxCoeff();
  return top.array() + (x.colwise() - top).array().exp().rowwise().sum().log();
}

}  // namespace

std::vector<double> log_sinkhorn(const std::vector<float>& scores, float bin_score, uint32_t batch, uint32_t m,
                                 uint32_t n, uint32_t iters) {
  const double norm = -std::log(double(m) + n);
  Eigen::VectorXd log_mu = Eigen::VectorXd::Constant(m + 1, norm);
  Eigen::VectorXd log_nu = Eigen::VectorXd::Constant(n + 1, norm);
  log_mu[m] = std::log(double(n)) + norm;
  log_nu[n] = std::log(double(m)) + norm;

  std::vector<double> out;
  out.reserve(size_t(batch) * (m + 1) * (n + 1));
  for (uint32_t b = 0; b < batch; ++b) {
    RowMajor z = RowMajor::Constant(m + 1, n + 1, bin_score);
    z.topLeftCorner(m, n) = Eigen::Map<const RowMajorF>(scores.data() + size_t(b) * m * n, m, n).cast<double>();
    Eigen::VectorXd u = Eigen::VectorXd::Zero(m + 1), v = Eigen::VectorXd::Zero(n + 1);
    for (uint32_t it = 0; it < iters; ++it) {
      u = log_mu - logsumexp_rows(z.rowwise() + v.transpose());
      v = log_nu - logsumexp_rows((z.colwise() + u).transpose());
    }
    const RowMajor result = ((z.colwise() + u).rowwise() + v.transpose()).array() - norm;
    out.insert(out.end(), result.data(), result.data() + result.size());
  }
  return out;
}

}  // namespace odam::ref
