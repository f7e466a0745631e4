#include "runtime/ops/winograd.h"

#include <algorithm>
#include <array>
#include <cstdlib>
#include <initializer_list>

#include "runtime/error.h"
#include "runtime/ops/gemm.h"
#include "runtime/ops/op_support.h"

namespace odam::rt::ops {

namespace {

constexpr uint32_t F_BIAS = 1, F_RESIDUAL = 2, F_RELU = 4, F_VEC = 8;
constexpr uint32_t kLocal = 64;

// G of F(2, 3) and F(4, 3) (Lavin & Gray, points 0, -1, 1 and 0, -1, 1, -2, 2, and infinity),
// the matrices the shaders' B^T and A^T pair with.
constexpr std::array<std::array<double, 3>, 4> kG2 = {{{1, 0, 0}, {0.5, 0.5, 0.5}, {0.5, -0.5, 0.5}, {0, 0, 1}}};
constexpr std::array<std::array<double, 3>, 6> kG4 = {{{1.0 / 4, 0, 0},
                                                       {-1.0 / 6, -1.0 / 6, -1.0 / 6},
                                                       {-1.0 / 6, 1.0 / 6, -1.0 / 6},
                                                       {1.0 / 24, 1.0 / 12, 1.0 / 6},
                                                       {1.0 / 24, -1.0 / 12, 1.0 / 6},
                                                       {0, 0, 1}}};
// F(6, 3) at points 0, 1, -1, 2, -2, 1/2, -1/2 and infinity.
constexpr std::array<std::array<double, 3>, 8> kG6 = {{{1, 0, 0},
                                                       {-2.0 / 9, -2.0 / 9, -2.0 / 9},
                                                       {-2.0 / 9, 2.0 / 9, -2.0 / 9},
                                                       {1.0 / 90, 1.0 / 45, 2.0 / 45},
                                                       {1.0 / 90, -1.0 / 45, 2.0 / 45},
                                                       {32.0 / 45, 16.0 / 45, 8.0 / 45},
                                                       {32.0 / 45, -16.0 / 45, 8.0 / 45},
                                                       {0, 0, 1}}};

double g_at(uint32_t m, uint32_t row, uint32_t col) {
  return m == 2 ? kG2[row][col] : m == 4 ? kG4[row][col] : kG6[row][col];
}

void expect_tile(uint32_t m, const char* who) {
  if (m != 2 && m != 4 && m != 6)
    throw Error(std::string(who) + ": the Winograd tile must be 2, 4 or 6, got " + std::to_string(m));
}

}  // namespace

const char* conv_algorithm_name(ConvAlgorithm a) {
  switch (a) {
    case ConvAlgorithm::Auto: return "auto";
    case ConvAlgorithm::ImplicitGemm: return "gemm";
    case ConvAlgorithm::Winograd2: return "winograd2";
    case ConvAlgorithm::Winograd4: return "winograd4";
    case ConvAlgorithm::Winograd6: return "winograd6";
  }
  return "?";
}

ConvAlgorithm parse_conv_algorithm(const std::string& name) {
  for (auto a : {ConvAlgorithm::Auto, ConvAlgorithm::ImplicitGemm, ConvAlgorithm::Winograd2, ConvAlgorithm::Winograd4,
                 ConvAlgorithm::Winograd6})
    if (name == conv_algorithm_name(a)) return a;
  throw Error("convolution algorithm '" + name + "', expected auto, gemm, winograd2, winograd4 or winograd6");
}

ConvAlgorithm conv_algorithm_from_env() {
  const char* v = std::getenv("ODAM_CONV");
  if (!v || !*v) return ConvAlgorithm::Auto;
  try {
    return parse_conv_algorithm(v);
  } catch (const Error& e) {
    throw Error(std::string("$ODAM_CONV: ") + e.what());
  }
}

bool winograd_applies(uint32_t kernel_h, uint32_t kernel_w, uint32_t stride) {
  return kernel_h == 3 && kernel_w == 3 && stride == 1;
}

ConvAlgorithm resolve_conv_algorithm(const Device& device, ConvAlgorithm requested, uint32_t kernel_h,
                                     uint32_t kernel_w, uint32_t stride, DType weight_type) {
  const bool fp32 = storage_type(device, true) == DType::F32 && weight_type == DType::F32;
  if (!winograd_applies(kernel_h, kernel_w, stride) || !fp32) return ConvAlgorithm::ImplicitGemm;
  if (requested != ConvAlgorithm::Auto) return requested;
  return device.tier() == Tier::CpuDriver ? ConvAlgorithm::Winograd4 : ConvAlgorithm::ImplicitGemm;
}

uint32_t winograd_tile(ConvAlgorithm a) {
  return a == ConvAlgorithm::Winograd2 ? 2 : a == ConvAlgorithm::Winograd4 ? 4 : a == ConvAlgorithm::Winograd6 ? 6 : 0;
}

std::vector<float> winograd_weights(std::span<const float> nk, uint32_t cout, uint32_t cin, uint32_t m,
                                    BLayout layout) {
  expect_tile(m, "winograd_weights");
  if (nk.size() != size_t(cout) * 9 * cin)
    throw Error("winograd_weights: " + std::to_string(nk.size()) + " values, expected " +
                std::to_string(size_t(cout) * 9 * cin) + " (cout x 3 x 3 x cin)");
  if (layout == BLayout::KN) throw Error("winograd_weights: the layout is NK or Packed4, not KN");
  const uint32_t alpha = m + 2, cin4 = (cin + 3) / 4 * 4;
  const bool packed = layout == BLayout::Packed4;
  const size_t block = size_t(packed ? (cout + 3) / 4 * 4 : cout) * cin4;
  std::vector<float> u(block * alpha * alpha, 0.0f);
  for (uint32_t o = 0; o < cout; ++o)
    for (uint32_t i = 0; i < cin; ++i) {
      double g[3][3], gg[8][3];  // gg = G g
      for (uint32_t y = 0; y < 3; ++y)
        for (uint32_t x = 0; x < 3; ++x) g[y][x] = nk[((size_t(o) * 3 + y) * 3 + x) * cin + i];
      for (uint32_t xi = 0; xi < alpha; ++xi)
        for (uint32_t x = 0; x < 3; ++x)
          gg[xi][x] = g_at(m, xi, 0) * g[0][x] + g_at(m, xi, 1) * g[1][x] + g_at(m, xi, 2) * g[2][x];
      for (uint32_t xi = 0; xi < alpha; ++xi)
        for (uint32_t eta = 0; eta < alpha; ++eta) {
          const double v = gg[xi][0] * g_at(m, eta, 0) + gg[xi][1] * g_at(m, eta, 1) + gg[xi][2] * g_at(m, eta, 2);
          const size_t at = packed ? (size_t(o / 4) * cin4 + i) * 4 + o % 4 : size_t(o) * cin4 + i;
          u[(xi * alpha + eta) * block + at] = static_cast<float>(v);
        }
    }
  return u;
}

namespace {

// The tiling with bands of `band_rows` tile rows (clamped to 1..tiles_y), as equal as they can be.
WinogradTiling banded(WinogradTiling t, const Conv2dShape& c, uint32_t band_rows) {
  band_rows = std::clamp(band_rows, 1u, std::max(t.tiles_y, 1u));
  t.bands = ceil_div(t.tiles_y, band_rows);
  t.band_rows = ceil_div(t.tiles_y, std::max(t.bands, 1u));
  t.tiles = c.batch * t.band_rows * t.tiles_x;
  const int64_t a2 = int64_t(t.alpha) * t.alpha;
  t.v_numel = a2 * t.tiles * ((c.in_channels + 3) / 4 * 4);
  t.m_numel = a2 * t.tiles * ((c.out_channels + 3) / 4 * 4);
  return t;
}

// Scratch elements per tile row of every image: the larger of the input's and the product's.
int64_t scratch_per_row(const WinogradTiling& t, const Conv2dShape& c) {
  const int64_t cmax = std::max((c.in_channels + 3) / 4 * 4, (c.out_channels + 3) / 4 * 4);
  return int64_t(t.alpha) * t.alpha * c.batch * t.tiles_x * cmax;
}

}  // namespace

WinogradTiling winograd_tiling(const Conv2dShape& c, uint32_t m, int64_t max_scratch_numel) {
  expect_tile(m, "winograd_tiling");
  WinogradTiling t;
  t.m = m, t.alpha = m + 2;
  const uint32_t d = std::max(c.dilation, 1u), span = m * d;
  t.tiles_y = d * ceil_div(c.out_height(), span);
  t.tiles_x = d * ceil_div(c.out_width(), span);
  const int64_t per_row = scratch_per_row(t, c);
  const uint32_t rows = max_scratch_numel > 0 && per_row > 0
                            ? uint32_t(std::min<int64_t>(t.tiles_y, max_scratch_numel / per_row))
                            : t.tiles_y;
  return banded(t, c, rows);
}

void conv2d_winograd(Stream& s, const Tensor& input, const Tensor& u, Tensor& v, Tensor& prod, Tensor& out,
                     const Conv2dShape& c, uint32_t m, const Epilogue& epi, const std::string& name, BLayout u_layout) {
  if (c.batch == 0 || c.out_channels == 0) return;
  expect_tile(m, name.c_str());
  if (!winograd_applies(c.kernel_h, c.kernel_w, c.stride))
    throw Error(name + ": Winograd needs a 3x3 kernel at stride 1, got " + std::to_string(c.kernel_h) + "x" +
                std::to_string(c.kernel_w) + " at stride " + std::to_string(c.stride));
  if (c.in_channels == 0 || c.dilation == 0) throw Error(name + ": in_channels and dilation must be at least 1");
  if (c.height + 2 * c.pad < c.span_h() || c.width + 2 * c.pad < c.span_w())
    throw Error(name + ": the kernel is larger than the padded input");
  if (u_layout == BLayout::KN) throw Error(name + ": Winograd weights are NK or Packed4, not KN");
  if (storage_type(s, true) != DType::F32) throw Error(name + ": Winograd runs on fp32 storage only");
  const WinogradTiling whole = winograd_tiling(c, m);
  const uint32_t oh = c.out_height(), ow = c.out_width(), a2 = whole.alpha * whole.alpha;
  const uint32_t cin4 = (c.in_channels + 3) / 4 * 4, cout4 = (c.out_channels + 3) / 4 * 4;
  const int64_t row_tiles = int64_t(a2) * c.batch * whole.tiles_x;  // one tile row of every image
  const int64_t rows =
      std::min({int64_t(whole.tiles_y), v.numel() / (row_tiles * cin4), prod.numel() / (row_tiles * cout4)});
  const bool packed = u_layout == BLayout::Packed4;
  expect_numel(name.c_str(), input, int64_t(c.batch) * c.height * c.width * c.in_channels);
  expect_numel(name.c_str(), u, int64_t(a2) * (packed ? cout4 : c.out_channels) * cin4);
  expect_numel(name.c_str(), out, int64_t(c.batch) * oh * ow * c.out_channels);
  if (rows < 1)
    throw Error(name + ": scratch tensors '" + v.name() + "' and '" + prod.name() + "' need at least " +
                std::to_string(row_tiles * cin4) + " and " + std::to_string(row_tiles * cout4) +
                " elements (one row of tiles)");
  const WinogradTiling t = banded(whole, c, uint32_t(rows));
  for (const Tensor* x : std::initializer_list<const Tensor*>{&input, &u, &v, &prod, &out, epi.bias, epi.residual})
    if (x) expect_dtype("conv2d_winograd", *x, DType::F32);
  if (epi.bias) expect_numel(name.c_str(), *epi.bias, c.out_channels);
  if (epi.residual) expect_numel(name.c_str(), *epi.residual, out.numel());
  if (epi.alpha != 1.0f) throw Error(name + ": Winograd has no alpha in its epilogue");
  if (input.slice().buffer == out.slice().buffer && input.slice().offset == out.slice().offset)
    throw Error(name + ": the output must not alias the input '" + input.name() + "'");

  const bool cpu = s.device().tier() == Tier::CpuDriver;
  auto sc = [&](uint32_t x) { return shape_constant(s, x); };
  // tiles_y is one band's tile rows and ty0 the band's first: every band has as many (the last
  // one's rows past the map write nothing), so all bands share their pipelines.
  struct {
    uint32_t batch, h, w, c, pad, dil, tiles_y, tiles_x, ty0;
  } in_push{c.batch, c.height, c.width, c.in_channels, c.pad, c.dilation, t.band_rows, t.tiles_x, 0},
      out_push{c.batch, oh, ow, c.out_channels, c.pad, c.dilation, t.band_rows, t.tiles_x, 0};
  const BindingKind x4 = cpu ? BindingKind::TexelRGBA32F : BindingKind::Storage;
  const BindingKind x1 = cpu ? BindingKind::TexelR32F : BindingKind::Storage;

  // 1. V[b] (tiles x cin4) = B^T d B.
  const uint32_t in_flags = c.in_channels % 4 == 0 ? F_VEC : 0;
  const Kernel& input_k =
      s.device().pipelines().get({variant(s, "winograd_input"),
                                  {x4, x1, BindingKind::Storage},
                                  sizeof(in_push),
                                  {kLocal, 1, 1},
                                  {m, sc(c.batch), sc(c.height), sc(c.width), sc(c.in_channels), sc(c.pad),
                                   sc(c.dilation), sc(t.band_rows), sc(t.tiles_x), in_flags}});
  // 2. M[b] (tiles x cout4) = V[b] U[b]^T, alpha^2 products in one dispatch.
  GemmShape g;
  g.M = t.tiles, g.N = c.out_channels, g.K = cin4, g.batch = a2;
  g.b_layout = u_layout;
  g.ldc = cout4;
  // 3. Y = A^T M A + bias + residual, relu.
  const uint32_t out_flags = (epi.bias ? F_BIAS : 0) | (epi.residual ? F_RESIDUAL : 0) | (epi.relu ? F_RELU : 0) |
                             (c.out_channels % 4 == 0 ? F_VEC : 0);
  const Kernel& output_k = s.device().pipelines().get({variant(s, "winograd_output"),
                                                       {x4, x1, x1, BindingKind::Storage, BindingKind::Storage, x4, x4},
                                                       sizeof(out_push),
                                                       {kLocal, 1, 1},
                                                       {m, sc(c.batch), sc(oh), sc(ow), sc(c.out_channels), sc(c.pad),
                                                        sc(c.dilation), sc(t.band_rows), sc(t.tiles_x), out_flags}});
  const Tensor& bias = epi.bias ? *epi.bias : prod;
  const Tensor& res = epi.residual ? *epi.residual : prod;
  const Access out_access = epi.residual == &out ? Access::ReadWrite : Access::Write;

  for (uint32_t band = 0; band < t.bands; ++band) {
    const std::string at = t.bands > 1 ? name + ".band" + std::to_string(band) : name;
    in_push.ty0 = out_push.ty0 = band * t.band_rows;
    s.dispatch(input_k, {Arg(input, Access::Read), Arg(input, Access::Read), Arg(v, Access::Write)}, in_push,
               grid_1d(s, int64_t(t.tiles) * (cin4 / 4), kLocal), at + ".input_transform");
    gemm(s, v, u, prod, g, {}, at + ".gemm");
    s.dispatch(output_k,
               {Arg(prod, Access::Read), Arg(bias, Access::Read), Arg(res, Access::Read), Arg(out, out_access),
                Arg(out, out_access), Arg(res, Access::Read), Arg(bias, Access::Read)},
               out_push, grid_1d(s, int64_t(t.tiles) * (cout4 / 4), kLocal), at + ".output_transform");
  }
}

}  // namespace odam::rt::ops
