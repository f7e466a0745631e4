// The placement of activations by lifetime (host/detector/activation_pool.h): tensors live at
// the same time never share bytes, and on shapes with a known optimum the plan reaches it.
#include "host/detector/activation_pool.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

namespace odam::detector {
namespace {

bool overlap_in_time(const ActivationLifetime& a, const ActivationLifetime& b) {
  return a.first <= b.last && b.first <= a.last;
}

// The most bytes live at one position of the log: no placement can use fewer.
size_t most_live_bytes(const std::vector<ActivationLifetime>& ts, size_t alignment) {
  size_t end = 0, best = 0;
  for (const auto& t : ts) end = std::max(end, t.last);
  for (size_t p = 0; p <= end; ++p) {
    size_t live = 0;
    for (const auto& t : ts)
      if (t.first <= p && p <= t.last) live += (t.bytes + alignment - 1) / alignment * alignment;
    best = std::max(best, live);
  }
  return best;
}

void expect_valid(const std::vector<ActivationLifetime>& ts, const ActivationPlan& plan, size_t alignment) {
  ASSERT_EQ(plan.offsets.size(), ts.size());
  for (size_t i = 0; i < ts.size(); ++i) {
    EXPECT_EQ(plan.offsets[i] % alignment, 0u);
    EXPECT_LE(plan.offsets[i] + ts[i].bytes, plan.bytes);
    for (size_t j = i + 1; j < ts.size(); ++j)
      if (overlap_in_time(ts[i], ts[j])) {
        EXPECT_TRUE(plan.offsets[i] + ts[i].bytes <= plan.offsets[j] ||
                    plan.offsets[j] + ts[j].bytes <= plan.offsets[i])
            << "tensors " << i << " and " << j << " live at once and share bytes";
      }
  }
  EXPECT_GE(plan.bytes, most_live_bytes(ts, alignment));
}

TEST(ActivationPlan, AChainOfLayersNeedsTwoBuffers) {
  // Layer i reads tensor i and writes tensor i+1, then tensor i dies: two live at a time.
  std::vector<ActivationLifetime> ts;
  for (size_t i = 0; i < 10; ++i) ts.push_back({1000, 2 * i, 2 * i + 3});
  const ActivationPlan plan = plan_activations(ts, 256);
  expect_valid(ts, plan, 256);
  EXPECT_EQ(plan.bytes, 2048u);  // two slots of 1000 bytes rounded up to 1024
}

TEST(ActivationPlan, ABigTensorAndSmallOnesAroundItReachTheBound) {
  // A residual block: the input lives across three small intermediates and the output.
  const std::vector<ActivationLifetime> ts = {{4096, 0, 8},  {1024, 1, 4}, {1024, 3, 6},
                                              {4096, 5, 10}, {1024, 7, 9}, {512, 9, 10}};
  const ActivationPlan plan = plan_activations(ts, 256);
  expect_valid(ts, plan, 256);
  EXPECT_EQ(plan.bytes, most_live_bytes(ts, 256));
}

TEST(ActivationPlan, RandomLifetimesNeverShareLiveBytes) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 50; ++trial) {
    std::vector<ActivationLifetime> ts;
    const size_t n = 5 + rng() % 40;
    for (size_t i = 0; i < n; ++i) {
      const size_t first = rng() % 60;
      ts.push_back({1 + rng() % 100000, first, first + rng() % 20});
    }
    const ActivationPlan plan = plan_activations(ts, 64);
    expect_valid(ts, plan, 64);
    size_t total = 0;
    for (const auto& t : ts) total += (t.bytes + 63) / 64 * 64;
    EXPECT_LE(plan.bytes, total);
  }
}

}  // namespace
}  // namespace odam::detector
