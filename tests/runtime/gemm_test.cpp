// gemm against the double-precision Eigen reference: transposes, bias, residual, relu, alpha,
// batches with shared B, padded row strides, shapes off the tile grid, and K = 2048.
#include "runtime/ops/gemm.h"
#include "reference/matmul.h"
#include "runtime/error.h"
#include "tests/support/vulkan_test.h"

namespace odam::test {
namespace {

class GemmTest : public KernelTest {
 protected:
  // fp32: a few roundings of a K-long fp32 sum; fp16: one fp16 rounding of the output.
  double tol() const { return dtype() == rt::DType::F16 ? 1e-3 : 1e-5; }

  // packed: B is passed packed with pack_b4 (p.trans_b must be set: the pack starts from N x K).
  // w16: B is stored as fp16 beside fp32 activations (the reference reads the same halves).
  void check(const ref::GemmProblem& p, bool bias, bool residual, uint32_t seed, bool packed = false,
             bool w16 = false) {
    const size_t na = size_t(p.batch) * p.M * p.K, nb = size_t(p.shared_b ? 1 : p.batch) * p.N * p.K;
    const size_t nc = size_t(p.batch) * p.M * p.N;
    const auto a = as_stored(random_values(na, seed), dtype());
    const rt::DType b_type = w16 ? rt::DType::F16 : dtype();
    const auto b = as_stored(random_values(nb, seed + 1), b_type);
    const auto bv = bias ? as_stored(random_values(p.N, seed + 2), dtype()) : std::vector<float>{};
    const auto rv = residual ? as_stored(random_values(nc, seed + 3), dtype()) : std::vector<float>{};
    auto ta = tensor(a, {int64_t(na)}, "A");
    auto tb = packed ? typed_tensor(rt::ops::pack_b4(b, p.N, p.K), {(p.N + 3) / 4 * 4 * int64_t(p.K)}, b_type, "B")
                     : typed_tensor(b, {int64_t(nb)}, b_type, "B");
    auto tbias = tensor(bias ? bv : std::vector<float>{0}, {bias ? int64_t(p.N) : 1}, "bias");
    auto tres = tensor(residual ? rv : std::vector<float>{0}, {residual ? int64_t(nc) : 1}, "residual");
    auto tc = zeros({int64_t(nc)}, "C");
    rt::ops::GemmShape g{
        p.M,       p.N,
        p.K,       p.batch,
        p.trans_a, packed ? rt::ops::BLayout::Packed4 : p.trans_b ? rt::ops::BLayout::NK : rt::ops::BLayout::KN};
    if (p.shared_b) g.stride_b = 0;
    rt::ops::Epilogue e{bias ? &tbias : nullptr, residual ? &tres : nullptr, p.relu, p.alpha};
    rt::Stream s(device(), stream_options());
    rt::ops::gemm(s, ta, tb, tc, g, e);
    s.run();
    expect_close(tc.download(), ref::gemm(p, a, b, bv, rv), tol(),
                 "gemm " + std::to_string(p.batch) + "x" + std::to_string(p.M) + "x" + std::to_string(p.N) + "x" +
                     std::to_string(p.K) + (p.trans_a ? " tA" : "") + (p.trans_b ? " tB" : "") +
                     (packed ? " packed" : ""));
  }
};

TEST_P(GemmTest, ShapesAndTransposes) {
  const uint32_t shapes[][3] = {{1, 1, 1}, {1, 7, 3}, {5, 3, 17}, {9, 33, 8}, {33, 65, 64}, {70, 45, 129}};
  uint32_t seed = 10;
  for (const auto& sh : shapes)
    for (bool ta : {false, true})
      for (bool tb : {true, false}) {
        ref::GemmProblem p;
        p.M = sh[0], p.N = sh[1], p.K = sh[2], p.trans_a = ta, p.trans_b = tb;
        check(p, false, false, seed += 4);
      }
}

TEST_P(GemmTest, PackedWeights) {
  const uint32_t shapes[][3] = {{1, 1, 1}, {7, 5, 3}, {33, 13, 40}, {40, 64, 256}, {9, 250, 18}};
  uint32_t seed = 800;
  for (const auto& sh : shapes) {
    ref::GemmProblem p;
    p.M = sh[0], p.N = sh[1], p.K = sh[2];
    check(p, true, false, seed += 4, true);
  }
}

// fp16 weights beside fp32 activations: the fp32 configurations only.
class GemmFp16WeightsTest : public GemmTest {};

TEST_P(GemmFp16WeightsTest, MatchesReference) {
  if (!device().fp16_weights()) GTEST_SKIP() << "device cannot read fp16 weights on this tier";
  // The arithmetic is fp32 on exactly the halves stored, so the fp32 tolerance holds.
  const uint32_t shapes[][3] = {{1, 1, 1}, {9, 13, 40}, {33, 64, 256}, {7, 5, 3}};
  uint32_t seed = 900;
  for (const auto& sh : shapes)
    for (bool packed : {false, true}) {
      ref::GemmProblem p;
      p.M = sh[0], p.N = sh[1], p.K = sh[2], p.relu = true;
      check(p, true, true, seed += 4, packed, true);
    }
  ref::GemmProblem kn;
  kn.M = 6, kn.N = 8, kn.K = 12, kn.trans_b = false;
  check(kn, false, false, 990, false, true);
}

TEST_P(GemmTest, FusedEpilogue) {
  ref::GemmProblem p;
  p.M = 37, p.N = 52, p.K = 40, p.relu = true, p.alpha = 0.5f;
  check(p, true, true, 100);
  p.relu = false, p.alpha = 1.0f, p.N = 13;
  check(p, true, false, 200);
  check(p, false, true, 300);
}

TEST_P(GemmTest, BatchedWithSharedWeights) {
  ref::GemmProblem p;
  p.batch = 3, p.M = 19, p.N = 24, p.K = 32;
  check(p, true, false, 400);
  p.shared_b = true, p.N = 21;
  check(p, false, true, 500);
}

TEST_P(GemmTest, LongReductionStaysNearFp32Rounding) {
  ref::GemmProblem p;
  p.M = 24, p.N = 40, p.K = 2048;
  check(p, true, false, 600);
}

TEST_P(GemmTest, PaddedRowStridesAndColumnBlock) {
  // A is 6 x 10 inside rows of 12, B the columns 4..11 of a 9 x 16 weight block, C 6 x 9
  // inside rows of 11: the layout of q/k/v blocks inside one projection output.
  const uint32_t M = 6, N = 9, K = 10, lda = 12, ldb = 16, ldc = 11;
  const auto a = as_stored(random_values(M * lda, 700), dtype());
  const auto b = as_stored(random_values(N * ldb, 701), dtype());
  auto ta = tensor(a, {M, lda}, "A");
  auto tb = tensor(b, {N, ldb}, "B");
  auto tc = zeros({M, ldc}, "C");
  rt::ops::GemmShape g{M, N, K};
  g.lda = lda, g.ldb = ldb, g.ldc = ldc;
  rt::Stream s(device(), stream_options());
  rt::ops::gemm(s, ta, tb, tc, g);
  s.run();
  const auto got = tc.download();
  std::vector<float> dense(M * N);
  std::vector<double> want(M * N);
  for (uint32_t m = 0; m < M; ++m)
    for (uint32_t n = 0; n < N; ++n) {
      double acc = 0;
      for (uint32_t k = 0; k < K; ++k) acc += double(a[m * lda + k]) * b[n * ldb + k];
      want[m * N + n] = acc;
      dense[m * N + n] = got[m * ldc + n];
    }
  expect_close(dense, want, tol(), "strided gemm");
  for (uint32_t m = 0; m < M; ++m)
    for (uint32_t n = N; n < ldc; ++n) EXPECT_EQ(got[m * ldc + n], 0.0f) << "wrote outside its columns";
}

TEST_P(GemmTest, RejectsOperandsThatAreTooSmall) {
  auto a = zeros({4, 5}, "A");
  auto b = zeros({3, 5}, "B");
  auto c = zeros({4, 2}, "C");
  rt::Stream s(device(), stream_options());
  EXPECT_THROW(rt::ops::gemm(s, a, b, c, {4, 3, 5}), rt::Error);
  EXPECT_THROW(rt::ops::gemm(s, a, b, a, {4, 3, 5}), rt::Error);
}

INSTANTIATE_TEST_SUITE_P(Configs, GemmTest, ::testing::ValuesIn(all_configs()), config_name);
INSTANTIATE_TEST_SUITE_P(Configs, GemmFp16WeightsTest, ::testing::ValuesIn(fp32_configs()), config_name);

}  // namespace
}  // namespace odam::test
