// Row softmax and LayerNorm against the Eigen reference, over tiers, shape paths and fp16
// storage.
#include "runtime/ops/norm.h"
#include "reference/norm.h"
#include "runtime/error.h"
#include "tests/support/vulkan_test.h"

namespace odam::test {
namespace {

// fp32: a reduction over the row and a few roundings; fp16: one rounding of the output.
double tolerance(rt::DType t) { return t == rt::DType::F16 ? 1e-3 : 1e-5; }

// {rows, cols}: 1, sizes around the portable tier's per-row thread counts, and a long row.
const int kShapes[][2] = {{1, 1}, {3, 3}, {7, 256}, {5, 257}, {2, 1000}, {100, 33}};

std::string describe(const char* what, int rows, int cols) {
  return std::string(what) + " " + std::to_string(rows) + "x" + std::to_string(cols);
}

class SoftmaxTest : public KernelTest {};

TEST_P(SoftmaxTest, MatchesReference) {
  uint32_t seed = 1;
  for (const auto& [rows, cols] : kShapes) {
    const auto x = as_stored(random_values(size_t(rows) * cols, seed++, -8, 8), dtype());
    auto tx = tensor(x, {rows, cols}, "x");
    auto out = zeros({rows, cols});
    rt::Stream s(device(), stream_options());
    rt::ops::softmax_rows(s, tx, out, rows, cols);
    s.run();
    expect_close(out.download(), ref::softmax_rows(x, rows, cols), tolerance(dtype()), describe("softmax", rows, cols));
  }
}

TEST_P(SoftmaxTest, LargeLogitsInPlace) {
  // Logits near 1000: exp overflows unless the row max is subtracted first.
  const int rows = 9, cols = 130;
  const auto x = as_stored(random_values(size_t(rows) * cols, 20, 990, 1000), dtype());
  auto t = tensor(x, {rows, cols}, "x");
  rt::Stream s(device(), stream_options());
  rt::ops::softmax_rows(s, t, t, rows, cols);
  s.run();
  expect_close(t.download(), ref::softmax_rows(x, rows, cols), tolerance(dtype()), "in place");
}

class LayerNormTest : public KernelTest {};

TEST_P(LayerNormTest, MatchesReference) {
  // Rows with mean about 3 and spread 1: E[y^2] - mean^2 would lose digits here.
  uint32_t seed = 30;
  for (const auto& [rows, cols] : kShapes)
    for (bool with_residual : {false, true}) {
      const auto x = as_stored(random_values(size_t(rows) * cols, seed++, 2, 4), dtype());
      const auto r = as_stored(random_values(size_t(rows) * cols, seed++, -0.5f, 0.5f), dtype());
      const auto gamma = as_stored(random_values(cols, seed++, 0.5f, 1.5f), dtype());
      const auto beta = as_stored(random_values(cols, seed++, -0.5f, 0.5f), dtype());
      auto tx = tensor(x, {rows, cols}, "x"), tr = tensor(r, {rows, cols}, "residual");
      auto tg = tensor(gamma, {cols}, "gamma"), tb = tensor(beta, {cols}, "beta");
      auto out = zeros({rows, cols});
      rt::Stream s(device(), stream_options());
      rt::ops::layernorm(s, tx, with_residual ? &tr : nullptr, tg, tb, out, rows, cols);
      s.run();
      expect_close(out.download(),
                   ref::layernorm(x, with_residual ? r : std::vector<float>{}, gamma, beta, rows, cols, 1e-5f),
                   tolerance(dtype()), describe(with_residual ? "layernorm+residual" : "layernorm", rows, cols));
    }
}

TEST_P(LayerNormTest, InPlaceChainWithResidual) {
  // DETR's post-norm: x = LayerNorm(x + residual) twice in one stream, in place, eps 1e-6.
  const int rows = 50, cols = 256;
  const auto x0 = as_stored(random_values(size_t(rows) * cols, 40, -3, 3), dtype());
  const auto r = as_stored(random_values(size_t(rows) * cols, 41, -1, 1), dtype());
  const auto gamma = as_stored(random_values(cols, 42, 0.5f, 1.5f), dtype());
  const auto beta = as_stored(random_values(cols, 43, -0.5f, 0.5f), dtype());
  auto x = tensor(x0, {rows, cols}, "x"), tr = tensor(r, {rows, cols}, "residual");
  auto tg = tensor(gamma, {cols}, "gamma"), tb = tensor(beta, {cols}, "beta");
  rt::Stream s(device(), stream_options());
  for (int i = 0; i < 2; ++i) rt::ops::layernorm(s, x, &tr, tg, tb, x, rows, cols, 1e-6f);
  s.run();
  EXPECT_EQ(s.barrier_count(), 1u);
  const auto once = ref::layernorm(x0, r, gamma, beta, rows, cols, 1e-6f);
  const auto stored = as_stored(std::vector<float>(once.begin(), once.end()), dtype());
  expect_close(x.download(), ref::layernorm(stored, r, gamma, beta, rows, cols, 1e-6f), tolerance(dtype()), "chain");
}

TEST_P(LayerNormTest, RejectsBadArguments) {
  auto x = zeros({4, 8}, "x");
  auto g = zeros({8}, "gamma");
  auto g7 = zeros({7}, "gamma7");
  rt::Stream s(device(), stream_options());
  EXPECT_THROW(rt::ops::layernorm(s, x, nullptr, g7, g, x, 4, 8), rt::Error);  // gamma has 7 of 8
  EXPECT_THROW(rt::ops::layernorm(s, x, nullptr, g, g, x, 4, 7), rt::Error);   // 4x7 is not x's 32
  EXPECT_THROW(rt::ops::softmax_rows(s, x, x, 0, 8), rt::Error);
}

INSTANTIATE_TEST_SUITE_P(Configs, SoftmaxTest, ::testing::ValuesIn(all_configs()), config_name);
INSTANTIATE_TEST_SUITE_P(Configs, LayerNormTest, ::testing::ValuesIn(all_configs()), config_name);

}  // namespace
}  // namespace odam::test
