#include "reference/norm.h"

#include <Eigen/Core>

namespace odam::ref {

namespace {
using RowMajor = Eigen::Array<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using RowMajorF = Eigen::Array<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

RowMajor matrix(const std::vector<float>& v, int rows, int cols) {
  return Eigen::Map<const RowMajorF>(v.data(), rows, cols).cast<double>();
}
std::vector<double> values(const RowMajor& m) { return {m.data(), m.data() + m.size()}; }
}  // namespace

std::vector<double> softmax_rows(const std::vector<float>& x, int rows, int cols) {
  RowMajor m = matrix(x, rows, cols);
  m = (m.colwise() - m.rowwise().maxCoeff()).exp();
  m.colwise() /= m.rowwise().sum();
  return values(m);
}

std::vector<double> layernorm(const std::vector<float>& x, const std::vector<float>& residual,
                              const std::vector<float>& gamma, const std::vector<float>& beta, int rows, int cols,
                              double eps) {
  RowMajor y = matrix(x, rows, cols);
  if (!residual.empty()) y += matrix(residual, rows, cols);
  y.colwise() -= y.rowwise().mean();
  const Eigen::ArrayXd rstd = (y.square().rowwise().mean() + eps).rsqrt();
  y.colwise() *= rstd;
  y.rowwise() *= matrix(gamma, 1, cols).row(0);
  y.rowwise() += matrix(beta, 1, cols).row(0);
  return values(y);
}

}  // namespace odam::ref
