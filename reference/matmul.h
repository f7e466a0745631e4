#pragma once
// CPU references, in double precision, for gemm and conv2d. Dense row-major storage.
#include <cstdint>
#include <vector>

namespace odam::ref {

struct GemmProblem {
  uint32_t batch = 1, M = 0, N = 0, K = 0;
  bool trans_a = false, trans_b = true;
  bool shared_b = false;  // one B for every batch
  float alpha = 1.0f;
  bool relu = false;
};

// C[b] = relu?(alpha * op(A[b]) op(B[b]) + bias[n] + residual[b][m][n]); bias/residual may be empty.
std::vector<double> gemm(const GemmProblem& p, const std::vector<float>& a, const std::vector<float>& b,
                         const std::vector<float>& bias, const std::vector<float>& residual);

struct ConvProblem {
  uint32_t batch = 1, height = 0, width = 0, cin = 0, cout = 0, kh = 1, kw = 1, stride = 1, pad = 0;
  bool relu = false;
  uint32_t dilation = 1;  // last, so the positional initialisers above it keep their meaning
  // Tap (ky, kx) of output (y, x) reads input (y * stride + ky * dilation - pad, ...).
  uint32_t out_height() const { return (height + 2 * pad - dilation * (kh - 1) - 1) / stride + 1; }
  uint32_t out_width() const { return (width + 2 * pad - dilation * (kw - 1) - 1) / stride + 1; }
};

// NHWC input, [cout][kh][kw][cin] weight, NHWC output; direct summation over the window.
std::vector<double> conv2d_nhwc(const ConvProblem& p, const std::vector<float>& input, const std::vector<float>& weight,
                                const std::vector<float>& bias, const std::vector<float>& residual);

// PyTorch layout: NCHW input, OIHW weight, then inference batch norm per output channel:
// y = (conv(x) + b - mean) / sqrt(var + eps) * gamma + beta. Output NCHW.
std::vector<double> conv2d_batchnorm_nchw(const ConvProblem& p, const std::vector<float>& input,
                                          const std::vector<float>& oihw, const std::vector<float>& gamma,
                                          const std::vector<float>& beta, const std::vector<float>& mean,
                                          const std::vector<float>& var, float eps);

}  // namespace odam::ref
