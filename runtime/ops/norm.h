#pragma once
// Row-wise normalisations of a row-major [rows, cols] tensor, one dispatch each, fp32 math.
// Portable tier also in fp16 storage (every tensor of the op in the storage type).
#include <cstdint>
#include <string>

#include "runtime/stream.h"
#include "runtime/tensor.h"

namespace odam::rt::ops {

// out[r, :] = softmax(x[r, :]), max-subtracted. out may alias x.
void softmax_rows(Stream& s, const Tensor& x, Tensor& out, uint32_t rows, uint32_t cols,
                  const std::string& name = "softmax");

// out = LayerNorm(x + residual) over the last dim, PyTorch semantics (biased variance, eps
// inside the square root); gamma and beta have cols elements; residual is optional. out may
// alias x.
void layernorm(Stream& s, const Tensor& x, const Tensor* residual, const Tensor& gamma, const Tensor& beta, Tensor& out,
               uint32_t rows, uint32_t cols, float eps = 1e-5f, const std::string& name = "layernorm");

}  // namespace odam::rt::ops
