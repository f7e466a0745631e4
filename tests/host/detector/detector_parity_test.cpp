// The detector on the device against PyTorch, on the two fixture configurations (full:
// ResNet-50 6+6 at 256x341; tiny: ResNet-18 2+2 at 96x128). Tiny runs in both kernel tiers,
// full in the cpu tier only (the portable tier takes some 40 s for it on lavapipe).
#include <gtest/gtest.h>

#include "host/detector/detector.h"
#include "host/detector/preprocess.h"
#include "tests/host/detector/parity.h"
#include "tests/support/vulkan_test.h"

namespace odam::detector {
namespace {

// Returns the number of dispatches of the recording.
size_t check_config(const std::string& config, rt::Tier tier, DetectorOptions options = {}) {
  const auto dir = test::detector_fixture(config);
  if (dir.empty()) {
    ADD_FAILURE() << "ODAM_DETECTOR_FIXTURES is not set (ctest sets it)";
    return 0;
  }
  const nlohmann::json ref = test::read_json(dir / "raw.json");
  const RawOutputs want = raw_from_json(ref, (dir / "raw.json").string());

  rt::Device& dev = test::test_device(tier);
  const uint64_t messages = dev.validation_messages();
  const RgbImage image = load_rgb(dir / "image.png");
  const NetworkInput input = preprocess(image, std::min(image.height, image.width));
  EXPECT_EQ(input.height, ref.at("height").get<uint32_t>());
  EXPECT_EQ(input.width, ref.at("width").get<uint32_t>());

  Detector det(dev, io::read_checkpoint(dir / "detector.pth"), options);
  const RawOutputs got = det.run(input.nhwc, input.height, input.width);
  std::printf("    %s: %zu dispatches\n", det.architecture().summary().c_str(), det.stream()->dispatch_count());
  test::expect_parity(got, want);
  // A second image of the same size reuses the recording, with the same result.
  const rt::Stream* stream = det.stream();
  const RawOutputs again = det.run(input.nhwc, input.height, input.width);
  EXPECT_EQ(det.stream(), stream);
  EXPECT_EQ(again.logits.values, got.logits.values);
  EXPECT_EQ(again.depth.values, got.depth.values);
  EXPECT_EQ(dev.validation_messages(), messages) << "Vulkan validation reported problems";
  return stream->dispatch_count();
}

TEST(DetectorParity, TinyCpuTier) { check_config("tiny", rt::Tier::CpuDriver); }
TEST(DetectorParity, TinyPortableTier) { check_config("tiny", rt::Tier::Portable); }
TEST(DetectorParity, TinyPushedShapes) { check_config("tiny", rt::Tier::CpuDriver, {false, rt::ShapeMode::Push}); }
TEST(DetectorParity, TinyReRecordsWhenTheSizeChanges) {
  const auto dir = test::detector_fixture("tiny");
  ASSERT_FALSE(dir.empty()) << "ODAM_DETECTOR_FIXTURES is not set (ctest sets it)";
  const RawOutputs want = raw_from_json(test::read_json(dir / "raw.json"), "raw.json");
  const NetworkInput input = preprocess(load_rgb(dir / "image.png"), 96);
  Detector det(test::test_device(rt::Tier::CpuDriver), io::read_checkpoint(dir / "detector.pth"));
  const std::vector<float> other(64 * 80 * 4, 0.25f);
  det.run(other, 64, 80);
  test::expect_parity(det.run(input.nhwc, input.height, input.width), want);
}

TEST(DetectorParity, FullCpuTier) {
  EXPECT_LT(check_config("full", rt::Tier::CpuDriver), 200u) << "dispatches of the ResNet-50 6+6 network";
}

}  // namespace
}  // namespace odam::detector
