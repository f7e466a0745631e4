#include "host/detector/recorder.h"

#include "runtime/ops/conv2d.h"

namespace odam::detector {

FeatureMap Recorder::conv(const nn::Conv& c, const FeatureMap& in, bool relu, const std::string& name,
                          FeatureMap* accumulate) {
  const rt::ops::Conv2dShape shape{1,        in.height, in.width, in.channels, c.out,
                                   c.kernel, c.kernel,  c.stride, c.pad,       c.dilation};
  FeatureMap out{accumulate ? accumulate->tensor : nullptr, shape.out_height(), shape.out_width(), c.out};
  if (!out.tensor) out.tensor = &pool.acquire({1, out.height, out.width, out.channels}, name);
  rt::ops::conv2d(stream, *in.tensor, c.weight, *out.tensor, shape, {&c.bias, accumulate ? out.tensor : nullptr, relu},
                  name, layout);
  return out;
}

void Recorder::linear(const rt::Tensor& x, const nn::Linear& l, rt::Tensor& out, uint32_t rows,
                      const rt::Tensor* residual, bool relu, const std::string& name) {
  nn::linear(stream, x, l, out, rows, layout, residual, relu, name);
}

}  // namespace odam::detector
