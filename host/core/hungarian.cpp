#include "host/core/hungarian.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace odam {

std::vector<int> hungarian(std::span<const double> cost, size_t rows, size_t cols) {
  if (cost.size() != rows * cols)
    throw std::invalid_argument("hungarian: " + std::to_string(cost.size()) + " costs for a " + std::to_string(rows) +
                                "x" + std::to_string(cols) + " matrix");
  for (double c : cost)
    if (!std::isfinite(c)) throw std::invalid_argument("hungarian: a cost is not finite");
  std::vector<int> result(rows, -1);
  if (rows == 0 || cols == 0) return result;
  // The method assigns every row of an n x m problem with n <= m; a tall matrix is solved transposed.
  const bool transposed = rows > cols;
  const size_t n = transposed ? cols : rows, m = transposed ? rows : cols;
  auto c = [&](size_t i, size_t j) { return transposed ? cost[j * cols + i] : cost[i * cols + j]; };

  constexpr double kInf = std::numeric_limits<double>::infinity();
  // 1-based rows and columns; column 0 is the virtual start of each augmenting path.
  std::vector<double> u(n + 1, 0.0), v(m + 1, 0.0), minv(m + 1);
  std::vector<size_t> p(m + 1, 0), way(m + 1, 0);  // p[j]: the row holding column j (0 = free)
  std::vector<char> used(m + 1);
  for (size_t i = 1; i <= n; ++i) {
    p[0] = i;
    size_t j0 = 0;
    std::fill(minv.begin(), minv.end(), kInf);
    std::fill(used.begin(), used.end(), 0);
    do {
      used[j0] = 1;
      const size_t i0 = p[j0];
      double delta = kInf;
      size_t j1 = 0;
      for (size_t j = 1; j <= m; ++j) {
        if (used[j]) continue;
        const double cur = c(i0 - 1, j - 1) - u[i0] - v[j];
        if (cur < minv[j]) minv[j] = cur, way[j] = j0;
        if (minv[j] < delta) delta = minv[j], j1 = j;
      }
      for (size_t j = 0; j <= m; ++j) {
        if (used[j]) {
          u[p[j]] += delta;
          v[j] -= delta;
        } else {
          minv[j] -= delta;
        }
      }
      j0 = j1;
    } while (p[j0] != 0);
    do {  // flip the augmenting path back to its start
      const size_t j1 = way[j0];
      p[j0] = p[j1];
      j0 = j1;
    } while (j0 != 0);
  }
  for (size_t j = 1; j <= m; ++j) {
    if (p[j] == 0) continue;
    if (transposed)
      result[j - 1] = int(p[j] - 1);
    else
      result[p[j] - 1] = int(j - 1);
  }
  return result;
}

}  // namespace odam
