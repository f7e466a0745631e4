#include "host/detector/preprocess.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "host/core/error.h"
#include "host/io/image.h"

namespace odam::detector {

InputSize resized_size(uint32_t height, uint32_t width, uint32_t short_side, uint32_t max_size) {
  if (height == 0 || width == 0 || short_side == 0)
    throw Error("resize: image " + std::to_string(width) + "x" + std::to_string(height) + " and short side " +
                std::to_string(short_side) + ", expected positive sizes");
  double size = short_side;
  const double lo = std::min(height, width), hi = std::max(height, width);
  // Python's round(): halves to even, as nearbyint in the default rounding mode.
  if (max_size > 0 && hi / lo * size > max_size) size = std::nearbyint(max_size * lo / hi);
  const uint32_t s = uint32_t(size);
  if ((width <= height && width == s) || (height <= width && height == s)) return {height, width};
  if (width < height) return {uint32_t(double(s) * height / width), s};
  return {s, uint32_t(double(s) * width / height)};
}

NetworkInput preprocess(const io::RgbImage& image, uint32_t short_side, uint32_t max_size) {
  if (image.rgb.size() != size_t(image.height) * image.width * 3 || image.rgb.empty())
    throw Error("preprocess: image buffer does not hold height x width x 3 bytes");
  const InputSize size = resized_size(image.height, image.width, short_side, max_size);
  cv::Mat src(int(image.height), int(image.width), CV_8UC3, const_cast<uint8_t*>(image.rgb.data()));
  cv::Mat resized = src;
  if (size.height != image.height || size.width != image.width)
    cv::resize(src, resized, cv::Size(int(size.width), int(size.height)), 0, 0, cv::INTER_LINEAR);

  constexpr float mean[3] = {0.485f, 0.456f, 0.406f}, stdev[3] = {0.229f, 0.224f, 0.225f};
  NetworkInput in;
  in.height = size.height, in.width = size.width;
  in.nhwc.assign(size_t(size.height) * size.width * 4, 0.0f);
  for (uint32_t y = 0; y < size.height; ++y) {
    const uint8_t* row = resized.ptr<uint8_t>(int(y));
    for (uint32_t x = 0; x < size.width; ++x)
      for (int c = 0; c < 3; ++c)  // the same float32 steps as ToTensor + Normalize
        in.nhwc[(size_t(y) * size.width + x) * 4 + c] = (float(row[x * 3 + c]) / 255.0f - mean[c]) / stdev[c];
  }
  return in;
}

}  // namespace odam::detector
