#pragma once
// 2D convolution on NHWC tensors as an implicit gemm (no im2col buffer), with batch norm
// folded into weights and bias at load time, and bias, residual add and relu fused.
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "runtime/ops/matmul.h"

namespace odam::rt::ops {

struct Conv2dShape {
  uint32_t batch = 1, height = 0, width = 0, in_channels = 0, out_channels = 0;
  uint32_t kernel_h = 1, kernel_w = 1, stride = 1, pad = 0;
  uint32_t dilation = 1;  // input pixels between adjacent taps (DETR's DC5 backbone uses 2)
  uint32_t span_h() const { return dilation * (kernel_h - 1) + 1; }
  uint32_t span_w() const { return dilation * (kernel_w - 1) + 1; }
  uint32_t out_height() const { return (height + 2 * pad - span_h()) / stride + 1; }
  uint32_t out_width() const { return (width + 2 * pad - span_w()) / stride + 1; }
};

// input [batch, height, width, in_channels]; weight [out_channels, kernel_h, kernel_w, in_channels]
// (BLayout::NK), or that matrix packed with pack_b4 (BLayout::Packed4, fastest on the cpu tier);
// out [batch, out_height, out_width, out_channels]; epi.bias [out_channels].
void conv2d(Stream& s, const Tensor& input, const Tensor& weight, Tensor& out, const Conv2dShape& shape,
            const Epilogue& epi = {}, const std::string& name = "conv2d", BLayout weight_layout = BLayout::NK);

// A convolution with its batch norm folded in, laid out for conv2d.
struct FoldedConv {
  std::vector<float> weight;  // [out_c][kh][kw][in_c_padded]
  std::vector<float> bias;    // [out_c]
  uint32_t in_channels = 0;   // after padding
};

struct BatchNorm {
  std::span<const float> gamma, beta, mean, var;
  float eps = 1e-5f;
};

// From PyTorch's OIHW weight (and optional conv bias) and an inference batch norm:
//   w' = w * gamma / sqrt(var + eps),  b' = beta + (b - mean) * gamma / sqrt(var + eps).
// Input channels are zero-padded up to a multiple of pad_in_channels_to (e.g. 4 for RGB), which
// lets the cpu tier read whole vec4s. Throws Error on inconsistent sizes.
FoldedConv fold_batchnorm(std::span<const float> oihw, uint32_t out_c, uint32_t in_c, uint32_t kh, uint32_t kw,
                          const BatchNorm* bn, std::span<const float> conv_bias = {}, uint32_t pad_in_channels_to = 1);

}  // namespace odam::rt::ops
