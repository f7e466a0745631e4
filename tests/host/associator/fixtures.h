#pragma once
// The associator fixtures that tools/python/make_associator_fixtures.py writes into
// $ODAM_ASSOCIATOR_FIXTURES/<config>/, and the parity check against them.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "host/associator/associator.h"

namespace odam::test {

// The bound on the finite entries of the log assignment.
constexpr double kAssociatorTolerance = 1e-3;

// $ODAM_ASSOCIATOR_FIXTURES/<config>, or empty when the variable is unset (outside ctest).
inline std::filesystem::path associator_fixture(const std::string& config) {
  const char* dir = std::getenv("ODAM_ASSOCIATOR_FIXTURES");
  return dir && *dir ? std::filesystem::path(dir) / config : std::filesystem::path();
}

inline nlohmann::json read_fixture_json(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path.string() + ": cannot open");
  return nlohmann::json::parse(in);
}

// Max |got - want| over the entries PyTorch gives finite (got must be finite exactly there);
// checks the shape. Returns infinity on any mismatch of finiteness.
inline double log_assignment_error(const associator::LogAssignment& got, const nlohmann::json& want) {
  const auto& rows = want.at("log_assignment");
  EXPECT_EQ(rows.size(), got.m + 1);
  double err = 0;
  for (uint32_t i = 0; i < rows.size() && i <= got.m; ++i) {
    EXPECT_EQ(rows[i].size(), got.n + 1);
    for (uint32_t j = 0; j < rows[i].size() && j <= got.n; ++j) {
      const double w = rows[i][j].get<double>(), g = got.at(i, j);
      if (std::isfinite(w) != std::isfinite(g)) return INFINITY;
      if (std::isfinite(w)) err = std::max(err, std::abs(g - w));
    }
  }
  return err;
}

}  // namespace odam::test
