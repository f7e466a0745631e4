// The run profile sums what it is given: stage calls and milliseconds, and per-layer GPU time
// by dispatch name across runs.
#include "host/pipeline/run_profile.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

namespace odam::pipeline {
namespace {

TEST(RunProfile, SumsStagesAndLayersByName) {
  RunProfile p;
  p.add_stage("detector", 10);
  p.add_stage("association", 2);
  p.add_stage("detector", 30);
  p.add_layers("detector", {{"conv1", 1.5}, {"fc", 0.5}});
  p.add_layers("detector", {{"conv1", 2.5}, {"fc", 1.5}});
  const auto j = p.to_json();
  ASSERT_EQ(j["stages"].size(), 2u);
  EXPECT_EQ(j["stages"][0]["name"], "detector");
  EXPECT_EQ(j["stages"][0]["calls"], 2);
  EXPECT_DOUBLE_EQ(j["stages"][0]["total_ms"].get<double>(), 40);
  EXPECT_DOUBLE_EQ(j["stages"][0]["mean_ms"].get<double>(), 20);
  const auto& layers = j["networks"]["detector"]["layers"];
  EXPECT_EQ(j["networks"]["detector"]["runs"], 2);
  EXPECT_EQ(layers[0]["name"], "conv1");
  EXPECT_DOUBLE_EQ(layers[0]["mean_gpu_ms"].get<double>(), 2.0);
  EXPECT_DOUBLE_EQ(layers[1]["total_gpu_ms"].get<double>(), 2.0);
  const std::string t = p.table();
  EXPECT_NE(t.find("detector"), std::string::npos);
  EXPECT_NE(t.find("3.00 GPU ms per run"), std::string::npos);
}

TEST(RunProfile, ScopeTimesIntoItsStage) {
  RunProfile p;
  { RunProfile::Scope s(p, "outputs"); }
  const auto j = p.to_json();
  ASSERT_EQ(j["stages"].size(), 1u);
  EXPECT_EQ(j["stages"][0]["calls"], 1);
  EXPECT_GE(j["stages"][0]["total_ms"].get<double>(), 0.0);
}

}  // namespace
}  // namespace odam::pipeline
