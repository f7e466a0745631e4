#pragma once
// gemm and conv2d share one kernel body (shaders/matmul_*.glsl) and so one set of arguments.
#include <cstdint>
#include <span>
#include <string>
#include <vector>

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

// How the B operand (the weights) is stored.
enum class BLayout {
  NK,       // N rows of K: nn.Linear's weight, and conv weights [out][kh][kw][in]
  KN,       // K rows of N
  Packed4,  // [ceil(N/4)][K][4]: four output columns interleaved at each K step, so the four
            // values a cpu-tier lane reads per step are adjacent (pack at load with pack_b4)
};

// Packs an N x K (BLayout::NK) matrix into BLayout::Packed4, zero-padding N to a multiple of 4.
std::vector<float> pack_b4(std::span<const float> nk, uint32_t N, uint32_t K);

namespace detail {

// The kernel's push constants; shapes also go in as specialization constants when the stream
// specializes (see shaders/matmul_params.glsl for the meaning of each field).
struct MatmulPush {
  uint32_t M, N, K, lda, ldb, ldc, sa, sb, sc;
  uint32_t H, W, cin, oh, ow, kh, kw, stride, pad;
  uint32_t bbs, dil;  // dil: conv only
};

struct MatmulCall {
  bool conv = false;
  bool trans_a = false;
  BLayout b_layout = BLayout::NK;
  bool vec_a = false, vec_b = false;  // cpu tier: operands readable as aligned vec4s
  uint32_t batch = 1;
  MatmulPush p{};
};

void dispatch_matmul(Stream& s, const MatmulCall& call, const Tensor& a, const Tensor& b, Tensor& c,
                     const Epilogue& epi, const std::string& name);

}  // namespace detail
}  // namespace odam::rt::ops
