#include "runtime/ops/gemm.h"

#include "runtime/error.h"

namespace odam::rt::ops {

namespace {
// Throws unless every element the product touches lies inside `t`.
void expect_extent(const std::string& name, const Tensor& t, const char* role, uint32_t batch, int64_t stride,
                   uint32_t rows, uint32_t cols, uint32_t ld) {
  const int64_t last = static_cast<int64_t>(batch - 1) * stride + static_cast<int64_t>(rows - 1) * ld + cols;
  if (last > t.numel())
    throw Error(name + ": " + role + " '" + t.name() + "' " + shape_string(t.shape()) + " has " +
                std::to_string(t.numel()) + " elements, the product reads up to element " + std::to_string(last));
}
uint32_t to_u32(int64_t v, const std::string& name) {
  if (v < 0 || v > UINT32_MAX) throw Error(name + ": batch stride out of range");
  return static_cast<uint32_t>(v);
}
}  // namespace

void gemm(Stream& s, const Tensor& a, const Tensor& b, Tensor& c, const GemmShape& g, const Epilogue& epi,
          const std::string& name) {
  if (g.M == 0 || g.N == 0 || g.batch == 0) return;
  if (g.K == 0) throw Error(name + ": K must be at least 1");
  const uint32_t a_rows = g.trans_a ? g.K : g.M, a_cols = g.trans_a ? g.M : g.K;
  const bool packed = g.b_layout == BLayout::Packed4;
  const bool nk = g.b_layout == BLayout::NK;
  if (packed && g.ldb) throw Error(name + ": a packed B has no row stride");
  // A packed B is addressed as K rows of 4 inside blocks of 4K elements.
  const uint32_t b_rows = packed ? (g.N + 3) / 4 * g.K : nk ? g.N : g.K, b_cols = packed ? 4 : nk ? g.K : g.N;
  const uint32_t lda = g.lda ? g.lda : a_cols, ldb = g.ldb ? g.ldb : b_cols, ldc = g.ldc ? g.ldc : g.N;
  if (lda < a_cols || ldb < b_cols || ldc < g.N) throw Error(name + ": a row stride is shorter than its row");
  const int64_t sa = g.stride_a >= 0 ? g.stride_a : int64_t(a_rows) * lda;
  const int64_t sb = g.stride_b >= 0 ? g.stride_b : int64_t(b_rows) * ldb;
  const int64_t sc = g.stride_c >= 0 ? g.stride_c : int64_t(g.M) * ldc;
  expect_extent(name, a, "A", g.batch, sa, a_rows, a_cols, lda);
  expect_extent(name, b, "B", g.batch, sb, b_rows, b_cols, ldb);
  expect_extent(name, c, "C", g.batch, sc, g.M, g.N, ldc);
  if (epi.residual) expect_extent(name, *epi.residual, "residual", g.batch, sc, g.M, g.N, ldc);

  detail::MatmulCall call;
  call.trans_a = g.trans_a;
  call.b_layout = g.b_layout;
  call.batch = g.batch;
  call.p = {g.M, g.N, g.K, lda, ldb, ldc, to_u32(sa, name),    to_u32(sb, name), to_u32(sc, name), 0, 0, 0,
            0,   0,   0,   0,   0,   0,   packed ? 4 * g.K : 4};
  call.vec_a = !g.trans_a && g.K % 4 == 0 && lda % 4 == 0 && sa % 4 == 0;
  call.vec_b = packed || ((nk ? g.K % 4 == 0 : g.N % 4 == 0) && ldb % 4 == 0 && sb % 4 == 0);
  detail::dispatch_matmul(s, call, a, b, c, epi, name);
}

}  // namespace odam::rt::ops
