// Log-domain Sinkhorn against the double reference run for the same iterations, over tiers and
// shape paths (fp32 only).
#include <cmath>

#include "reference/sinkhorn.h"
#include "runtime/error.h"
#include "runtime/ops/sinkhorn.h"
#include "tests/support/vulkan_test.h"

namespace odam::test {
namespace {

// Entries within 1e-4 of the largest magnitude: 100 iterations, each a log-sum-exp over up to
// max(m, n) + 1 terms, in fp32. The u/v updates keep u_i + v_j consistent, so rounding does
// not accumulate over iterations beyond a few fp32 roundings of the log-sums.
constexpr double kTol = 1e-4;

class SinkhornTest : public KernelTest {
 protected:
  std::vector<float> run(const std::vector<float>& scores, float bin, uint32_t batch, uint32_t m, uint32_t n,
                         uint32_t iters) {
    auto ts = tensor(scores, {batch, m, n}, "scores");
    auto tb = tensor({bin}, {1}, "bin_score");
    auto uv = zeros({batch, m + 1 + n + 1}, "potentials");
    auto out = zeros({batch, m + 1, n + 1});
    rt::Stream s(device(), stream_options());
    rt::ops::log_sinkhorn(s, ts, tb, uv, out, batch, m, n, iters);
    s.run();
    return out.download();
  }
};

TEST(SinkhornReference, OneByOneHasClosedForm) {
  // m = n = 1: uniform marginals of 1/2 on a 2x2 plan whose cross ratio P00 P11 / (P01 P10) is
  // exp(s - bin), so P00 = sigmoid((s - bin) / 2) / 2; the result is log(2 P).
  const float s = 1.0f, bin = -0.5f;
  const auto got = ref::log_sinkhorn({s}, bin, 1, 1, 1, 100);
  const double p = 0.5 / (1 + std::exp(-(s - bin) / 2.0));
  const double want[] = {std::log(2 * p), std::log(1 - 2 * p), std::log(1 - 2 * p), std::log(2 * p)};
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(got[i], want[i], 1e-12) << i;
}

TEST_P(SinkhornTest, MatchesReference) {
  // {batch, m, n}: the GNN's 60 tracks x 30 detections, m > n and n > m, sides of 1, and sides
  // past the 64-invocation workgroup (a pass then spans several workgroups).
  const uint32_t shapes[][3] = {{1, 1, 1},  {1, 60, 30}, {1, 29, 61},  {3, 7, 5},  {2, 5, 9},
                                {1, 1, 17}, {1, 17, 1},  {1, 130, 40}, {2, 20, 70}};
  uint32_t seed = 70;
  for (const auto& sh : shapes) {
    const auto scores = random_values(size_t(sh[0]) * sh[1] * sh[2], seed++, -4, 4);
    const float bin = random_values(1, seed++, -2, 2)[0];
    expect_close(run(scores, bin, sh[0], sh[1], sh[2], 100), ref::log_sinkhorn(scores, bin, sh[0], sh[1], sh[2], 100),
                 kTol, std::to_string(sh[0]) + "x" + std::to_string(sh[1]) + "x" + std::to_string(sh[2]));
  }
}

TEST_P(SinkhornTest, LargeScoresAndFewIterations) {
  // Scores spanning +-30 put exp far past fp32's range without the max shift; 0 iterations
  // leave u = v = 0, so the result is Z - norm.
  const auto scores = random_values(3 * 12 * 9, 90, -30, 30);
  for (const uint32_t iters : {0u, 1u, 3u, 100u})
    expect_close(run(scores, 2.5f, 3, 12, 9, iters), ref::log_sinkhorn(scores, 2.5f, 3, 12, 9, iters), kTol,
                 std::to_string(iters) + " iterations");
}

TEST_P(SinkhornTest, ManyTracksAndGnnSizedScores) {
  // Sides up to the limit, with scores of the trained GNN's magnitude (|s| up to 128). 263 x 11
  // couplings is where the one-dispatch kernel this replaced crossed llvmpipe's 65535 loop
  // iterations per invocation and returned wrong values, then +inf (docs/kernels.md).
  const uint32_t shapes[][3] = {{1, 262, 10}, {1, 264, 10}, {2, 300, 300}, {1, 1023, 40}, {1, 40, 1023}};
  uint32_t seed = 120;
  for (const auto& sh : shapes) {
    const auto scores = random_values(size_t(sh[0]) * sh[1] * sh[2], seed++, -128, 90);
    expect_close(run(scores, 2.0f, sh[0], sh[1], sh[2], 100), ref::log_sinkhorn(scores, 2.0f, sh[0], sh[1], sh[2], 100),
                 kTol, std::to_string(sh[0]) + "x" + std::to_string(sh[1]) + "x" + std::to_string(sh[2]));
  }
}

TEST_P(SinkhornTest, RecordsTwoPassesPerIteration) {
  auto scores = zeros({1, 4, 3}, "scores");
  auto bin = zeros({1}, "bin_score");
  auto uv = zeros({1, 9}, "potentials");
  auto out = zeros({1, 5, 4});
  rt::Stream s(device(), stream_options());
  rt::ops::log_sinkhorn(s, scores, bin, uv, out, 1, 4, 3, 7);
  EXPECT_EQ(s.dispatch_count(), 2u * 7 + 2);  // clear, 7 x (rows, columns), assignment
}

TEST_P(SinkhornTest, RejectsBadArguments) {
  auto scores = zeros({1, 4, 3}, "scores");
  auto bin = zeros({1}, "bin_score");
  auto bins = zeros({2}, "bins");
  auto uv = zeros({1, 9}, "potentials");
  auto out = zeros({1, 5, 4});
  auto small = zeros({1, 4, 4}, "small");
  auto big = zeros({1, 1025}, "big");
  auto big_uv = zeros({1, 1028}, "big_uv");
  auto big_out = zeros({2, 1026}, "big_out");
  rt::Stream s(device(), stream_options());
  EXPECT_THROW(rt::ops::log_sinkhorn(s, scores, bins, uv, out, 1, 4, 3), rt::Error);         // 2 bin scores
  EXPECT_THROW(rt::ops::log_sinkhorn(s, scores, bin, uv, small, 1, 4, 3), rt::Error);        // out has 16, needs 20
  EXPECT_THROW(rt::ops::log_sinkhorn(s, scores, bin, small, out, 1, 4, 3), rt::Error);       // potentials need 9
  EXPECT_THROW(rt::ops::log_sinkhorn(s, scores, bin, uv, out, 1, 0, 12), rt::Error);         // empty side
  EXPECT_THROW(rt::ops::log_sinkhorn(s, scores, bin, uv, out, 2, 4, 3), rt::Error);          // scores hold one item
  EXPECT_THROW(rt::ops::log_sinkhorn(s, big, bin, big_uv, big_out, 1, 1, 1025), rt::Error);  // past the limit
  EXPECT_EQ(s.dispatch_count(), 0u);
}

INSTANTIATE_TEST_SUITE_P(Configs, SinkhornTest, ::testing::ValuesIn(fp32_configs()), config_name);

}  // namespace
}  // namespace odam::test
