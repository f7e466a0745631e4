// Positional encodings against the double reference, over tiers and shape paths (fp32 only),
// plus hand-checked values of the reference itself.
#include <cmath>

#include "reference/posenc.h"
#include "runtime/error.h"
#include "runtime/ops/posenc.h"
#include "tests/support/vulkan_test.h"

namespace odam::test {
namespace {

constexpr double kScale = 6.283185307179586f;  // DETR's 2 pi as the device stores it, in fp32
constexpr double kEps = 1e-6;                  // DETR's normalisation epsilon
constexpr double kTol = 1e-6;                  // elementwise fp32

// sin's absolute error grows with its argument, so large angles get a bound of their own:
// 1e-6 plus 16 units of |angle| 2^-24. Rounding angle = embed * frequency to fp32 costs half an
// ulp (up to 2^-24 |angle|), as in PyTorch's fp32; exp2 in the frequency costs a few ulps more
// (Vulkan allows 3 + 2|x|; lavapipe measured up to 7 units in all).
double large_angle_tolerance(double angle) { return kTol + std::ldexp(std::abs(angle), -20); }

std::vector<double> reference(const rt::ops::SinePosition2d& p) {
  return ref::sine_position_2d(p.height, p.width, p.valid_height ? p.valid_height : p.height,
                               p.valid_width ? p.valid_width : p.width, p.features, p.temperature, p.normalize,
                               p.scale);
}

std::string shape_name(const rt::ops::SinePosition2d& p) {
  return std::to_string(p.height) + "x" + std::to_string(p.width) + " valid " + std::to_string(p.valid_height) + "x" +
         std::to_string(p.valid_width) + " f" + std::to_string(p.features) + (p.normalize ? " normalized" : "");
}

// Index of channel ch of token (y, x) in a [h * w, 2 * features] encoding.
size_t at(const rt::ops::SinePosition2d& p, uint32_t y, uint32_t x, uint32_t ch) {
  return (size_t(y) * p.width + x) * 2 * p.features + ch;
}

class PosencTest : public KernelTest {
 protected:
  std::vector<float> encode_2d(const rt::ops::SinePosition2d& p) {
    auto out = zeros({int64_t(p.height) * p.width, 2 * int64_t(p.features)});
    rt::Stream s(device(), stream_options());
    rt::ops::sine_position_2d(s, out, p);
    s.run();
    return out.download();
  }
  std::vector<float> encode_1d(const std::vector<float>& positions, uint32_t dim) {
    const auto count = static_cast<uint32_t>(positions.size());
    auto pos = tensor(positions, {count}, "positions");
    auto out = zeros({count, dim});
    rt::Stream s(device(), stream_options());
    rt::ops::sinusoidal_1d(s, pos, out, count, dim);
    s.run();
    return out.download();
  }
};

TEST_P(PosencTest, Sine2dHandChecked) {
  // A 2x3 map, 4 features per axis: y_embed = [[1,1,1],[2,2,2]], x_embed = [[1,2,3],[1,2,3]],
  // dim_t = [1, 1, 100, 100].
  rt::ops::SinePosition2d p{2, 3, 0, 0, 4, 10000.f, false};
  auto want = reference(p);
  const double raw[][8] = {
      {std::sin(1.0), std::cos(1.0), std::sin(0.01), std::cos(0.01), std::sin(2.0), std::cos(2.0), std::sin(0.02),
       std::cos(0.02)},  // token (0, 1)
      {std::sin(2.0), std::cos(2.0), std::sin(0.02), std::cos(0.02), std::sin(3.0), std::cos(3.0), std::sin(0.03),
       std::cos(0.03)},  // token (1, 2)
  };
  for (uint32_t ch = 0; ch < 8; ++ch) {
    EXPECT_NEAR(want[at(p, 0, 1, ch)], raw[0][ch], 1e-12) << ch;
    EXPECT_NEAR(want[at(p, 1, 2, ch)], raw[1][ch], 1e-12) << ch;
  }
  expect_close(encode_2d(p), want, kTol, "2x3 raw");

  // Normalised: y by its column's last value 2, x by its row's last value 3.
  p.normalize = true;
  want = reference(p);
  EXPECT_NEAR(want[at(p, 0, 2, 1)], -1.0, 1e-11);  // cos(pi (1 - 5e-7))
  EXPECT_NEAR(want[at(p, 1, 0, 0)], std::sin(2 / (2 + kEps) * kScale), 1e-12);
  EXPECT_NEAR(want[at(p, 1, 0, 4)], std::sin(1 / (3 + kEps) * kScale), 1e-12);
  EXPECT_NEAR(want[at(p, 0, 1, 4)], std::sin(2 / (3 + kEps) * kScale), 1e-12);
  EXPECT_NEAR(want[at(p, 0, 1, 6)], std::sin(2 / (3 + kEps) * kScale / 100), 1e-12);
  expect_close(encode_2d(p), want, kTol, "2x3 normalized");
}

TEST_P(PosencTest, Sine2dPaddedHandChecked) {
  // A 4x5 map whose top-left 3x2 is the image: y_embed stops at 3 below it and is 0 in the
  // padded columns 2..4; x_embed stops at 2 right of it and is 0 in the padded row 3.
  const rt::ops::SinePosition2d p{4, 5, 3, 2, 2};
  const auto want = reference(p);
  const double full_y = 3 / (3 + kEps) * kScale, full_x = 2 / (2 + kEps) * kScale;
  EXPECT_NEAR(want[at(p, 3, 1, 0)], std::sin(full_y), 1e-12);  // in padding, y kept its last count
  EXPECT_NEAR(want[at(p, 3, 1, 2)], 0.0, 1e-15);               // padded row: x_embed 0
  EXPECT_NEAR(want[at(p, 3, 1, 3)], 1.0, 1e-15);
  EXPECT_NEAR(want[at(p, 1, 4, 0)], 0.0, 1e-15);  // padded column: y_embed 0
  EXPECT_NEAR(want[at(p, 1, 4, 1)], 1.0, 1e-15);
  EXPECT_NEAR(want[at(p, 1, 4, 2)], std::sin(full_x), 1e-12);  // x kept its last count 2
  EXPECT_NEAR(want[at(p, 1, 1, 0)], std::sin(2 / (3 + kEps) * kScale), 1e-12);
  EXPECT_NEAR(want[at(p, 0, 0, 3)], std::cos(1 / (2 + kEps) * kScale), 1e-12);
  expect_close(encode_2d(p), want, kTol, shape_name(p));
}

TEST_P(PosencTest, Sine2dMatchesReference) {
  // Not {1, 1, 0, 0, 1} normalised: its only values are sin(2 pi (1 - 1e-6)) ~ -6e-6, no magnitude
  // to measure an fp32 error against.
  const rt::ops::SinePosition2d cases[] = {
      {1, 1, 0, 0, 1, 10000.f, false},
      {1, 1, 0, 0, 2},
      {25, 34, 0, 0, 128},    // DETR on a 1071x800 ScanNet frame
      {25, 34, 20, 29, 128},  // a smaller image of the same batch
      {7, 9, 5, 3, 6, 20.f, true, 1.f},
      {1, 300, 1, 257, 2},
      {13, 1, 4, 1, 10, 100.f, false},
      {5, 6, 0, 0, 3, 10000.f, false},
  };
  for (const auto& p : cases) expect_close(encode_2d(p), reference(p), kTol, shape_name(p));
}

TEST_P(PosencTest, Sine2dRawCountsOfLargeMap) {
  // Without normalisation the angles reach the map size (counts up to 34).
  const rt::ops::SinePosition2d p{25, 34, 21, 0, 128, 10000.f, false};
  const auto got = encode_2d(p);
  const auto want = reference(p);
  for (uint32_t t = 0; t < p.height * p.width; ++t)
    for (uint32_t ch = 0; ch < 2 * p.features; ++ch) {
      const uint32_t j = ch % p.features;
      const double max_angle = p.width * std::pow(double(p.temperature), -2.0 * (j / 2) / p.features);
      const size_t k = size_t(t) * 2 * p.features + ch;
      ASSERT_NEAR(got[k], want[k], large_angle_tolerance(max_angle)) << "token " << t << " channel " << ch;
    }
}

TEST_P(PosencTest, Frames1dHandChecked) {
  // dim 4: the second pair is scaled by 10000^(-2/4) = 0.01.
  const std::vector<float> pos = {0, -1, 1};
  const auto want = ref::sinusoidal_1d(pos, 4);
  const double hand[] = {0,
                         1,
                         0,
                         1,  // position 0: sin 0, cos 0
                         std::sin(-1.0),
                         std::cos(-1.0),
                         std::sin(-0.01),
                         std::cos(-0.01),
                         std::sin(1.0),
                         std::cos(1.0),
                         std::sin(0.01),
                         std::cos(0.01)};
  for (size_t i = 0; i < 12; ++i) EXPECT_NEAR(want[i], hand[i], 1e-12) << i;
  expect_close(encode_1d(pos, 4), want, kTol, "hand");
}

TEST_P(PosencTest, Frames1dMatchesReference) {
  // {count, dim}: ODAM encodes 100-step histories (padding rows at -1) into 256 channels.
  // Positions within [-1, 4] keep |angle| small enough for the elementwise tolerance (see
  // large_angle_tolerance).
  const uint32_t shapes[][2] = {{1, 1}, {100, 256}, {61, 30}, {257, 7}, {3, 2}};
  uint32_t seed = 3;
  for (const auto& sh : shapes) {
    auto pos = random_values(sh[0], seed++, -1, 4);
    for (size_t i = 0; i < pos.size(); i += 3) pos[i] = i % 2 ? -1.0f : std::round(pos[i]);
    expect_close(encode_1d(pos, sh[1]), ref::sinusoidal_1d(pos, sh[1]), kTol,
                 std::to_string(sh[0]) + "x" + std::to_string(sh[1]));
  }
}

TEST_P(PosencTest, Frames1dLargePositions) {
  // Frame ids of a long sequence, integral and not.
  const uint32_t count = 200, dim = 256;
  auto pos = random_values(count, 21, 0, 5000);
  for (size_t i = 0; i < pos.size(); i += 2) pos[i] = std::round(pos[i]);
  const auto got = encode_1d(pos, dim);
  const auto want = ref::sinusoidal_1d(pos, dim);
  for (uint32_t i = 0; i < count; ++i)
    for (uint32_t c = 0; c < dim; ++c) {
      const double angle = pos[i] * std::exp(-std::log(10000.0) * (c & ~1u) / dim);
      const size_t k = size_t(i) * dim + c;
      ASSERT_NEAR(got[k], want[k], large_angle_tolerance(angle)) << "position " << pos[i] << " channel " << c;
    }
}

TEST_P(PosencTest, RejectsBadArguments) {
  auto out = zeros({6, 8});
  auto pos = tensor({0, 1, 2}, {3}, "positions");
  rt::Stream s(device(), stream_options());
  EXPECT_THROW(rt::ops::sine_position_2d(s, out, {2, 3, 0, 0, 3}), rt::Error);  // out has 48, needs 36
  EXPECT_THROW(rt::ops::sine_position_2d(s, out, {2, 3, 3, 0, 4}), rt::Error);  // valid rows > height
  EXPECT_THROW(rt::ops::sine_position_2d(s, out, {2, 3, 0, 0, 4, 0.f}), rt::Error);
  EXPECT_THROW(rt::ops::sinusoidal_1d(s, pos, out, 6, 8), rt::Error);  // 3 positions, expected 6
  EXPECT_THROW(rt::ops::sinusoidal_1d(s, pos, out, 3, 0), rt::Error);
  EXPECT_EQ(s.dispatch_count(), 0u);
}

INSTANTIATE_TEST_SUITE_P(Configs, PosencTest, ::testing::ValuesIn(fp32_configs()), config_name);

}  // namespace
}  // namespace odam::test
