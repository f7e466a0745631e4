#pragma once
// The layers both networks are made of, as their weights lie on the device, and the one way to
// record a linear layer: a gemm with a fused bias, residual and ReLU.
#include <cstdint>
#include <string>

#include "runtime/device.h"
#include "runtime/ops/matmul.h"
#include "runtime/stream.h"
#include "runtime/tensor.h"

namespace odam::nn {

// A convolution with its batch norm folded in: weight [out][kernel][kernel][in] (or packed), or,
// when winograd is 2 or 4, its Winograd F(winograd, 3) weights (rt::ops::winograd_weights).
struct Conv {
  rt::Tensor weight, bias;
  uint32_t in = 0, out = 0, kernel = 1, stride = 1, pad = 0, dilation = 1;
  uint32_t winograd = 0;  // the Winograd output tile, 0 for the implicit gemm
};

// x W^T (+ bias): weight N x K as nn.Linear's (or packed); bias empty when the bias comes in
// through a gemm residual instead.
struct Linear {
  rt::Tensor weight, bias;
  uint32_t out = 0, in = 0;
};

struct Norm {
  rt::Tensor gamma, beta;
};

// The gemm B layout of every weight on `device`: packed on the cpu tier (its fastest), as
// nn.Linear lays it out elsewhere.
rt::ops::BLayout weight_layout(const rt::Device& device);

// out[rows, l.out] = relu?(x l.weight^T + l.bias + residual); residual may be out itself.
void linear(rt::Stream& stream, const rt::Tensor& x, const Linear& l, rt::Tensor& out, uint32_t rows,
            rt::ops::BLayout layout, const rt::Tensor* residual, bool relu, const std::string& name);

}  // namespace odam::nn
