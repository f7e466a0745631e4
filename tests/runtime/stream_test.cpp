// Command streams: automatic barriers from hazards, reuse across frames, profiling, misuse.
#include <gtest/gtest.h>

#include "runtime/device.h"
#include "runtime/error.h"
#include "runtime/hazard.h"
#include "runtime/ops/eltwise.h"
#include "runtime/stream.h"

namespace odam::test {
namespace {

using rt::MemAccess;

TEST(HazardTracker, DetectsRawWarWawButNotReadsOrDisjointRanges) {
  rt::HazardTracker h;
  const MemAccess w{1, 0, 100, true};
  h.record(std::span(&w, 1));
  const MemAccess raw{1, 50, 60, false}, disjoint_read{1, 100, 200, false}, other{2, 0, 100, false};
  EXPECT_TRUE(h.conflicts(std::span(&raw, 1)));
  EXPECT_FALSE(h.conflicts(std::span(&disjoint_read, 1)));
  EXPECT_FALSE(h.conflicts(std::span(&other, 1)));
  const MemAccess waw{1, 99, 101, true};
  EXPECT_TRUE(h.conflicts(std::span(&waw, 1)));

  h.clear();
  const MemAccess r{3, 0, 10, false};
  h.record(std::span(&r, 1));
  const MemAccess rar{3, 0, 10, false}, war{3, 5, 6, true};
  EXPECT_FALSE(h.conflicts(std::span(&rar, 1)));
  EXPECT_TRUE(h.conflicts(std::span(&war, 1)));
}

class StreamTest : public ::testing::Test {
 protected:
  StreamTest() : device_(opts()) {}
  static rt::DeviceOptions opts() {
    rt::DeviceOptions o;
    o.persistent_pipeline_cache = false;
    return o;
  }
  void TearDown() override { EXPECT_EQ(device_.validation_messages(), 0u); }
  rt::Tensor filled(float v, int64_t n = 300) {
    rt::Tensor t(device_, {n});
    t.upload(std::vector<float>(n, v));
    return t;
  }
  rt::Device device_;
};

TEST_F(StreamTest, IndependentDispatchesNeedNoBarrier) {
  auto a = filled(1), b = filled(2), c = filled(0), d = filled(0);
  rt::Stream s(device_);
  rt::ops::eltwise(s, rt::ops::EltOp::Add, a, &b, c);
  rt::ops::eltwise(s, rt::ops::EltOp::Mul, a, &b, d);  // reads what the first read: no hazard
  s.run();
  EXPECT_EQ(s.barrier_count(), 0u);
  EXPECT_EQ(c.download()[0], 3.0f);
  EXPECT_EQ(d.download()[0], 2.0f);
}

TEST_F(StreamTest, ReadAfterWriteAndWriteAfterReadGetBarriers) {
  auto a = filled(1), b = filled(2), c = filled(0);
  rt::Stream s(device_);
  rt::ops::eltwise(s, rt::ops::EltOp::Add, a, &b, c);  // c = 3
  rt::ops::eltwise(s, rt::ops::EltOp::Mul, c, &b, a);  // RAW on c, a = 6
  rt::ops::eltwise(s, rt::ops::EltOp::Add, b, &b, c);  // WAR on c (read by the second): c = 4
  s.run();
  EXPECT_EQ(s.barrier_count(), 2u);
  EXPECT_EQ(a.download()[299], 6.0f);
  EXPECT_EQ(c.download()[299], 4.0f);
}

TEST_F(StreamTest, RecordedOnceRunEveryFrame) {
  auto x = filled(0), bias = filled(0.5f), y = filled(0);
  rt::Stream s(device_);
  rt::ops::eltwise(s, rt::ops::EltOp::Add, x, &bias, y);
  rt::ops::eltwise(s, rt::ops::EltOp::Relu, y, nullptr, y);
  for (int frame = 0; frame < 4; ++frame) {
    const float v = float(frame) - 1.5f;
    x.upload(std::vector<float>(300, v));
    s.run();
    EXPECT_EQ(y.download()[17], std::max(v + 0.5f, 0.0f)) << "frame " << frame;
  }
  EXPECT_EQ(s.dispatch_count(), 2u);
}

TEST_F(StreamTest, ProfilingNamesEveryDispatch) {
  auto a = filled(1, 256), b = filled(2, 1 << 16), c = filled(0, 1 << 16);
  rt::Stream s(device_, {true, rt::ShapeMode::Push});
  rt::ops::eltwise(s, rt::ops::EltOp::Sigmoid, b, nullptr, c, "layer1.sigmoid");
  rt::ops::eltwise(s, rt::ops::EltOp::Add, c, &a, b, "layer2.add");
  s.run();
  if (!device_.caps().timestamps) {
    EXPECT_TRUE(s.timings().empty());
    GTEST_SKIP() << "device has no timestamps: wall time only";
  }
  ASSERT_EQ(s.timings().size(), 2u);
  EXPECT_EQ(s.timings()[0].name, "layer1.sigmoid");
  EXPECT_EQ(s.timings()[1].name, "layer2.add");
  double sum = 0;
  for (const auto& t : s.timings()) {
    EXPECT_GE(t.gpu_ms, 0.0);
    sum += t.gpu_ms;
  }
  EXPECT_DOUBLE_EQ(sum, s.gpu_ms());
  EXPECT_GT(s.gpu_ms(), 0.0);
  EXPECT_LE(s.gpu_ms(), s.wall_ms() * 1.05 + 0.05) << "dispatch time cannot exceed the submission's wall time";
}

TEST_F(StreamTest, MisuseIsReportedNotCrashed) {
  auto a = filled(1), b = filled(1);
  rt::Stream s(device_);
  rt::ops::eltwise(s, rt::ops::EltOp::Relu, a, nullptr, b);
  s.run();
  EXPECT_THROW(rt::ops::eltwise(s, rt::ops::EltOp::Relu, a, nullptr, b), rt::Error) << "dispatch after run";
  rt::Stream t(device_);
  const rt::Kernel& k = device_.pipelines().get(
      {"eltwise_portable", std::vector<rt::BindingKind>(3, rt::BindingKind::Storage), 8, {64, 1, 1}, {0, 0, 0}});
  const uint32_t push[2] = {300, 300};
  EXPECT_THROW(t.dispatch(k, {rt::Arg(a, rt::Access::Read)}, push, {5, 1, 1}, "too few args"), rt::Error);
  const uint32_t short_push = 1;
  EXPECT_THROW(
      t.dispatch(k, {rt::Arg(a, rt::Access::Read), rt::Arg(a, rt::Access::Read), rt::Arg(b, rt::Access::Write)},
                 short_push, {5, 1, 1}, "short push"),
      rt::Error);
  EXPECT_THROW(device_.pipelines().get({"no_such_shader", {}, 0, {1, 1, 1}, {}}), rt::Error);
}

}  // namespace
}  // namespace odam::test
