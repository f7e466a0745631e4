#pragma once
// Sinusoidal positional encodings: DETR's 2D sine encoding of a feature map (with the padded
// region of a batched image) and ODAM's 1D encoding of observation frame ids. fp32 only.
#include <cstdint>
#include <string>

#include "runtime/stream.h"
#include "runtime/tensor.h"

namespace odam::rt::ops {

struct SinePosition2d {
  uint32_t height = 0, width = 0;
  // 0 = whole map; the not-padded region is the top-left valid_height x valid_width rectangle,
  // as in DETR batches.
  uint32_t valid_height = 0, valid_width = 0;
  uint32_t features = 128;  // per axis
  float temperature = 10000.f;
  bool normalize = true;
  float scale = 6.283185307179586f;
};

// out [height * width, 2 * features], token-major (row y * width + x), channels
// [pos_y(features), pos_x(features)] as DETR's PositionEmbeddingSine: the embeddings are the
// cumulative sums of the not-padded mask along y and x (so they stop growing in padding and are
// 0 in fully padded columns and rows), divided by (last value + 1e-6) and multiplied by scale
// when normalizing; channel j of a half is sin(embed / dim_t[j]) for even j, cos for odd j,
// with dim_t[j] = temperature^(2 floor(j / 2) / features).
void sine_position_2d(Stream& s, Tensor& out, const SinePosition2d& p, const std::string& name = "posenc2d");

// out [count, dim]: out[i, 2k] = sin(positions[i] * exp(-ln(10000) 2k / dim)), out[i, 2k + 1] =
// cos of the same. Positions are any float (ODAM pads with -1).
void sinusoidal_1d(Stream& s, const Tensor& positions, Tensor& out, uint32_t count, uint32_t dim,
                   const std::string& name = "posenc1d");

}  // namespace odam::rt::ops
