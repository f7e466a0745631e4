// The Hungarian solver against brute force over every assignment of small random matrices of
// every shape up to 6 x 6 (square, wide and tall), plus degenerate inputs.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <set>
#include <stdexcept>

#include "host/core/hungarian.h"

namespace odam::mapping {
namespace {

// The smallest total over all injective maps of the shorter side into the longer one.
double brute_force(const std::vector<double>& cost, size_t rows, size_t cols) {
  const size_t k = std::min(rows, cols), big = std::max(rows, cols);
  std::vector<size_t> perm(big);
  std::iota(perm.begin(), perm.end(), 0);
  double best = INFINITY;
  do {  // the first k entries of each permutation of the longer side
    double total = 0;
    for (size_t s = 0; s < k; ++s) total += rows <= cols ? cost[s * cols + perm[s]] : cost[perm[s] * cols + s];
    best = std::min(best, total);
  } while (std::next_permutation(perm.begin(), perm.end()));
  return best;
}

double total_and_check(const std::vector<int>& a, const std::vector<double>& cost, size_t rows, size_t cols) {
  EXPECT_EQ(a.size(), rows);
  std::set<int> columns;
  double total = 0;
  for (size_t r = 0; r < rows; ++r) {
    if (a[r] < 0) continue;
    EXPECT_LT(size_t(a[r]), cols);
    EXPECT_TRUE(columns.insert(a[r]).second) << "column " << a[r] << " assigned twice";
    total += cost[r * cols + a[r]];
  }
  EXPECT_EQ(columns.size(), std::min(rows, cols));
  return total;
}

TEST(Hungarian, MatchesBruteForceOnRandomMatrices) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0, 1);
  std::uniform_int_distribution<int> small(0, 3);
  for (size_t rows = 1; rows <= 6; ++rows)
    for (size_t cols = 1; cols <= 6; ++cols)
      for (int trial = 0; trial < 20; ++trial) {
        std::vector<double> cost(rows * cols);
        // Half the trials with few distinct values, so that ties are common.
        for (double& c : cost) c = trial % 2 ? u(rng) * 10 - 3 : small(rng);
        const auto a = hungarian(cost, rows, cols);
        EXPECT_NEAR(total_and_check(a, cost, rows, cols), brute_force(cost, rows, cols), 1e-9)
            << rows << "x" << cols << " trial " << trial;
      }
}

TEST(Hungarian, KnownSquareAndRectangular) {
  // Greedy on the first row would take column 0 (cost 1) and then pay 100.
  EXPECT_EQ(hungarian(std::vector<double>{1, 2, 2, 100}, 2, 2), (std::vector<int>{1, 0}));
  EXPECT_EQ(hungarian(std::vector<double>{5, 1, 9}, 1, 3), (std::vector<int>{1}));
  EXPECT_EQ(hungarian(std::vector<double>{5, 1, 9}, 3, 1), (std::vector<int>{-1, 0, -1}));
}

TEST(Hungarian, LargerMatrixIsAValidAssignment) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<double> cost(60 * 30);
  for (double& c : cost) c = u(rng);
  const auto a = hungarian(cost, 60, 30);
  total_and_check(a, cost, 60, 30);
  // Exchanging the columns of any two assigned rows must not lower the total (2-opt optimality).
  for (size_t r = 0; r < 60; ++r)
    for (size_t s = r + 1; s < 60; ++s) {
      if (a[r] < 0 || a[s] < 0) continue;
      EXPECT_LE(cost[r * 30 + a[r]] + cost[s * 30 + a[s]], cost[r * 30 + a[s]] + cost[s * 30 + a[r]] + 1e-12);
    }
}

TEST(Hungarian, EmptyAndInvalidInput) {
  EXPECT_TRUE(hungarian({}, 0, 4).empty());
  EXPECT_EQ(hungarian({}, 3, 0), (std::vector<int>{-1, -1, -1}));
  EXPECT_THROW(hungarian(std::vector<double>{1, 2, 3}, 2, 2), std::invalid_argument);
  EXPECT_THROW(hungarian(std::vector<double>{1, NAN}, 1, 2), std::invalid_argument);
}

}  // namespace
}  // namespace odam::mapping
