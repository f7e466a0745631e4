#pragma once
// gemm and conv2d share one kernel body (shaders/matmul_*.glsl) and so one set of arguments.
#include <cstdint>
#include <string>

#include "runtime/stream.h"
#include "runtime/tensor.h"

namespace odam::rt::ops {

// What gemm and conv2d fuse after the product: C = relu?(alpha * AB + bias[n] + residual).
// The residual has C's layout and may be C itself.
struct Epilogue {
  const Tensor* bias = nullptr;
  const Tensor* residual = nullptr;
  bool relu = false;
  float alpha = 1.0f;
};

namespace detail {

// The kernel's push constants; shapes also go in as specialization constants when the stream
// specializes (see shaders/matmul_params.glsl for the meaning of each field).
struct MatmulPush {
  uint32_t M, N, K, lda, ldb, ldc, sa, sb, sc;
  uint32_t H, W, cin, oh, ow, kh, kw, stride, pad;
};

struct MatmulCall {
  bool conv = false;
  bool trans_a = false, trans_b = true;
  bool vec_a = false, vec_b = false;  // cpu tier: operands readable as aligned vec4s
  uint32_t batch = 1;
  MatmulPush p{};
};

void dispatch_matmul(Stream& s, const MatmulCall& call, const Tensor& a, const Tensor& b, Tensor& c,
                     const Epilogue& epi, const std::string& name);

}  // namespace detail
}  // namespace odam::rt::ops
