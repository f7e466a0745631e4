#include "runtime/ops/conv2d.h"

#include <cmath>

#include "runtime/error.h"
#include "runtime/ops/op_support.h"

namespace odam::rt::ops {

void conv2d(Stream& s, const Tensor& input, const Tensor& weight, Tensor& out, const Conv2dShape& c,
            const Epilogue& epi, const std::string& name, BLayout weight_layout) {
  if (c.batch == 0 || c.out_channels == 0) return;
  if (c.in_channels == 0 || c.kernel_h == 0 || c.kernel_w == 0 || c.stride == 0 || c.dilation == 0)
    throw Error(name + ": in_channels, kernel, stride and dilation must be at least 1");
  if (c.height + 2 * c.pad < c.span_h() || c.width + 2 * c.pad < c.span_w())
    throw Error(name + ": the kernel is larger than the padded input");
  const uint32_t oh = c.out_height(), ow = c.out_width();
  const uint32_t K = c.kernel_h * c.kernel_w * c.in_channels;
  expect_numel("conv2d", input, int64_t(c.batch) * c.height * c.width * c.in_channels);
  if (weight_layout == BLayout::KN) throw Error(name + ": conv weights are NK or Packed4, not KN");
  const bool packed = weight_layout == BLayout::Packed4;
  expect_numel("conv2d", weight, int64_t(packed ? (c.out_channels + 3) / 4 * 4 : c.out_channels) * K);
  expect_numel("conv2d", out, int64_t(c.batch) * oh * ow * c.out_channels);
  if (epi.residual) expect_numel("conv2d", *epi.residual, out.numel());

  detail::MatmulCall call;
  call.conv = true;
  call.b_layout = weight_layout;
  call.p = {c.batch * oh * ow,
            c.out_channels,
            K,
            0,
            packed ? 4 : K,
            c.out_channels,
            0,
            0,
            0,
            c.height,
            c.width,
            c.in_channels,
            oh,
            ow,
            c.kernel_h,
            c.kernel_w,
            c.stride,
            c.pad,
            packed ? 4 * K : 4,
            c.dilation};
  call.vec_a = c.in_channels % 4 == 0;
  call.vec_b = packed || K % 4 == 0;
  detail::dispatch_matmul(s, call, input, weight, out, epi, name);
}

FoldedConv fold_batchnorm(std::span<const float> oihw, uint32_t out_c, uint32_t in_c, uint32_t kh, uint32_t kw,
                          const BatchNorm* bn, std::span<const float> conv_bias, uint32_t pad_to) {
  if (oihw.size() != size_t(out_c) * in_c * kh * kw)
    throw Error("fold_batchnorm: weight has " + std::to_string(oihw.size()) + " values, expected " +
                std::to_string(size_t(out_c) * in_c * kh * kw));
  if (!conv_bias.empty() && conv_bias.size() != out_c) throw Error("fold_batchnorm: conv bias size differs from out_c");
  if (bn &&
      (bn->gamma.size() != out_c || bn->beta.size() != out_c || bn->mean.size() != out_c || bn->var.size() != out_c))
    throw Error("fold_batchnorm: batch-norm parameters must have out_c = " + std::to_string(out_c) + " values");
  pad_to = std::max(pad_to, 1u);
  FoldedConv f;
  f.in_channels = (in_c + pad_to - 1) / pad_to * pad_to;
  f.weight.assign(size_t(out_c) * kh * kw * f.in_channels, 0.0f);
  f.bias.assign(out_c, 0.0f);
  for (uint32_t o = 0; o < out_c; ++o) {
    const double scale = bn ? bn->gamma[o] / std::sqrt(double(bn->var[o]) + bn->eps) : 1.0;
    const double b = conv_bias.empty() ? 0.0 : conv_bias[o];
    f.bias[o] = static_cast<float>(bn ? bn->beta[o] + (b - bn->mean[o]) * scale : b);
    for (uint32_t i = 0; i < in_c; ++i)
      for (uint32_t y = 0; y < kh; ++y)
        for (uint32_t x = 0; x < kw; ++x)
          f.weight[((size_t(o) * kh + y) * kw + x) * f.in_channels + i] =
              static_cast<float>(oihw[((size_t(o) * in_c + i) * kh + y) * kw + x] * scale);
  }
  return f;
}

}  // namespace odam::rt::ops
