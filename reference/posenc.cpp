#include "reference/posenc.h"

#include <Eigen/Core>
#include <cmath>

namespace odam::ref {

std::vector<double> sine_position_2d(uint32_t height, uint32_t width, uint32_t valid_height, uint32_t valid_width,
                                     uint32_t features, double temperature, bool normalize, double scale) {
  Eigen::ArrayXXd not_mask = Eigen::ArrayXXd::Zero(height, width);
  not_mask.topLeftCorner(valid_height, valid_width) = 1.0;
  // Cumulative sums down the rows (y) and along the columns (x).
  Eigen::ArrayXXd y_embed = not_mask, x_embed = not_mask;
  for (Eigen::Index y = 1; y < height; ++y) y_embed.row(y) += y_embed.row(y - 1);
  for (Eigen::Index x = 1; x < width; ++x) x_embed.col(x) += x_embed.col(x - 1);
  if (normalize) {
    const double eps = 1e-6;
    for (Eigen::Index x = 0; x < width; ++x) y_embed.col(x) = y_embed.col(x) / (y_embed(height - 1, x) + eps) * scale;
    for (Eigen::Index y = 0; y < height; ++y) x_embed.row(y) = x_embed.row(y) / (x_embed(y, width - 1) + eps) * scale;
  }
  Eigen::ArrayXd dim_t(features);
  for (uint32_t j = 0; j < features; ++j) dim_t[j] = std::pow(temperature, 2.0 * (j / 2) / features);

  std::vector<double> out;
  out.reserve(size_t(height) * width * 2 * features);
  for (Eigen::Index y = 0; y < height; ++y)
    for (Eigen::Index x = 0; x < width; ++x)
      for (const double embed : {y_embed(y, x), x_embed(y, x)})
        for (uint32_t j = 0; j < features; ++j) {
          const double a = embed / dim_t[j];
          out.push_back(j % 2 == 0 ? std::sin(a) : std::cos(a));
        }
  return out;
}

std::vector<double> sinusoidal_1d(const std::vector<float>& positions, uint32_t dim) {
  std::vector<double> out;
  out.reserve(positions.size() * dim);
  for (const float p : positions)
    for (uint32_t c = 0; c < dim; ++c) {
      const uint32_t k = c / 2;
      const double a = p * std::exp(-std::log(10000.0) * 2.0 * k / dim);
      out.push_back(c % 2 == 0 ? std::sin(a) : std::cos(a));
    }
  return out;
}

}  // namespace odam::ref
