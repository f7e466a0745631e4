// conv2d (implicit gemm, NHWC) against a direct double-precision convolution, and batch-norm
// folding against PyTorch's conv-then-batchnorm order in NCHW.
#include <cmath>

#include "reference/matmul.h"
#include "runtime/ops/conv2d.h"
#include "tests/support/vulkan_test.h"

namespace odam::test {
namespace {

class Conv2dTest : public KernelTest {
 protected:
  double tol() const { return dtype() == rt::DType::F16 ? 1e-3 : 1e-5; }

  void check(const ref::ConvProblem& p, bool bias, bool residual, uint32_t seed, bool packed = false,
             bool w16 = false) {
    const int64_t n_in = int64_t(p.batch) * p.height * p.width * p.cin;
    const int64_t n_w = int64_t(p.cout) * p.kh * p.kw * p.cin;
    const int64_t n_out = int64_t(p.batch) * p.out_height() * p.out_width() * p.cout;
    const auto x = as_stored(random_values(n_in, seed), dtype());
    const rt::DType w_type = w16 ? rt::DType::F16 : dtype();
    const auto w = as_stored(random_values(n_w, seed + 1), w_type);
    const auto bv = bias ? as_stored(random_values(p.cout, seed + 2), dtype()) : std::vector<float>{};
    const auto rv = residual ? as_stored(random_values(n_out, seed + 3), dtype()) : std::vector<float>{};
    auto tx = tensor(x, {p.batch, p.height, p.width, p.cin}, "x");
    const uint32_t K = p.kh * p.kw * p.cin;
    auto tw = packed ? typed_tensor(rt::ops::pack_b4(w, p.cout, K), {(p.cout + 3) / 4 * 4, K}, w_type, "w")
                     : typed_tensor(w, {p.cout, p.kh, p.kw, p.cin}, w_type, "w");
    auto tb = tensor(bias ? bv : std::vector<float>{0}, {bias ? int64_t(p.cout) : 1}, "bias");
    auto tr = tensor(residual ? rv : std::vector<float>{0}, {residual ? n_out : 1}, "residual");
    auto out = zeros({p.batch, p.out_height(), p.out_width(), p.cout});
    rt::ops::Conv2dShape c{p.batch, p.height, p.width, p.cin, p.cout, p.kh, p.kw, p.stride, p.pad, p.dilation};
    rt::Stream s(device(), stream_options());
    rt::ops::conv2d(s, tx, tw, out, c, {bias ? &tb : nullptr, residual ? &tr : nullptr, p.relu}, "conv",
                    packed ? rt::ops::BLayout::Packed4 : rt::ops::BLayout::NK);
    s.run();
    expect_close(out.download(), ref::conv2d_nhwc(p, x, w, bv, rv), tol(),
                 "conv " + std::to_string(p.kh) + "x" + std::to_string(p.kw) + " s" + std::to_string(p.stride) + " d" +
                     std::to_string(p.dilation) + " cin " + std::to_string(p.cin) + " cout " + std::to_string(p.cout));
  }
};

TEST_P(Conv2dTest, KernelsStridesAndPadding) {
  // {h, w, cin, cout, k, stride, pad}: 1x1, ResNet 3x3 s1/s2, the 7x7 s2 stem on RGB (cin 3,
  // not a multiple of 4), the 1x1 s2 downsample, and odd sizes everywhere.
  const uint32_t cases[][7] = {{1, 1, 1, 1, 1, 1, 0},   {5, 7, 8, 12, 1, 1, 0},  {9, 6, 8, 13, 3, 1, 1},
                               {9, 11, 4, 16, 3, 2, 1}, {13, 10, 3, 8, 7, 2, 3}, {7, 9, 12, 20, 1, 2, 0},
                               {6, 5, 5, 6, 3, 1, 0}};
  uint32_t seed = 1;
  for (const auto& c : cases) {
    ref::ConvProblem p;
    p.height = c[0], p.width = c[1], p.cin = c[2], p.cout = c[3], p.kh = p.kw = c[4], p.stride = c[5], p.pad = c[6];
    check(p, false, false, seed += 4);
  }
}

TEST_P(Conv2dTest, Dilation) {
  // {h, w, cin, cout, k, stride, pad, dilation}: DC5's 3x3 d2 p2 (vec4 and scalar channels), a
  // window wider than the padding on one side, a strided dilated tap, and a dilated 7x7 on RGB.
  const uint32_t cases[][8] = {{9, 7, 8, 12, 3, 1, 2, 2},
                               {8, 11, 5, 6, 3, 1, 2, 2},
                               {10, 9, 4, 8, 3, 1, 1, 3},
                               {13, 12, 8, 5, 3, 2, 2, 2},
                               {15, 14, 3, 4, 7, 1, 3, 2}};
  uint32_t seed = 200;
  for (const auto& c : cases) {
    ref::ConvProblem p;
    p.height = c[0], p.width = c[1], p.cin = c[2], p.cout = c[3], p.kh = p.kw = c[4], p.stride = c[5], p.pad = c[6];
    p.dilation = c[7];
    check(p, true, false, seed += 4);
    check(p, false, false, seed += 4, true);
  }
}

TEST_P(Conv2dTest, PackedWeights) {
  ref::ConvProblem p;
  p.height = 9, p.width = 7, p.cin = 8, p.cout = 13, p.kh = p.kw = 3, p.pad = 1;
  check(p, true, false, 70, true);
  p.cin = 3, p.cout = 6, p.kh = p.kw = 7, p.stride = 2, p.pad = 3, p.height = 13;
  check(p, false, false, 80, true);
}

// fp16 weights beside fp32 activations: the fp32 configurations only.
class Conv2dFp16WeightsTest : public Conv2dTest {};

TEST_P(Conv2dFp16WeightsTest, MatchesReference) {
  if (!device().fp16_weights()) GTEST_SKIP() << "device cannot read fp16 weights on this tier";
  ref::ConvProblem p;
  p.height = 9, p.width = 7, p.cin = 8, p.cout = 13, p.kh = p.kw = 3, p.pad = 1, p.relu = true;
  for (bool packed : {false, true}) check(p, true, true, 95, packed, true);
  p.cin = 3, p.kh = p.kw = 7, p.stride = 2, p.pad = 3, p.height = 13;
  check(p, true, false, 97, true, true);
}

TEST_P(Conv2dTest, BatchBiasResidualRelu) {
  ref::ConvProblem p;
  p.batch = 2, p.height = 8, p.width = 7, p.cin = 16, p.cout = 24, p.kh = p.kw = 3, p.pad = 1, p.relu = true;
  check(p, true, true, 50);
}

TEST_P(Conv2dTest, FoldedBatchNormMatchesConvThenBatchNorm) {
  ref::ConvProblem p;
  p.height = 10, p.width = 9, p.cin = 3, p.cout = 10, p.kh = p.kw = 3, p.stride = 2, p.pad = 1, p.relu = true;
  const auto x_nchw = as_stored(random_values(p.cin * p.height * p.width, 60), dtype());
  const auto w = random_values(p.cout * p.cin * 9, 61);
  const auto gamma = random_values(p.cout, 62, 0.5f, 1.5f), beta = random_values(p.cout, 63);
  const auto mean = random_values(p.cout, 64), var = random_values(p.cout, 65, 0.1f, 2.0f);
  const rt::ops::BatchNorm bn{gamma, beta, mean, var, 1e-5f};
  const auto folded = rt::ops::fold_batchnorm(w, p.cout, p.cin, 3, 3, &bn, {}, 4);
  ASSERT_EQ(folded.in_channels, 4u);

  std::vector<float> x_nhwc(p.height * p.width * 4, 0.0f);  // channel 3 is the zero padding
  for (uint32_t c = 0; c < p.cin; ++c)
    for (uint32_t i = 0; i < p.height * p.width; ++i) x_nhwc[i * 4 + c] = x_nchw[c * p.height * p.width + i];
  auto tx = tensor(x_nhwc, {1, p.height, p.width, 4}, "x");
  auto tw = tensor(folded.weight, {p.cout, 3, 3, 4}, "w");
  auto tb = tensor(folded.bias, {p.cout}, "bias");
  const uint32_t oh = p.out_height(), ow = p.out_width();
  auto out = zeros({1, oh, ow, p.cout});
  rt::Stream s(device(), stream_options());
  rt::ops::conv2d(s, tx, tw, out, {1, p.height, p.width, 4, p.cout, 3, 3, 2, 1}, {&tb, nullptr, true});
  s.run();
  const auto want_nchw = ref::conv2d_batchnorm_nchw(p, x_nchw, w, gamma, beta, mean, var, 1e-5f);
  std::vector<double> want(want_nchw.size());
  for (uint32_t o = 0; o < p.cout; ++o)
    for (uint32_t i = 0; i < oh * ow; ++i) want[i * p.cout + o] = want_nchw[o * oh * ow + i];
  // fp16 also rounds the folded weights, so allow two fp16 roundings there.
  expect_close(out.download(), want, dtype() == rt::DType::F16 ? 2e-3 : 1e-5, "folded conv+bn");
}

INSTANTIATE_TEST_SUITE_P(Configs, Conv2dTest, ::testing::ValuesIn(all_configs()), config_name);
INSTANTIATE_TEST_SUITE_P(Configs, Conv2dFp16WeightsTest, ::testing::ValuesIn(fp32_configs()), config_name);

}  // namespace
}  // namespace odam::test
