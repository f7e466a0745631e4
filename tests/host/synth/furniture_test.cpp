// The furniture meshes fill exactly their box (so the ground-truth boxes are tight and amodal),
// and sizes follow the class means with the spreads of assets/scale_prior.json.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "host/eval/classes.h"
#include "host/synth/furniture.h"

namespace odam::synth {
namespace {

TEST(Furniture, EveryClassFillsItsBoxExactly) {
  Rng rng(5);
  for (int c = 0; c < eval::kNumClasses; ++c)
    for (int k = 0; k < 25; ++k) {
      const Eigen::Vector3f size = sample_size(c, rng);
      const Mesh m = build_furniture(c, size, rng.next());
      ASSERT_GT(m.triangles.size(), 12u) << eval::kClassNames[size_t(c)] << ": several primitives";
      Eigen::Vector3f lo = Eigen::Vector3f::Constant(1e9f), hi = -lo;
      for (const auto& v : m.vertices) {
        lo = lo.cwiseMin(v.position);
        hi = hi.cwiseMax(v.position);
      }
      const Eigen::Vector3f want_lo(-size.x() / 2, -size.y() / 2, 0), want_hi(size.x() / 2, size.y() / 2, size.z());
      for (int a = 0; a < 3; ++a) {
        // Within 1 mm: the tight box, neither smaller nor larger than the object.
        EXPECT_NEAR(lo[a], want_lo[a], 1e-3) << eval::kClassNames[size_t(c)] << " axis " << a << " size " << size.transpose();
        EXPECT_NEAR(hi[a], want_hi[a], 1e-3) << eval::kClassNames[size_t(c)] << " axis " << a << " size " << size.transpose();
      }
    }
}

TEST(Furniture, SameStyleGivesTheSameMesh) {
  const Eigen::Vector3f size(0.55f, 0.5f, 0.9f);
  const Mesh a = build_furniture(5, size, 42), b = build_furniture(5, size, 42);
  ASSERT_EQ(a.vertices.size(), b.vertices.size());
  for (size_t i = 0; i < a.vertices.size(); ++i) {
    EXPECT_EQ(a.vertices[i].position, b.vertices[i].position);
    EXPECT_EQ(a.vertices[i].colour, b.vertices[i].colour);
  }
}

TEST(Furniture, SpreadsAreThoseOfTheScalePrior) {
  // Not beside __FILE__: ccache's base_dir makes that a path relative to the build folder.
  const auto path = std::filesystem::path(ODAM_SOURCE_DIR) / "assets/scale_prior.json";
  std::ifstream in(path);
  ASSERT_TRUE(in) << path;
  const auto j = nlohmann::json::parse(in);
  for (int c = 0; c < eval::kNumClasses; ++c) {
    const auto& sd = j["classes"][std::string(eval::kClassNames[size_t(c)])]["stddev"];
    for (int a = 0; a < 3; ++a) EXPECT_FLOAT_EQ(kClassSizeStddev[size_t(c)][a], sd[size_t(a)].get<float>());
  }
}

// Mean and standard deviation of max(m + s clamp(Z, -2, 2), 0.4 m) for a standard normal Z,
// integrated numerically.
std::pair<double, double> clamped_normal_moments(double m, double s) {
  double e1 = 0, e2 = 0;
  const double dz = 1e-4;
  for (double z = -8; z < 8; z += dz) {
    const double w = std::exp(-0.5 * z * z) / std::sqrt(2 * 3.141592653589793) * dz;
    const double x = std::max(m + s * std::clamp(z, -2.0, 2.0), 0.4 * m);
    e1 += w * x;
    e2 += w * x * x;
  }
  return {e1, std::sqrt(e2 - e1 * e1)};
}

TEST(Furniture, SizesScatterAroundTheMeanWithTheClassSpread) {
  Rng rng(11);
  const int n = 4000;
  for (int c = 0; c < eval::kNumClasses; ++c) {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero(), sq = Eigen::Vector3d::Zero();
    for (int i = 0; i < n; ++i) {
      const Eigen::Vector3d s = sample_size(c, rng).cast<double>();
      sum += s;
      sq += s.cwiseProduct(s);
    }
    for (int a = 0; a < 3; ++a) {
      const double mean = sum[a] / n, sd = std::sqrt(sq[a] / n - mean * mean);
      const auto [m, s] = clamped_normal_moments(kClassMeanSize[size_t(c)][a], kClassSizeStddev[size_t(c)][a]);
      // 4 standard errors of the sample mean; the sample sd of 4000 draws is within 5%.
      EXPECT_NEAR(mean, m, 4 * s / std::sqrt(n)) << eval::kClassNames[size_t(c)] << " axis " << a;
      EXPECT_NEAR(sd, s, 0.05 * s) << eval::kClassNames[size_t(c)] << " axis " << a;
    }
  }
}

}  // namespace
}  // namespace odam::synth
