#include "host/detector/raw_outputs.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "host/core/error.h"

namespace odam::detector {
namespace {

RawOutputs sample() {
  RawOutputs r;
  r.logits = {2, 3, {0.1f, -2.5f, 3.0f, 1e-7f, 4.0f, 5.0f}};
  r.boxes = {2, 4, {0.5f, 0.5f, 0.25f, 0.125f, 0.1f, 0.2f, 0.3f, 0.4f}};
  r.angle = {2, 1, {1.0f, 2.0f}};
  r.offset = {2, 2, {0.0f, 0.01f, -0.01f, 0.0f}};
  r.size = {2, 3, {1, 2, 3, 4, 5, 6}};
  r.depth = {2, 1, {2.5f, 3.5f}};
  return r;
}

TEST(DetectorRawOutputs, JsonHasTheSixKeysAsNestedListsAndReadsBack) {
  const nlohmann::json j = raw_to_json(sample());
  for (const char* k : {"pred_logits", "pred_boxes", "pred_angle", "pred_offset", "pred_size", "pred_depth"})
    EXPECT_TRUE(j.contains(k)) << k;
  EXPECT_EQ(j.size(), 6u);
  EXPECT_EQ(j["pred_boxes"].dump(), "[[0.5,0.5,0.25,0.125],[0.1,0.2,0.3,0.4]]") << "shortest float32 digits";
  const RawOutputs back = raw_from_json(nlohmann::json::parse(j.dump()), "r.json");
  const RawOutputs original = sample();
  const auto a = original.named();
  const auto b = back.named();
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(b[i].second->rows, a[i].second->rows);
    EXPECT_EQ(b[i].second->cols, a[i].second->cols);
    EXPECT_EQ(b[i].second->values, a[i].second->values) << a[i].first << " reads back exactly";
  }
}

TEST(DetectorRawOutputs, BadFilesNameTheKey) {
  nlohmann::json j = raw_to_json(sample());
  j.erase("pred_size");
  try {
    raw_from_json(j, "r.json");
    FAIL();
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "r.json: key 'pred_size' is missing");
  }
  j = raw_to_json(sample());
  j["pred_angle"][1].push_back(3.0);
  EXPECT_THROW(raw_from_json(j, "r.json"), Error);
  j = raw_to_json(sample());
  j["pred_depth"][0][0] = "deep";
  EXPECT_THROW(raw_from_json(j, "r.json"), Error);
}

}  // namespace
}  // namespace odam::detector
