#include "host/nn/layers.h"

#include "runtime/ops/gemm.h"

namespace odam::nn {

rt::ops::BLayout weight_layout(const rt::Device& device) {
  return device.tier() == rt::Tier::CpuDriver ? rt::ops::BLayout::Packed4 : rt::ops::BLayout::NK;
}

void linear(rt::Stream& stream, const rt::Tensor& x, const Linear& l, rt::Tensor& out, uint32_t rows,
            rt::ops::BLayout layout, const rt::Tensor* residual, bool relu, const std::string& name) {
  rt::ops::GemmShape g;
  g.M = rows, g.N = l.out, g.K = l.in, g.b_layout = layout;
  rt::ops::gemm(stream, x, l.weight, out, g, {l.bias.empty() ? nullptr : &l.bias, residual, relu}, name);
}

}  // namespace odam::nn
