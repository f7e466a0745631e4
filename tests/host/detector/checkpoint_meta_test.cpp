// odam_meta in detector checkpoints, and the allocentric -> camera yaw of the post-processing.
#include "host/detector/checkpoint_meta.h"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <numbers>

#include "host/detector/postprocess.h"
#include "runtime/error.h"
#include "tests/host/io/builders.h"

namespace odam::test {
namespace {

using detector::YawFrame;

// BINFLOAT: a big-endian double.
void binfloat(PickleBuilder& p, double v) {
  const auto bits = std::bit_cast<std::uint64_t>(v);
  p.op('G');
  for (int i = 7; i >= 0; --i) p.op(std::uint8_t(bits >> (8 * i)));
}

// {"epoch": 3, "odam_meta": {"azimuth": "forward", <entries>}} as torch.save pickles it; `entries`
// appends key, value pairs (a second "azimuth" replaces the first, as in a Python dict).
template <class F>
io::pickle::ValuePtr with_meta(F entries) {
  PickleBuilder p;
  p.proto().op('}').str("epoch").int1(3).op('s').str("odam_meta").op('}');
  p.str("azimuth").str("forward").op('s');
  entries(p);
  p.op('s');
  const Bytes b = p.stop();
  return io::pickle::load(b, "m.pth");
}

TEST(CheckpointMeta, ReadsInputSizeAndYawFrame) {
  const auto root = with_meta([](PickleBuilder& p) {
    p.str("short_side").int1(120).op('s').str("max_size").int1(160).op('s').str("yaw").str("allocentric").op('s');
    p.str("score_threshold");
    binfloat(p, 0.35);
    p.op('s');
    p.str("boxes").str("amodal").op('s');
    p.str("future_key").int1(1).op('s');  // unknown keys are ignored
  });
  const auto m = detector::read_meta(*root, "m.pth");
  EXPECT_EQ(m.short_side, 120u);
  EXPECT_EQ(m.max_size, 160u);
  EXPECT_EQ(m.yaw, YawFrame::Allocentric);
  EXPECT_EQ(m.score_threshold, 0.35);
  EXPECT_TRUE(m.amodal_boxes);
  const auto o = detector::postprocess_options(m);
  EXPECT_EQ(o.yaw_frame, YawFrame::Allocentric);
  EXPECT_EQ(o.score_threshold, 0.35);
  EXPECT_EQ(o.max_detections, 30u);  // the rest as released
}

TEST(CheckpointMeta, ReleasedCheckpointsWithoutItKeepTheReleasedBehaviour) {
  PickleBuilder p;
  p.proto().op('}').str("epoch").int1(3).op('s');
  const Bytes b = p.stop();
  const auto m = detector::read_meta(*io::pickle::load(b, "r.pth"), "r.pth");
  EXPECT_EQ(m.short_side, 800u);
  EXPECT_EQ(m.max_size, 1333u);
  EXPECT_EQ(m.yaw, YawFrame::Camera);
  EXPECT_EQ(m.score_threshold, 0.6);
  EXPECT_FALSE(m.amodal_boxes);
  // A missing key keeps its default too.
  const auto partial =
      detector::read_meta(*with_meta([](PickleBuilder& q) { q.str("yaw").str("camera").op('s'); }), "m.pth");
  EXPECT_EQ(partial.short_side, 800u);
  EXPECT_EQ(partial.yaw, YawFrame::Camera);
}

TEST(CheckpointMeta, BadValuesNameTheFileAndTheKey) {
  const auto bad_yaw = with_meta([](PickleBuilder& p) { p.str("yaw").str("sideways").op('s'); });
  EXPECT_EQ(error_of([&] { detector::read_meta(*bad_yaw, "m.pth"); }),
            "m.pth: odam_meta.yaw is 'sideways', expected 'camera' or 'allocentric'");
  const auto bad_boxes = with_meta([](PickleBuilder& p) { p.str("boxes").int1(1).op('s'); });
  EXPECT_EQ(error_of([&] { detector::read_meta(*bad_boxes, "m.pth"); }),
            "m.pth: odam_meta.boxes is an int, expected 'modal' or 'amodal'");
  // odam's checkpoints from before the released azimuth: their bins are a quarter turn off.
  const auto right_axis = with_meta([](PickleBuilder& p) { p.str("azimuth").str("right").op('s'); });
  EXPECT_EQ(error_of([&] { detector::read_meta(*right_axis, "m.pth"); }),
            "m.pth: odam_meta.azimuth is 'right', expected 'forward' (a checkpoint trained with odam's old "
            "right-axis azimuth: convert it with tools/python/convert_yaw_convention.py)");
  PickleBuilder old;
  old.proto().op('}').str("odam_meta").op('}').str("yaw").str("allocentric").op('s').op('s');
  const Bytes old_bytes = old.stop();
  EXPECT_EQ(error_of([&] { detector::read_meta(*io::pickle::load(old_bytes, "old.pth"), "old.pth"); }),
            "old.pth: odam_meta.azimuth is missing, expected 'forward' (a checkpoint trained with odam's old "
            "right-axis azimuth: convert it with tools/python/convert_yaw_convention.py)");
  const auto zero = with_meta([](PickleBuilder& p) { p.str("short_side").int1(0).op('s'); });
  EXPECT_EQ(error_of([&] { detector::read_meta(*zero, "m.pth"); }),
            "m.pth: odam_meta.short_side is 0, expected a positive int");
  const auto text = with_meta([](PickleBuilder& p) { p.str("max_size").str("big").op('s'); });
  EXPECT_EQ(error_of([&] { detector::read_meta(*text, "m.pth"); }),
            "m.pth: odam_meta.max_size is a str, expected a positive int");
  const auto high = with_meta([](PickleBuilder& p) {
    p.str("score_threshold");
    binfloat(p, 1.5);
    p.op('s');
  });
  EXPECT_EQ(error_of([&] { detector::read_meta(*high, "m.pth"); }),
            "m.pth: odam_meta.score_threshold is 1.500000, expected a float in [0, 1)");
}

// Expected values from tools/python/train/detector_eval.py camera_yaw (the inverse of labels.allocentric),
// taken modulo pi: bin * pi/30 + atan2(z, x) - pi/2.
TEST(CheckpointMeta, AllocentricYawTurnsBackIntoTheCameraFrameAsInPython) {
  constexpr double pi = std::numbers::pi;
  EXPECT_NEAR(detector::camera_yaw(5 * pi / 30, {1, 0, 1}, YawFrame::Allocentric), 2.8797932657906435, 1e-12);
  EXPECT_NEAR(detector::camera_yaw(0, {0, 0.3, 2}, YawFrame::Allocentric), 0.0, 1e-12);  // straight ahead
  EXPECT_NEAR(detector::camera_yaw(20 * pi / 30, {-1.5, 0.2, 1.0}, YawFrame::Allocentric), 3.0771888256405244, 1e-12);
  EXPECT_NEAR(detector::camera_yaw(29 * pi / 30, {0.4, -0.1, 3.0}, YawFrame::Allocentric), 2.90432136617346, 1e-12);
  EXPECT_EQ(detector::camera_yaw(0.7, {1, 0, 1}, YawFrame::Camera), 0.7);  // released meaning: the bin itself
}

TEST(CheckpointMeta, DecodeAppliesTheYawFrame) {
  detector::RawOutputs r;
  r.logits = {1, 3, {5, 0, 0}}, r.boxes = {1, 4, {0.75f, 0.5f, 0.1f, 0.1f}};
  r.angle = {1, 30, std::vector<float>(30, 0.0f)}, r.offset = {1, 2, {0, 0}};
  r.size = {1, 3, {1, 1, 1}}, r.depth = {1, 1, {2.0f}};
  r.angle.values[5] = 1;  // 30 degrees
  Eigen::Matrix3d k;
  k << 100, 0, 50, 0, 100, 50, 0, 0, 1;  // pixel (75, 50) of 100x100: ray (0.25, 0, 1)
  detector::PostprocessOptions o;
  o.yaw_frame = YawFrame::Allocentric;
  const auto d = detector::decode(r, 100, 100, k, o);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_NEAR(d[0].yaw, std::numbers::pi / 6 + std::atan2(1.0, 0.25) - std::numbers::pi / 2, 1e-9);  // in [0, pi)
  EXPECT_NEAR(detector::decode(r, 100, 100, k)[0].yaw, std::numbers::pi / 6, 1e-9);
}

}  // namespace
}  // namespace odam::test
