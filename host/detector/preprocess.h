#pragma once
// The detector's input, as in the reference (DETR's transforms): the RGB image resized so that
// its shorter side is S and its longer side at most M (DETR's get_size rule; bilinear,
// cv::INTER_LINEAR, where DETR's torchvision resize uses PIL's bilinear filter), pixel values
// scaled to [0,1] and normalised with the ImageNet mean and std. An image that already has the
// target size is not resampled.
#include <cstdint>
#include <filesystem>
#include <vector>

#include "host/io/image.h"

namespace odam::detector {

struct InputSize {
  uint32_t height = 0, width = 0;
};
// DETR's get_size_with_aspect_ratio: 1296x968 with S 800, M 1333 gives 1071x800 (WxH).
InputSize resized_size(uint32_t height, uint32_t width, uint32_t short_side, uint32_t max_size);

struct NetworkInput {
  uint32_t height = 0, width = 0;  // after resizing
  std::vector<float> nhwc;         // height x width x 4: normalised R, G, B and a zero channel
};

// Throws Error on an empty image or a zero side.
NetworkInput preprocess(const io::RgbImage& image, uint32_t short_side = 800, uint32_t max_size = 1333);

}  // namespace odam::detector
