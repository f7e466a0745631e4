#pragma once
// CPU references, in double precision, for the positional encodings, written straight from
// DETR's PositionEmbeddingSine and ODAM's frame-id encoding.
#include <cstdint>
#include <vector>

namespace odam::ref {

// [height * width, 2 * features], channels [pos_y, pos_x]; the not-padded mask is the top-left
// valid_height x valid_width rectangle (both non-zero here).
std::vector<double> sine_position_2d(uint32_t height, uint32_t width, uint32_t valid_height, uint32_t valid_width,
                                     uint32_t features, double temperature, bool normalize, double scale);

// [positions.size(), dim]: sin on even channels, cos on odd ones.
std::vector<double> sinusoidal_1d(const std::vector<float>& positions, uint32_t dim);

}  // namespace odam::ref
