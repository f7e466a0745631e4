#include "host/io/intrinsics.h"

#include <string>
#include <vector>

#include "host/core/error.h"
#include "host/io/matrix_text.h"

namespace odam::io {

Eigen::Matrix3d read_intrinsics(const std::filesystem::path& path) {
  const std::vector<double> v = read_numbers(path, "intrinsics file");
  if (v.size() != 16 && v.size() != 9)
    throw Error(path.string() + ": " + std::to_string(v.size()) +
                " numbers, expected 16 (a 4x4 intrinsic_color.txt) or 9 (a 3x3 K)");
  const size_t n = v.size() == 16 ? 4 : 3;
  Eigen::Matrix3d k;
  for (size_t r = 0; r < 3; ++r)
    for (size_t c = 0; c < 3; ++c) k(Eigen::Index(r), Eigen::Index(c)) = v[r * n + c];
  if (!(k(0, 0) > 0 && k(1, 1) > 0 && k(2, 0) == 0 && k(2, 1) == 0 && k(2, 2) == 1))
    throw Error(path.string() + ": K must have fx, fy > 0 and a last row 0 0 1");
  return k;
}

Eigen::Matrix3d default_intrinsics(uint32_t width, uint32_t height) {
  const double sx = width / 1296.0, sy = height / 968.0;
  Eigen::Matrix3d k;
  k << 1170.187988 * sx, 0, 647.75 * sx, 0, 1170.187988 * sy, 483.75 * sy, 0, 0, 1;
  return k;
}

}  // namespace odam::io
