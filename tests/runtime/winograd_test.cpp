// Winograd F(2x2, 3x3), F(4x4, 3x3) and F(6x6, 3x3) convolution (runtime/ops/winograd.h) against a direct
// double-precision convolution written here, over both tiers and shape paths, dilations 1, 2
// and 4, sizes that are not multiples of the tile, batch 2, bias, residual and relu; with the
// error of the transform stated and bounded per output element (see error_bound below).
#include <array>
#include <cmath>
#include <cstdlib>
#include <functional>

#include "runtime/error.h"
#include "runtime/ops/winograd.h"
#include "tests/support/vulkan_test.h"

namespace odam::test {
namespace {

using rt::ops::BLayout;

// The transform matrices, transcribed from Lavin & Gray ("Fast Algorithms for Convolutional
// Neural Networks", 2016; F(6,3) at the points 0, 1, -1, 2, -2, 1/2, -1/2 and infinity, the
// Toom-Cook construction's) independently of the code under test, as 8x8 arrays (alpha <= 8).
struct Transform {
  uint32_t m, alpha;
  double at[6][8];  // A^T: m x alpha
  double g[8][3];   // G: alpha x 3
  double bt[8][8];  // B^T: alpha x alpha
};
const Transform kF2 = {2,
                       4,
                       {{1, 1, 1, 0}, {0, 1, -1, -1}},
                       {{1, 0, 0}, {0.5, 0.5, 0.5}, {0.5, -0.5, 0.5}, {0, 0, 1}},
                       {{1, 0, -1, 0}, {0, 1, 1, 0}, {0, -1, 1, 0}, {0, 1, 0, -1}}};
const Transform kF4 = {4,
                       6,
                       {{1, 1, 1, 1, 1, 0}, {0, 1, -1, 2, -2, 0}, {0, 1, 1, 4, 4, 0}, {0, 1, -1, 8, -8, 1}},
                       {{1.0 / 4, 0, 0},
                        {-1.0 / 6, -1.0 / 6, -1.0 / 6},
                        {-1.0 / 6, 1.0 / 6, -1.0 / 6},
                        {1.0 / 24, 1.0 / 12, 1.0 / 6},
                        {1.0 / 24, -1.0 / 12, 1.0 / 6},
                        {0, 0, 1}},
                       {{4, 0, -5, 0, 1, 0},
                        {0, -4, -4, 1, 1, 0},
                        {0, 4, -4, -1, 1, 0},
                        {0, -2, -1, 2, 1, 0},
                        {0, 2, -1, -2, 1, 0},
                        {0, 4, 0, -5, 0, 1}}};
const Transform kF6 = {6,
                       8,
                       {{1, 1, 1, 1, 1, 1, 1, 0},
                        {0, 1, -1, 2, -2, 0.5, -0.5, 0},
                        {0, 1, 1, 4, 4, 0.25, 0.25, 0},
                        {0, 1, -1, 8, -8, 0.125, -0.125, 0},
                        {0, 1, 1, 16, 16, 0.0625, 0.0625, 0},
                        {0, 1, -1, 32, -32, 0.03125, -0.03125, 1}},
                       {{1, 0, 0},
                        {-2.0 / 9, -2.0 / 9, -2.0 / 9},
                        {-2.0 / 9, 2.0 / 9, -2.0 / 9},
                        {1.0 / 90, 1.0 / 45, 2.0 / 45},
                        {1.0 / 90, -1.0 / 45, 2.0 / 45},
                        {32.0 / 45, 16.0 / 45, 8.0 / 45},
                        {32.0 / 45, -16.0 / 45, 8.0 / 45},
                        {0, 0, 1}},
                       {{1, 0, -21.0 / 4, 0, 21.0 / 4, 0, -1, 0},
                        {0, 1, 1, -17.0 / 4, -17.0 / 4, 1, 1, 0},
                        {0, -1, 1, 17.0 / 4, -17.0 / 4, -1, 1, 0},
                        {0, 0.5, 0.25, -5.0 / 2, -5.0 / 4, 2, 1, 0},
                        {0, -0.5, 0.25, 5.0 / 2, -5.0 / 4, -2, 1, 0},
                        {0, 2, 4, -5.0 / 2, -5, 0.5, 1, 0},
                        {0, -2, 4, 5.0 / 2, -5, -0.5, 1, 0},
                        {0, -1, 0, 21.0 / 4, 0, -21.0 / 4, 0, 1}}};
const Transform& transform(uint32_t m) { return m == 2 ? kF2 : m == 4 ? kF4 : kF6; }

// gamma1(i, p, l) = sum_xi |A^T[i][xi]| |G[xi][p]| |B^T[xi][l]|: how much tap p and window
// pixel l can contribute, in absolute value, to output i of a 1D tile. In exact arithmetic
// sum_xi A^T G B^T is 1 where l = i + p and 0 elsewhere (the direct convolution); in absolute
// value it is up to 14.3 for F(6,3), 10.7 for F(4,3) and 2 for F(2,3), and nonzero off that
// diagonal too.
double gamma1(const Transform& t, uint32_t i, uint32_t p, uint32_t l) {
  double s = 0;
  for (uint32_t xi = 0; xi < t.alpha; ++xi) s += std::abs(t.at[i][xi] * t.g[xi][p] * t.bt[xi][l]);
  return s;
}

struct Problem {
  uint32_t batch = 1, h = 0, w = 0, cin = 0, cout = 0, pad = 1, dil = 1;
  bool bias = false, residual = false, relu = false;
  uint32_t oh() const { return h + 2 * pad - 2 * dil; }
  uint32_t ow() const { return w + 2 * pad - 2 * dil; }
};

// The direct convolution in double, NHWC, weights [cout][3][3][cin].
std::vector<double> direct(const Problem& p, const std::vector<float>& x, const std::vector<float>& wt,
                           const std::vector<float>& b, const std::vector<float>& r) {
  std::vector<double> y(size_t(p.batch) * p.oh() * p.ow() * p.cout);
  for (uint32_t n = 0; n < p.batch; ++n)
    for (uint32_t oy = 0; oy < p.oh(); ++oy)
      for (uint32_t ox = 0; ox < p.ow(); ++ox)
        for (uint32_t o = 0; o < p.cout; ++o) {
          double acc = 0;
          for (uint32_t ky = 0; ky < 3; ++ky)
            for (uint32_t kx = 0; kx < 3; ++kx) {
              const int iy = int(oy + ky * p.dil) - int(p.pad), ix = int(ox + kx * p.dil) - int(p.pad);
              if (iy < 0 || ix < 0 || iy >= int(p.h) || ix >= int(p.w)) continue;
              for (uint32_t c = 0; c < p.cin; ++c)
                acc += double(wt[((size_t(o) * 3 + ky) * 3 + kx) * p.cin + c]) *
                       x[((size_t(n) * p.h + iy) * p.w + ix) * p.cin + c];
            }
          const size_t at = ((size_t(n) * p.oh() + oy) * p.ow() + ox) * p.cout + o;
          if (p.bias) acc += b[o];
          if (p.residual) acc += r[at];
          y[at] = p.relu ? std::max(acc, 0.0) : acc;
        }
  return y;
}

// The error bound of every output element, derived for fp32 arithmetic (unit roundoff u = 2^-24).
//
// Output (i, j) of a tile is a sum over paths: tap (p, q) of each channel's 3x3 weights g, times
// pixel (l, k) of its ALPHA x ALPHA input window d, times the coefficient
//   A^T[i][xi] A^T[j][eta] G[xi][p] G[eta][q] B^T[xi][l] B^T[eta][k],
// summed over (xi, eta) and the channels. Along any one path the computed value picks up at most
//   2 ALPHA  roundings in the input transform (rows, then columns: a sum of <= ALPHA terms each,
//            every input used once with its B^T coefficient, winograd_input.comp),
//   1        rounding of U = G g G^T (computed in double, rounded once to fp32),
//   K        in the gemm (a product and K - 1 additions, K = cin padded to 4; the padding adds 0),
//   2 ALPHA  in the output transform (as the input transform),
//   2        adding the bias and the residual,
// so n = K + 4 ALPHA + 3 in all, and each path's relative error is at most gamma_n = n u / (1 - n u)
// (Higham, Accuracy and Stability of Numerical Algorithms, lemma 3.1; FMA or another summation
// order only removes roundings). Hence
//   |computed - exact| <= gamma_n (E + |bias| + |residual|),
//   E = sum_c sum_{p,q,l,k} gamma1(i, p, l) gamma1(j, q, k) |g_c[p][q]| |d_c[l][k]|,
// and relu, being 1-Lipschitz, keeps it. E is the transform's amplification of the direct
// convolution's sum_c sum_{p,q} |g_c[p][q]| |x| (which it equals with gamma1 replaced by the
// diagonal): summed over a 1D window, gamma1 weighs up to 67.7 against the direct 3 for F(6,3)
// and 48 for F(4,3) (at the tile's last output), 8 for F(2,3), so F(6,3)'s bound is up to
// 22.6^2 = 509 times the direct convolution's, F(4,3)'s 16^2 = 256 times the direct
// convolution's at the same n, F(2,3)'s 7.1 times.
//
// The tiling is the one winograd.glsl documents: output row oy lies in tile row ty with
// oy0 = (ty / dil) * m * dil + ty % dil, at position i = (oy - oy0) / dil, and that tile reads input
// rows oy0 - pad + dil * l (l < ALPHA). Outputs past the map still fill their tile.
std::vector<double> error_bound(const Problem& p, uint32_t m, const std::vector<float>& x, const std::vector<float>& wt,
                                const std::vector<float>& b, const std::vector<float>& r) {
  const Transform& t = transform(m);
  const uint32_t span = m * p.dil, K = (p.cin + 3) / 4 * 4, n = K + 4 * t.alpha + 3;
  const double u = std::ldexp(1.0, -24), gamma_n = n * u / (1 - n * u);
  double g1[6][3][8];
  for (uint32_t i = 0; i < m; ++i)
    for (uint32_t q = 0; q < 3; ++q)
      for (uint32_t l = 0; l < t.alpha; ++l) g1[i][q][l] = gamma1(t, i, q, l);
  std::vector<double> bound(size_t(p.batch) * p.oh() * p.ow() * p.cout);
  for (uint32_t nb = 0; nb < p.batch; ++nb)
    for (uint32_t oy = 0; oy < p.oh(); ++oy)
      for (uint32_t ox = 0; ox < p.ow(); ++ox) {
        const uint32_t oy0 = oy / span * span + oy % p.dil, ox0 = ox / span * span + ox % p.dil;
        const uint32_t i = (oy - oy0) / p.dil, j = (ox - ox0) / p.dil;
        for (uint32_t o = 0; o < p.cout; ++o) {
          double e = 0;
          for (uint32_t l = 0; l < t.alpha; ++l)
            for (uint32_t k = 0; k < t.alpha; ++k) {
              const int iy = int(oy0 + l * p.dil) - int(p.pad), ix = int(ox0 + k * p.dil) - int(p.pad);
              if (iy < 0 || ix < 0 || iy >= int(p.h) || ix >= int(p.w)) continue;
              for (uint32_t py = 0; py < 3; ++py)
                for (uint32_t px = 0; px < 3; ++px) {
                  const double coef = g1[i][py][l] * g1[j][px][k];
                  if (coef == 0) continue;
                  double s = 0;
                  for (uint32_t c = 0; c < p.cin; ++c)
                    s += std::abs(double(wt[((size_t(o) * 3 + py) * 3 + px) * p.cin + c]) *
                                  x[((size_t(nb) * p.h + iy) * p.w + ix) * p.cin + c]);
                  e += coef * s;
                }
            }
          const size_t at = ((size_t(nb) * p.oh() + oy) * p.ow() + ox) * p.cout + o;
          if (p.bias) e += std::abs(b[o]);
          if (p.residual) e += std::abs(r[at]);
          bound[at] = gamma_n * e;
        }
      }
  return bound;
}

class WinogradTest : public KernelTest {
 protected:
  void SetUp() override {
    KernelTest::SetUp();
    if (!IsSkipped() && dtype() != rt::DType::F32) GTEST_SKIP() << "Winograd runs on fp32 storage only";
  }

  // Runs conv2d_winograd on `p` and checks every element against the direct convolution within
  // its bound; returns the largest error relative to the output's magnitude, for the record.
  // With max_scratch > 0 the scratch holds only that many elements, so the convolution runs in bands.
  double check(const Problem& p, uint32_t m, BLayout layout, uint32_t seed, bool accumulate = false,
               int64_t max_scratch = 0) {
    const size_t n_in = size_t(p.batch) * p.h * p.w * p.cin, n_out = size_t(p.batch) * p.oh() * p.ow() * p.cout;
    const auto x = random_values(n_in, seed), wt = random_values(size_t(p.cout) * 9 * p.cin, seed + 1);
    const auto b = random_values(p.cout, seed + 2), r = random_values(n_out, seed + 3);
    const rt::ops::Conv2dShape c{p.batch, p.h, p.w, p.cin, p.cout, 3, 3, 1, p.pad, p.dil};
    const rt::ops::WinogradTiling tiling = rt::ops::winograd_tiling(c, m, max_scratch);
    auto tx = tensor(x, {p.batch, p.h, p.w, p.cin}, "x");
    const auto u = rt::ops::winograd_weights(wt, p.cout, p.cin, m, layout);
    auto tu = tensor(u, {int64_t(u.size())}, "u");
    auto tb = tensor(b, {p.cout}, "bias");
    auto tr = tensor(r, {int64_t(n_out)}, "residual");
    auto tv = zeros({tiling.v_numel}, "v");
    auto tm = zeros({tiling.m_numel}, "m");
    auto out = accumulate ? tensor(r, {int64_t(n_out)}, "out") : zeros({int64_t(n_out)}, "out");
    const rt::Tensor* res = p.residual ? (accumulate ? &out : &tr) : nullptr;
    rt::Stream s(device(), stream_options());
    rt::ops::conv2d_winograd(s, tx, tu, tv, tm, out, c, m, {p.bias ? &tb : nullptr, res, p.relu}, "wino", layout);
    s.run();
    const auto got = out.download();
    const auto want = direct(p, x, wt, b, r);
    const auto bound = error_bound(p, m, x, wt, b, r);
    const std::string what = "F(" + std::to_string(m) + ",3) " + std::to_string(p.h) + "x" + std::to_string(p.w) +
                             " cin " + std::to_string(p.cin) + " cout " + std::to_string(p.cout) + " pad " +
                             std::to_string(p.pad) + " dil " + std::to_string(p.dil) + " batch " +
                             std::to_string(p.batch) + (layout == BLayout::Packed4 ? " packed" : " nk") +
                             (tiling.bands > 1 ? " in " + std::to_string(tiling.bands) + " bands" : "");
    EXPECT_EQ(got.size(), want.size()) << what;
    size_t failures = 0;
    double worst = 0;  // the largest error as a fraction of its bound
    for (size_t e = 0; e < std::min(got.size(), want.size()); ++e) {
      const double err = std::abs(double(got[e]) - want[e]);
      if (!(err <= bound[e]) && failures++ < 5)
        ADD_FAILURE() << what << ": element " << e << " is " << got[e] << ", expected " << want[e] << " (error " << err
                      << ", bound " << bound[e] << ")";
      if (bound[e] > 0) worst = std::max(worst, err / bound[e]);
    }
    EXPECT_EQ(failures, 0u) << what << ": elements outside the Winograd error bound";
    const double rel = relative_max_error(got, want);
    RecordProperty("F" + std::to_string(m) + "_" + std::to_string(seed), std::to_string(rel));
    std::printf("  %s: max error %.2e of the output's magnitude, %.3f of its bound at worst\n", what.c_str(), rel,
                worst);
    return rel;
  }
};

// {h, w, cin, cout, pad, dil}: sizes that are no multiple of the tile, an exact multiple, cin and
// cout not multiples of 4 (scalar channel loads and stores), no padding, "same" padding at
// dilations 2 and 4 (DC5's layer4 is 3x3 d2 p2), padding other than the dilation, and an output
// smaller than one dilated tile. One test per tile, so ctest can run them side by side.
void odd_sizes(const std::function<double(const Problem&, BLayout, uint32_t)>& check) {
  const uint32_t cases[][6] = {{9, 11, 8, 12, 1, 1},  {8, 8, 4, 4, 1, 1},   {13, 10, 5, 6, 1, 1},
                               {7, 9, 8, 8, 0, 1},    {10, 9, 8, 13, 2, 2}, {8, 11, 5, 6, 2, 2},
                               {17, 15, 12, 8, 4, 4}, {11, 7, 4, 8, 1, 2},  {6, 5, 4, 3, 4, 4}};
  uint32_t seed = 10;
  for (const auto& c : cases) {
    Problem p;
    p.h = c[0], p.w = c[1], p.cin = c[2], p.cout = c[3], p.pad = c[4], p.dil = c[5];
    check(p, BLayout::Packed4, seed += 4);
    p.bias = true;
    check(p, BLayout::NK, seed += 4);
  }
}

TEST_P(WinogradTest, OddSizesPaddingAndDilationF2) {
  odd_sizes([&](const Problem& p, BLayout layout, uint32_t seed) { return check(p, 2, layout, seed); });
}

TEST_P(WinogradTest, OddSizesPaddingAndDilationF4) {
  odd_sizes([&](const Problem& p, BLayout layout, uint32_t seed) { return check(p, 4, layout, seed + 1000); });
}

TEST_P(WinogradTest, OddSizesPaddingAndDilationF6) {
  odd_sizes([&](const Problem& p, BLayout layout, uint32_t seed) { return check(p, 6, layout, seed + 2000); });
}

TEST_P(WinogradTest, BatchBiasResidualRelu) {
  for (uint32_t m : {2u, 4u, 6u})
    for (uint32_t dil : {1u, 2u}) {
      Problem p;
      p.batch = 2, p.h = 9, p.w = 10, p.cin = 16, p.cout = 20, p.pad = dil, p.dil = dil;
      p.bias = p.residual = p.relu = true;
      check(p, m, BLayout::Packed4, 100 + 10 * m + dil);
      // The residual is the output itself, as the networks accumulate into the identity.
      check(p, m, BLayout::NK, 200 + 10 * m + dil, true);
    }
}

TEST_P(WinogradTest, BandsOfTileRowsShareOneScratch) {
  // Scratch for one, two or three tile rows of both images: the bands' tiles must land on the
  // right rows of the right image, the last band's rows past the map must write nothing, and the
  // residual accumulated in place must be added once.
  for (uint32_t m : {2u, 4u, 6u})
    for (uint32_t dil : {1u, 2u})
      for (uint32_t rows : {1u, 2u, 3u}) {
        Problem p;
        p.batch = 2, p.h = 17, p.w = 10, p.cin = 8, p.cout = 6, p.pad = dil, p.dil = dil;
        p.bias = p.residual = p.relu = true;
        const rt::ops::Conv2dShape c{p.batch, p.h, p.w, p.cin, p.cout, 3, 3, 1, p.pad, p.dil};
        const rt::ops::WinogradTiling whole = rt::ops::winograd_tiling(c, m);
        const int64_t per_row = whole.v_numel / whole.tiles_y;  // cin4 = 8 >= cout4, so V is the larger
        const rt::ops::WinogradTiling t = rt::ops::winograd_tiling(c, m, rows * per_row);
        EXPECT_EQ(t.bands, (whole.tiles_y + rows - 1) / rows) << "F(" << m << ",3) dil " << dil << " rows " << rows;
        EXPECT_LE(t.v_numel, rows * per_row);
        EXPECT_GE(int64_t(t.bands) * t.band_rows, int64_t(whole.tiles_y));
        check(p, m, BLayout::Packed4, 400 + 10 * m + dil + 100 * rows, rows == 2, rows * per_row);
      }
}

TEST_P(WinogradTest, WideReductionAsInTheBackbone) {
  // 256 input channels (layer3's width): the gemm's share of the bound grows with K.
  for (uint32_t m : {2u, 4u, 6u})
    for (uint32_t dil : {1u, 2u}) {
      Problem p;
      p.h = 10, p.w = 11, p.cin = 256, p.cout = 12, p.pad = dil, p.dil = dil, p.bias = p.relu = true;
      check(p, m, BLayout::Packed4, 300 + 10 * m + dil);
    }
}

TEST_P(WinogradTest, RejectsWhatItCannotCompute) {
  const rt::ops::Conv2dShape strided{1, 8, 8, 4, 4, 3, 3, 2, 1};
  auto x = zeros({1, 8, 8, 4}, "x"), u = zeros({36 * 16}, "u"), v = zeros({1 << 14}, "v"), mm = zeros({1 << 14}, "m"),
       out = zeros({1, 4, 4, 4}, "out");
  rt::Stream s(device(), stream_options());
  EXPECT_THROW(rt::ops::conv2d_winograd(s, x, u, v, mm, out, strided, 4), rt::Error);
  const rt::ops::Conv2dShape ok{1, 8, 8, 4, 4, 3, 3, 1, 1};
  EXPECT_THROW(rt::ops::conv2d_winograd(s, x, u, v, mm, out, ok, 3), rt::Error);  // no such tile
  auto small = zeros({4}, "v");
  EXPECT_THROW(rt::ops::conv2d_winograd(s, x, u, small, mm, out, ok, 4), rt::Error);
}

TEST_P(WinogradTest, AutoPicksF4OnTheCpuTierOnly) {
  using rt::ops::ConvAlgorithm;
  const bool cpu = device().tier() == rt::Tier::CpuDriver;
  EXPECT_EQ(rt::ops::resolve_conv_algorithm(device(), ConvAlgorithm::Auto, 3, 3, 1),
            cpu ? ConvAlgorithm::Winograd4 : ConvAlgorithm::ImplicitGemm);
  EXPECT_EQ(rt::ops::resolve_conv_algorithm(device(), ConvAlgorithm::Winograd2, 3, 3, 1), ConvAlgorithm::Winograd2);
  EXPECT_EQ(rt::ops::resolve_conv_algorithm(device(), ConvAlgorithm::ImplicitGemm, 3, 3, 1),
            ConvAlgorithm::ImplicitGemm);
  // Where Winograd does not apply, or the weights are fp16, even a forced Winograd is the gemm.
  EXPECT_EQ(rt::ops::resolve_conv_algorithm(device(), ConvAlgorithm::Winograd4, 3, 3, 2), ConvAlgorithm::ImplicitGemm);
  EXPECT_EQ(rt::ops::resolve_conv_algorithm(device(), ConvAlgorithm::Winograd4, 1, 1, 1), ConvAlgorithm::ImplicitGemm);
  EXPECT_EQ(rt::ops::resolve_conv_algorithm(device(), ConvAlgorithm::Auto, 3, 3, 1, rt::DType::F16),
            ConvAlgorithm::ImplicitGemm);
}

INSTANTIATE_TEST_SUITE_P(Configs, WinogradTest, ::testing::ValuesIn(fp32_configs()), config_name);

// The transform matrices of the test are a Winograd triple, and winograd_weights is G g G^T
// with them (up to its one fp32 rounding), in both layouts.
TEST(WinogradWeights, AreGgGtOfTheTestsMatrices) {
  for (uint32_t m : {2u, 4u, 6u}) {
    const Transform& t = transform(m);
    const auto g = random_values(9, 7), d = random_values(t.alpha * t.alpha, 8);
    for (uint32_t i = 0; i < m; ++i)  // 2D: A^T [(G g G^T) . (B^T d B)] A against the direct sum
      for (uint32_t j = 0; j < m; ++j) {
        double y = 0, want = 0;
        for (uint32_t xi = 0; xi < t.alpha; ++xi)
          for (uint32_t eta = 0; eta < t.alpha; ++eta) {
            double uu = 0, vv = 0;
            for (uint32_t p = 0; p < 3; ++p)
              for (uint32_t q = 0; q < 3; ++q) uu += t.g[xi][p] * g[p * 3 + q] * t.g[eta][q];
            for (uint32_t l = 0; l < t.alpha; ++l)
              for (uint32_t k = 0; k < t.alpha; ++k) vv += t.bt[xi][l] * d[l * t.alpha + k] * t.bt[eta][k];
            y += t.at[i][xi] * t.at[j][eta] * uu * vv;
          }
        for (uint32_t p = 0; p < 3; ++p)
          for (uint32_t q = 0; q < 3; ++q) want += double(g[p * 3 + q]) * d[(i + p) * t.alpha + j + q];
        EXPECT_NEAR(y, want, 1e-12) << "F(" << m << ",3) output " << i << "," << j;
      }

    const uint32_t cout = 5, cin = 3, cin4 = 4;
    const auto w = random_values(cout * 9 * cin, 9);
    const auto nk = rt::ops::winograd_weights(w, cout, cin, m, BLayout::NK);
    const auto packed = rt::ops::winograd_weights(w, cout, cin, m, BLayout::Packed4);
    ASSERT_EQ(nk.size(), size_t(t.alpha * t.alpha) * cout * cin4);
    ASSERT_EQ(packed.size(), size_t(t.alpha * t.alpha) * 8 * cin4);
    for (uint32_t xi = 0; xi < t.alpha; ++xi)
      for (uint32_t eta = 0; eta < t.alpha; ++eta)
        for (uint32_t o = 0; o < cout; ++o)
          for (uint32_t c = 0; c < cin4; ++c) {
            double want = 0;
            for (uint32_t p = 0; c < cin && p < 3; ++p)
              for (uint32_t q = 0; q < 3; ++q) want += t.g[xi][p] * w[((o * 3 + p) * 3 + q) * cin + c] * t.g[eta][q];
            const size_t b = xi * t.alpha + eta;
            const float got_nk = nk[(b * cout + o) * cin4 + c];
            const float got_packed = packed[b * 8 * cin4 + ((o / 4) * cin4 + c) * 4 + o % 4];
            EXPECT_EQ(got_nk, static_cast<float>(want)) << "U[" << b << "][" << o << "][" << c << "]";
            EXPECT_EQ(got_packed, got_nk);
          }
  }
  EXPECT_THROW(rt::ops::winograd_weights(std::vector<float>(10), 1, 1, 4, BLayout::NK), rt::Error);
  EXPECT_THROW(rt::ops::winograd_weights(std::vector<float>(9), 1, 1, 3, BLayout::NK), rt::Error);
  EXPECT_THROW(rt::ops::winograd_weights(std::vector<float>(9), 1, 1, 8, BLayout::NK), rt::Error);
}

TEST(WinogradChoice, NamesAndApplicability) {
  EXPECT_TRUE(rt::ops::winograd_applies(3, 3, 1));
  EXPECT_FALSE(rt::ops::winograd_applies(3, 3, 2));
  EXPECT_FALSE(rt::ops::winograd_applies(1, 1, 1));
  EXPECT_FALSE(rt::ops::winograd_applies(7, 7, 1));
  for (auto a : {rt::ops::ConvAlgorithm::Auto, rt::ops::ConvAlgorithm::ImplicitGemm, rt::ops::ConvAlgorithm::Winograd2,
                 rt::ops::ConvAlgorithm::Winograd4, rt::ops::ConvAlgorithm::Winograd6})
    EXPECT_EQ(rt::ops::parse_conv_algorithm(rt::ops::conv_algorithm_name(a)), a);
  EXPECT_THROW(rt::ops::parse_conv_algorithm("fft"), rt::Error);
  EXPECT_EQ(rt::ops::winograd_tile(rt::ops::ConvAlgorithm::Winograd2), 2u);
  EXPECT_EQ(rt::ops::winograd_tile(rt::ops::ConvAlgorithm::Winograd6), 6u);
  EXPECT_EQ(rt::ops::winograd_tile(rt::ops::ConvAlgorithm::ImplicitGemm), 0u);
}

}  // namespace
}  // namespace odam::test
