#include "reference/pool.h"

#include <Eigen/Core>
#include <limits>

namespace odam::ref {

using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using RowMajorF = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

std::vector<double> maxpool2d(const std::vector<float>& in, uint32_t batch, uint32_t height, uint32_t width,
                              uint32_t channels, uint32_t kernel, uint32_t stride, uint32_t pad) {
  const int64_t oh = (int64_t(height) + 2 * pad - kernel) / stride + 1;
  const int64_t ow = (int64_t(width) + 2 * pad - kernel) / stride + 1;
  // One row per pixel, one column per channel.
  const RowMajor pixels =
      Eigen::Map<const RowMajorF>(in.data(), int64_t(batch) * height * width, channels).cast<double>();
  RowMajor out(batch * oh * ow, channels);
  for (int64_t b = 0; b < batch; ++b)
    for (int64_t oy = 0; oy < oh; ++oy)
      for (int64_t ox = 0; ox < ow; ++ox) {
        Eigen::ArrayXd best = Eigen::ArrayXd::Constant(channels, -std::numeric_limits<double>::infinity());
        for (int64_t ky = 0; ky < kernel; ++ky)
          for (int64_t kx = 0; kx < kernel; ++kx) {
            const int64_t y = oy * stride - pad + ky, x = ox * stride - pad + kx;
            if (y < 0 || y >= height || x < 0 || x >= width) continue;  // padding never wins
            best = best.max(pixels.row((b * height + y) * width + x).transpose().array());
          }
        out.row((b * oh + oy) * ow + ox) = best.transpose().matrix();
      }
  return {out.data(), out.data() + out.size()};
}

std::vector<double> mean_rows(const std::vector<float>& in, uint32_t batch, uint32_t rows, uint32_t cols) {
  std::vector<double> out;
  out.reserve(size_t(batch) * cols);
  for (uint32_t b = 0; b < batch; ++b) {
    const Eigen::RowVectorXd m =
        Eigen::Map<const RowMajorF>(in.data() + size_t(b) * rows * cols, rows, cols).cast<double>().colwise().mean();
    out.insert(out.end(), m.data(), m.data() + m.size());
  }
  return out;
}

}  // namespace odam::ref
