// Max-pool and row-mean kernels against the Eigen reference, over tiers, shape paths and fp16
// storage.
#include "runtime/ops/pool.h"
#include "reference/pool.h"
#include "runtime/error.h"
#include "tests/support/vulkan_test.h"

namespace odam::test {
namespace {

class PoolTest : public KernelTest {};

// The mean is a reduction: fp32 1e-5; fp16 storage: one fp16 rounding of the output.
double mean_tolerance(rt::DType t) { return t == rt::DType::F16 ? 1e-3 : 1e-5; }

std::string shape_name(const rt::ops::Pool2dShape& p) {
  return std::to_string(p.batch) + "x" + std::to_string(p.height) + "x" + std::to_string(p.width) + "x" +
         std::to_string(p.channels) + " k" + std::to_string(p.kernel) + " s" + std::to_string(p.stride) + " p" +
         std::to_string(p.pad);
}

TEST_P(PoolTest, MaxPoolMatchesReference) {
  const rt::ops::Pool2dShape shapes[] = {
      {1, 1, 1, 1, 3, 2, 1},                             // one pixel: the window is all padding but its centre
      {2, 9, 8, 67, 3, 2, 1},                            // ResNet stem; channels not a multiple of anything
      {1, 13, 13, 257, 3, 2, 1}, {1, 7, 7, 3, 2, 2, 0},  // floor: the last row and column are never read
      {3, 6, 5, 4, 4, 3, 2},                             // the last windows run past the map's end
      {1, 5, 11, 2, 3, 1, 1},    {2, 4, 3, 5, 1, 1, 0},
  };
  uint32_t seed = 11;
  for (const auto& p : shapes) {
    const size_t n = size_t(p.batch) * p.height * p.width * p.channels;
    const auto x = as_stored(random_values(n, seed++, -4, 4), dtype());
    auto in = tensor(x, {p.batch, p.height, p.width, p.channels}, "in");
    auto out = zeros({p.batch, p.out_height(), p.out_width(), p.channels});
    rt::Stream s(device(), stream_options());
    rt::ops::maxpool2d(s, in, out, p);
    s.run();
    // A selection of stored values: exact in either precision.
    expect_close(out.download(), ref::maxpool2d(x, p.batch, p.height, p.width, p.channels, p.kernel, p.stride, p.pad),
                 0.0, shape_name(p));
  }
}

TEST_P(PoolTest, MaxPoolPaddingNeverWins) {
  // All values negative: a padded zero taking part would show up at every border.
  const rt::ops::Pool2dShape p{1, 5, 6, 3, 3, 2, 1};
  const auto x = as_stored(random_values(5 * 6 * 3, 5, -3, -0.5f), dtype());
  auto in = tensor(x, {1, 5, 6, 3}, "in");
  auto out = zeros({1, p.out_height(), p.out_width(), 3});
  rt::Stream s(device(), stream_options());
  rt::ops::maxpool2d(s, in, out, p);
  s.run();
  const auto got = out.download();
  for (float v : got) EXPECT_LT(v, 0.0f);
  expect_close(got, ref::maxpool2d(x, 1, 5, 6, 3, 3, 2, 1), 0.0, "negative");
}

TEST_P(PoolTest, MeanRowsMatchesReference) {
  // {batch, rows, cols}: ODAM pools 100-step histories of 256 channels per track.
  const uint32_t shapes[][3] = {{1, 1, 1}, {1, 100, 256}, {33, 100, 256}, {7, 100, 3}, {3, 5, 257}, {2, 1000, 1}};
  uint32_t seed = 40;
  for (const auto& sh : shapes) {
    const auto x = as_stored(random_values(size_t(sh[0]) * sh[1] * sh[2], seed++, -2, 2), dtype());
    auto in = tensor(x, {sh[0], sh[1], sh[2]}, "in");
    auto out = zeros({sh[0], sh[2]});
    rt::Stream s(device(), stream_options());
    rt::ops::mean_rows(s, in, out, sh[0], sh[1], sh[2]);
    s.run();
    expect_close(out.download(), ref::mean_rows(x, sh[0], sh[1], sh[2]), mean_tolerance(dtype()),
                 std::to_string(sh[0]) + "x" + std::to_string(sh[1]) + "x" + std::to_string(sh[2]));
  }
}

TEST_P(PoolTest, PoolsChainWithBarrier) {
  // meanpool reads what maxpool wrote: [1, 3, 3, 8] pooled to [1, 2, 2, 8], then the mean of
  // its 4 pixels.
  const rt::ops::Pool2dShape p{1, 3, 3, 8, 3, 2, 1};
  const auto x = as_stored(random_values(72, 9, -1, 1), dtype());
  auto in = tensor(x, {1, 3, 3, 8}, "in");
  auto pooled = zeros({1, 2, 2, 8}, "pooled");
  auto out = zeros({1, 8});
  rt::Stream s(device(), stream_options());
  rt::ops::maxpool2d(s, in, pooled, p);
  rt::ops::mean_rows(s, pooled, out, 1, 4, 8);
  s.run();
  EXPECT_EQ(s.barrier_count(), 1u);
  const auto maxed = ref::maxpool2d(x, 1, 3, 3, 8, 3, 2, 1);
  expect_close(out.download(), ref::mean_rows(std::vector<float>(maxed.begin(), maxed.end()), 1, 4, 8),
               mean_tolerance(dtype()), "chain");
}

// The weighted mean over packed sequences (ODAM's pool of a track's packed window), fp32 only.
TEST_P(PoolTest, SegmentMeanMatchesReference) {
  if (dtype() != rt::DType::F32) GTEST_SKIP() << "segment_mean is fp32 only";
  const uint32_t cols = 67, rows = 60;
  const std::vector<float> segments{0, 1, 1, 40, 41, 2, 43, 17};  // rows 0..59
  const auto x = random_values(size_t(rows) * cols, 3, -4, 4);
  const auto w = random_values(rows, 4, 0, 50);
  auto in = tensor(x, {rows, cols}, "in"), seg = tensor(segments, {4, 2}, "segments"), tw = tensor(w, {rows}, "w");
  auto out = zeros({4, cols});
  rt::Stream s(device(), stream_options());
  rt::ops::segment_mean(s, in, seg, tw, out, 4, rows, cols, 0.01f);
  s.run();
  std::vector<double> want(4 * cols, 0.0);
  for (uint32_t b = 0; b < 4; ++b)
    for (uint32_t r = uint32_t(segments[2 * b]); r < uint32_t(segments[2 * b] + segments[2 * b + 1]); ++r)
      for (uint32_t c = 0; c < cols; ++c) want[b * cols + c] += 0.01 * double(w[r]) * double(x[size_t(r) * cols + c]);
  expect_close(out.download(), want, 1e-4, "segment_mean");
}

TEST_P(PoolTest, RejectsBadArguments) {
  auto in = zeros({1, 4, 4, 2}, "in");
  auto out = zeros({1, 2, 2, 2});
  rt::Stream s(device(), stream_options());
  EXPECT_THROW(rt::ops::maxpool2d(s, in, out, {1, 4, 4, 2, 3, 2, 2}), rt::Error);  // pad > kernel / 2
  EXPECT_THROW(rt::ops::maxpool2d(s, in, out, {1, 4, 4, 2, 3, 0, 1}), rt::Error);  // stride 0
  EXPECT_THROW(rt::ops::maxpool2d(s, in, out, {1, 4, 4, 2, 7, 1, 1}), rt::Error);  // window too big
  EXPECT_THROW(rt::ops::maxpool2d(s, in, out, {1, 4, 4, 2, 2, 1, 0}), rt::Error);  // out has 8, needs 18
  EXPECT_THROW(rt::ops::mean_rows(s, in, out, 1, 4, 3), rt::Error);                // in has 32, needs 12
  EXPECT_THROW(rt::ops::mean_rows(s, in, out, 0, 4, 8), rt::Error);
  EXPECT_EQ(s.dispatch_count(), 0u);
}

INSTANTIATE_TEST_SUITE_P(Configs, PoolTest, ::testing::ValuesIn(all_configs()), config_name);

}  // namespace
}  // namespace odam::test
