#include "host/io/image.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <string>

#include "host/core/error.h"
#include "host/io/atomic_file.h"

namespace odam::io {

RgbImage load_rgb(const std::filesystem::path& path) {
  if (!std::filesystem::is_regular_file(path)) throw Error(path.string() + ": no such image file");
  const cv::Mat bgr = cv::imread(path.string(), cv::IMREAD_COLOR);
  if (bgr.empty()) throw Error(path.string() + ": not an image OpenCV can decode");
  cv::Mat rgb;
  cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
  RgbImage out;
  out.height = uint32_t(rgb.rows), out.width = uint32_t(rgb.cols);
  out.rgb.assign(rgb.data, rgb.data + rgb.total() * 3);  // cvtColor's output is continuous
  return out;
}

void write_image(const std::filesystem::path& path, const RgbImage& image) {
  const std::string ext = path.extension().string();
  if (ext != ".jpg" && ext != ".jpeg" && ext != ".png")
    throw Error(path.string() + ": expected a .jpg or .png file name");
  cv::Mat bgr;
  cv::cvtColor(cv::Mat(int(image.height), int(image.width), CV_8UC3, const_cast<uint8_t*>(image.rgb.data())), bgr,
               cv::COLOR_RGB2BGR);
  std::vector<uchar> bytes;
  std::vector<int> params;
  if (ext != ".png") params = {cv::IMWRITE_JPEG_QUALITY, 90};
  if (!cv::imencode(ext, bgr, bytes, params)) throw Error(path.string() + ": could not encode the image");
  write_file_atomically(path, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
}

}  // namespace odam::io
