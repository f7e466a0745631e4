#include "reference/matmul.h"

#include <Eigen/Core>
#include <cmath>

namespace odam::ref {

namespace {
using MatD = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
MatD load(const std::vector<float>& v, size_t offset, uint32_t rows, uint32_t cols) {
  MatD m(rows, cols);
  for (uint32_t r = 0; r < rows; ++r)
    for (uint32_t c = 0; c < cols; ++c) m(r, c) = v[offset + size_t(r) * cols + c];
  return m;
}
}  // namespace

std::vector<double> gemm(const GemmProblem& p, const std::vector<float>& a, const std::vector<float>& b,
                         const std::vector<float>& bias, const std::vector<float>& residual) {
  std::vector<double> out(size_t(p.batch) * p.M * p.N);
  for (uint32_t z = 0; z < p.batch; ++z) {
    const MatD A = p.trans_a ? MatD(load(a, size_t(z) * p.M * p.K, p.K, p.M).transpose())
                             : load(a, size_t(z) * p.M * p.K, p.M, p.K);
    const size_t boff = p.shared_b ? 0 : size_t(z) * p.N * p.K;
    const MatD B = p.trans_b ? MatD(load(b, boff, p.N, p.K).transpose()) : load(b, boff, p.K, p.N);
    MatD C = p.alpha * (A * B);
    for (uint32_t m = 0; m < p.M; ++m)
      for (uint32_t n = 0; n < p.N; ++n) {
        const size_t i = (size_t(z) * p.M + m) * p.N + n;
        double v = C(m, n);
        if (!bias.empty()) v += bias[n];
        if (!residual.empty()) v += residual[i];
        out[i] = p.relu ? std::max(v, 0.0) : v;
      }
  }
  return out;
}

std::vector<double> conv2d_nhwc(const ConvProblem& p, const std::vector<float>& input, const std::vector<float>& weight,
                                const std::vector<float>& bias, const std::vector<float>& residual) {
  const uint32_t oh = p.out_height(), ow = p.out_width();
  std::vector<double> out(size_t(p.batch) * oh * ow * p.cout);
  for (uint32_t n = 0; n < p.batch; ++n)
    for (uint32_t y = 0; y < oh; ++y)
      for (uint32_t x = 0; x < ow; ++x)
        for (uint32_t o = 0; o < p.cout; ++o) {
          double acc = bias.empty() ? 0.0 : bias[o];
          for (uint32_t ky = 0; ky < p.kh; ++ky)
            for (uint32_t kx = 0; kx < p.kw; ++kx) {
              const int iy = int(y * p.stride + ky * p.dilation) - int(p.pad);
              const int ix = int(x * p.stride + kx * p.dilation) - int(p.pad);
              if (iy < 0 || ix < 0 || iy >= int(p.height) || ix >= int(p.width)) continue;
              for (uint32_t c = 0; c < p.cin; ++c)
                acc += double(input[((size_t(n) * p.height + iy) * p.width + ix) * p.cin + c]) *
                       weight[((size_t(o) * p.kh + ky) * p.kw + kx) * p.cin + c];
            }
          const size_t i = ((size_t(n) * oh + y) * ow + x) * p.cout + o;
          if (!residual.empty()) acc += residual[i];
          out[i] = p.relu ? std::max(acc, 0.0) : acc;
        }
  return out;
}

std::vector<double> conv2d_batchnorm_nchw(const ConvProblem& p, const std::vector<float>& input,
                                          const std::vector<float>& oihw, const std::vector<float>& gamma,
                                          const std::vector<float>& beta, const std::vector<float>& mean,
                                          const std::vector<float>& var, float eps) {
  const uint32_t oh = p.out_height(), ow = p.out_width();
  std::vector<double> out(size_t(p.batch) * p.cout * oh * ow);
  for (uint32_t n = 0; n < p.batch; ++n)
    for (uint32_t o = 0; o < p.cout; ++o)
      for (uint32_t y = 0; y < oh; ++y)
        for (uint32_t x = 0; x < ow; ++x) {
          double acc = 0;
          for (uint32_t c = 0; c < p.cin; ++c)
            for (uint32_t ky = 0; ky < p.kh; ++ky)
              for (uint32_t kx = 0; kx < p.kw; ++kx) {
                const int iy = int(y * p.stride + ky * p.dilation) - int(p.pad);
                const int ix = int(x * p.stride + kx * p.dilation) - int(p.pad);
                if (iy < 0 || ix < 0 || iy >= int(p.height) || ix >= int(p.width)) continue;
                acc += double(input[((size_t(n) * p.cin + c) * p.height + iy) * p.width + ix]) *
                       oihw[((size_t(o) * p.cin + c) * p.kh + ky) * p.kw + kx];
              }
          const double v = (acc - mean[o]) / std::sqrt(double(var[o]) + eps) * gamma[o] + beta[o];
          out[((size_t(n) * p.cout + o) * oh + y) * ow + x] = p.relu ? std::max(v, 0.0) : v;
        }
  return out;
}

}  // namespace odam::ref
