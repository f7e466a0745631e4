#pragma once
// Batched matrix product C[b] = relu?(alpha * op(A[b]) op(B[b]) + bias + residual), one dispatch.
// Portable tier also in fp16 storage.
#include <cstdint>
#include <string>

#include "runtime/ops/matmul.h"

namespace odam::rt::ops {

struct GemmShape {
  uint32_t M = 0, N = 0, K = 0;
  uint32_t batch = 1;
  bool trans_a = false;                                 // A stored K x M instead of M x K
  BLayout b_layout = BLayout::NK;                       // N x K is nn.Linear's weight
  uint32_t lda = 0, ldb = 0, ldc = 0;                   // row strides in elements; 0 = dense (ldb: NK and KN only)
  int64_t stride_a = -1, stride_b = -1, stride_c = -1;  // batch strides; -1 = dense, 0 = shared
};

void gemm(Stream& s, const Tensor& a, const Tensor& b, Tensor& c, const GemmShape& shape, const Epilogue& epi = {},
          const std::string& name = "gemm");

}  // namespace odam::rt::ops
