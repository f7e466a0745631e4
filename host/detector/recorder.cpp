#include "host/detector/recorder.h"

#include "runtime/ops/conv2d.h"
#include "runtime/ops/winograd.h"

namespace odam::detector {

namespace {
// Elements per Winograd scratch tensor (16 MiB of fp32). Layer 1's 3x3 convolutions at 1071x800
// would need 31 MiB each for the transformed input and the products, which set the activation
// peak; in two bands they fit, for three more dispatches per convolution (docs/detector.md).
constexpr int64_t kWinogradScratchNumel = int64_t(4) << 20;
}  // namespace

FeatureMap Recorder::conv(const nn::Conv& c, const FeatureMap& in, bool relu, const std::string& name,
                          FeatureMap* accumulate) {
  const rt::ops::Conv2dShape shape{1,        in.height, in.width, in.channels, c.out,
                                   c.kernel, c.kernel,  c.stride, c.pad,       c.dilation};
  FeatureMap out{accumulate ? accumulate->tensor : nullptr, shape.out_height(), shape.out_width(), c.out};
  if (!out.tensor) out.tensor = &pool.acquire({1, out.height, out.width, out.channels}, name);
  const rt::ops::Epilogue epi{&c.bias, accumulate ? out.tensor : nullptr, relu};
  if (c.winograd) {  // the transformed input and the products live only through this convolution
    const rt::ops::WinogradTiling t = rt::ops::winograd_tiling(shape, c.winograd, kWinogradScratchNumel);
    rt::Tensor& v = pool.acquire({t.v_numel}, name + ".winograd_v");
    rt::Tensor& m = pool.acquire({t.m_numel}, name + ".winograd_m");
    rt::ops::conv2d_winograd(stream, *in.tensor, c.weight, v, m, *out.tensor, shape, c.winograd, epi, name, layout);
    pool.release(v);
    pool.release(m);
  } else {
    rt::ops::conv2d(stream, *in.tensor, c.weight, *out.tensor, shape, epi, name, layout);
  }
  return out;
}

void Recorder::linear(const rt::Tensor& x, const nn::Linear& l, rt::Tensor& out, uint32_t rows,
                      const rt::Tensor* residual, bool relu, const std::string& name) {
  nn::linear(stream, x, l, out, rows, layout, residual, relu, name);
}

}  // namespace odam::detector
