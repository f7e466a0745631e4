#pragma once
// Comparison of the detector's raw outputs with PyTorch's (the fixtures that
// tools/python/make_detector_fixtures.py writes into $ODAM_DETECTOR_FIXTURES/<config>/).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "host/detector/raw_outputs.h"

namespace odam::test {

// Both bounds of the issue: on the outputs, and on the outputs minus their mean over queries
// (which only query-specific paths can get right).
constexpr double kParityTolerance = 1e-3;

// $ODAM_DETECTOR_FIXTURES/<config>, or empty when the variable is unset (outside ctest).
inline std::filesystem::path detector_fixture(const std::string& config) {
  const char* dir = std::getenv("ODAM_DETECTOR_FIXTURES");
  return dir && *dir ? std::filesystem::path(dir) / config : std::filesystem::path();
}

inline nlohmann::json read_json(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path.string() + ": cannot open");
  return nlohmann::json::parse(in);
}

struct ParityErrors {
  double max_abs = 0, centered = 0;
};

inline ParityErrors parity_errors(const detector::Matrix& got, const detector::Matrix& want) {
  ParityErrors e;
  for (uint32_t c = 0; c < want.cols; ++c) {
    double mean_got = 0, mean_want = 0;
    for (uint32_t r = 0; r < want.rows; ++r) mean_got += got.at(r, c), mean_want += want.at(r, c);
    mean_got /= want.rows, mean_want /= want.rows;
    for (uint32_t r = 0; r < want.rows; ++r) {
      const double g = got.at(r, c), w = want.at(r, c);
      e.max_abs = std::max(e.max_abs, std::isfinite(g) ? std::abs(g - w) : INFINITY);
      e.centered = std::max(e.centered, std::isfinite(g) ? std::abs((g - mean_got) - (w - mean_want)) : INFINITY);
    }
  }
  return e;
}

inline void expect_parity(const detector::RawOutputs& got, const detector::RawOutputs& want,
                          double tolerance = kParityTolerance) {
  const auto g = got.named();
  const auto w = want.named();
  for (size_t i = 0; i < w.size(); ++i) {
    const auto &gm = *g[i].second, &wm = *w[i].second;
    ASSERT_EQ(gm.rows, wm.rows) << w[i].first;
    ASSERT_EQ(gm.cols, wm.cols) << w[i].first;
    const ParityErrors e = parity_errors(gm, wm);
    EXPECT_LE(e.max_abs, tolerance) << w[i].first << ": max abs error";
    EXPECT_LE(e.centered, tolerance) << w[i].first << ": max abs error after subtracting the query mean";
    std::printf("    %-12s %ux%u  max abs error %.2e, centred %.2e\n", w[i].first, wm.rows, wm.cols, e.max_abs,
                e.centered);
  }
}

}  // namespace odam::test
