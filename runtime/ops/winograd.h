#pragma once
// Winograd F(m x m, 3 x 3) convolution (m = 2, 4 or 6) for stride-1 3x3 convolutions, dilated or
// not, over NHWC maps: the weights transformed once on the host (U = G g G^T, in double), then
// three dispatches: the input transform (V = B^T d B per tile and channel), ALPHA^2 batched
// gemms M = V U^T (ops::gemm), and the output transform (Y = A^T M A) with conv2d's fused
// epilogue. See docs/kernels.md ("Winograd") for the tiling, the error bound and when it is used.
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "runtime/ops/conv2d.h"
#include "runtime/ops/matmul.h"

namespace odam::rt::ops {

// How a convolution is computed. Auto: winograd_choice().
enum class ConvAlgorithm { Auto, ImplicitGemm, Winograd2, Winograd4, Winograd6 };

// "auto", "gemm", "winograd2", "winograd4", "winograd6".
const char* conv_algorithm_name(ConvAlgorithm a);
// Parses those names; throws Error on anything else.
ConvAlgorithm parse_conv_algorithm(const std::string& name);
// $ODAM_CONV (one of the names above), Auto when unset or empty; throws Error on a bad value.
ConvAlgorithm conv_algorithm_from_env();

// Whether Winograd F(m, 3) computes this convolution: a 3x3 kernel at stride 1 (any dilation
// and padding).
bool winograd_applies(uint32_t kernel_h, uint32_t kernel_w, uint32_t stride);
// The algorithm `requested` resolves to for a convolution with these parameters, on `device`
// with weights stored as `weight_type`. Auto picks Winograd F(4x4, 3x3) where it applies on the
// cpu tier with fp32 storage and weights (measured faster there; docs/kernels.md), else the
// implicit gemm. A forced Winograd that does not apply falls back to the implicit gemm.
ConvAlgorithm resolve_conv_algorithm(const Device& device, ConvAlgorithm requested, uint32_t kernel_h,
                                     uint32_t kernel_w, uint32_t stride, DType weight_type = DType::F32);
// Output tile side m of a Winograd algorithm (2, 4 or 6); 0 for the implicit gemm.
uint32_t winograd_tile(ConvAlgorithm a);

// U = G g G^T of conv weights `nk` [cout][3][3][cin] (conv2d's BLayout::NK), computed in double
// and rounded once: ALPHA^2 = (m + 2)^2 matrices of cout x cin4 (cin zero-padded to a multiple of
// 4), each laid out as `layout` (NK, or Packed4 as pack_b4 packs it), one after the other.
std::vector<float> winograd_weights(std::span<const float> nk, uint32_t cout, uint32_t cin, uint32_t m, BLayout layout);

// The tiling of a convolution: tiles_y x tiles_x tiles of m x m output pixels per image, computed
// in bands of band_rows tile rows (of every image) that share one scratch.
struct WinogradTiling {
  uint32_t m = 4, alpha = 6, tiles_y = 0, tiles_x = 0;
  uint32_t band_rows = 0, bands = 0;
  uint32_t tiles = 0;   // batch * band_rows * tiles_x: one band's gemm M
  int64_t v_numel = 0;  // one band's input-transform scratch: alpha^2 x tiles x cin4
  int64_t m_numel = 0;  // one band's product scratch: alpha^2 x tiles x cout4
};
// With max_scratch_numel > 0, the bands are as few as keep each scratch within that many
// elements (at least one tile row per band); otherwise one band covers the map.
WinogradTiling winograd_tiling(const Conv2dShape& shape, uint32_t m, int64_t max_scratch_numel = 0);

// out = relu?(conv(input, g) + bias + residual) as conv2d computes it, from u =
// winograd_weights(g, ..., m, u_layout). v and prod are scratch tensors (e.g. short-lived pool
// tensors) of at least one band's v_numel and m_numel elements of a winograd_tiling(shape, m, ...):
// the convolution runs in bands of as many tile rows as both hold, three dispatches a band.
// fp32 storage only. Throws Error unless winograd_applies and the shapes agree.
void conv2d_winograd(Stream& s, const Tensor& input, const Tensor& u, Tensor& v, Tensor& prod, Tensor& out,
                     const Conv2dShape& shape, uint32_t m, const Epilogue& epi = {},
                     const std::string& name = "conv2d_winograd", BLayout u_layout = BLayout::Packed4);

}  // namespace odam::rt::ops
