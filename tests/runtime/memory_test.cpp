// Suballocation, staging, fp16 conversion and the maxStorageBufferRange limit.
#include <cmath>
#include <cstring>

#include <gtest/gtest.h>

#include "runtime/device.h"
#include "runtime/error.h"
#include "runtime/half.h"
#include "runtime/ops/eltwise.h"
#include "runtime/stream.h"
#include "runtime/tensor.h"

namespace odam::test {
namespace {

rt::DeviceOptions options() {
  rt::DeviceOptions o;
  o.persistent_pipeline_cache = false;
  return o;
}

std::vector<float> iota(size_t n, float start = 0) {
  std::vector<float> v(n);
  for (size_t i = 0; i < n; ++i) v[i] = start + float(i);
  return v;
}

TEST(Allocator, ManyTensorsShareOneAllocation) {
  rt::Device d(options());
  const uint32_t before = d.memory().vk_allocations();
  std::vector<rt::Tensor> ts;
  for (int i = 0; i < 200; ++i) ts.emplace_back(d, std::vector<int64_t>{17 + i});
  EXPECT_LE(d.memory().vk_allocations(), before + 1) << "200 tensors must not mean 200 vkAllocateMemory calls";
  for (const auto& t : ts) {
    EXPECT_EQ(t.slice().offset % d.caps().storage_offset_alignment, 0u);
    EXPECT_EQ(t.slice().offset % d.caps().texel_offset_alignment, 0u);
  }
  for (size_t i = 1; i < ts.size(); ++i)  // slices are disjoint
    EXPECT_GE(ts[i].slice().offset, ts[i - 1].slice().offset + ts[i - 1].slice().size);
  EXPECT_EQ(d.validation_messages(), 0u);
}

TEST(Allocator, FreedSpaceCoalescesAndIsReused) {
  rt::DeviceOptions o = options();
  o.block_bytes = 1 << 20;
  rt::Device d(o);
  {
    std::vector<rt::Tensor> ts;
    for (int i = 0; i < 4; ++i) ts.emplace_back(d, std::vector<int64_t>{(1 << 18) / 4 - 64});
  }  // all four freed: the block is one free range again
  EXPECT_EQ(d.memory().bytes_in_use(), 0u);
  const uint32_t allocs = d.memory().vk_allocations();
  rt::Tensor big(d, {(1 << 20) / 4});  // needs the whole block
  EXPECT_EQ(d.memory().vk_allocations(), allocs) << "the coalesced block should be reused";
  EXPECT_EQ(big.slice().offset, 0u);
}

TEST(TensorView, ReadsAndWritesItsPartOfTheArenaAndFreesNothing) {
  rt::Device d(options());
  rt::Tensor arena(d, {4096});
  const size_t align = d.memory().alignment();
  arena.upload(std::vector<float>(4096, -1.0f));
  const size_t in_use = d.memory().bytes_in_use();
  {
    rt::Tensor v = rt::Tensor::view(d, arena.slice(), 2 * align, {100}, rt::DType::F32, "v");
    EXPECT_EQ(d.memory().bytes_in_use(), in_use);
    v.upload(iota(100, 1));
    EXPECT_EQ(v.download(), iota(100, 1));
  }
  EXPECT_EQ(d.memory().bytes_in_use(), in_use) << "a view frees nothing";
  const std::vector<float> all = arena.download();
  const size_t at = 2 * align / sizeof(float);
  for (size_t i = 0; i < all.size(); ++i) ASSERT_EQ(all[i], i >= at && i < at + 100 ? float(i - at + 1) : -1.0f) << i;
  EXPECT_THROW(rt::Tensor::view(d, arena.slice(), align / 2, {4}, rt::DType::F32, "misaligned"), rt::Error);
  EXPECT_THROW(rt::Tensor::view(d, arena.slice(), align, {4096}, rt::DType::F32, "too big"), rt::Error);
  EXPECT_EQ(d.validation_messages(), 0u);
}

TEST(TensorView, AStreamOrdersAWriteAfterTheReadsOfTheBytesItShares) {
  // x and y share bytes: y's write must wait for the read of x (write after read), or the
  // read sees y's values.
  rt::Device d(options());
  rt::Tensor arena(d, {1 << 16});
  rt::Tensor x = rt::Tensor::view(d, arena.slice(), 0, {1 << 15}, rt::DType::F32, "x");
  rt::Tensor y = rt::Tensor::view(d, arena.slice(), 0, {1 << 15}, rt::DType::F32, "y");
  rt::Tensor src(d, {1 << 15}), copy(d, {1 << 15});
  x.upload(iota(1 << 15, 1));
  src.upload(std::vector<float>(1 << 15, -5.0f));
  rt::Stream s(d);
  rt::ops::eltwise(s, rt::ops::EltOp::Relu, x, nullptr, copy, "read x");
  rt::ops::eltwise(s, rt::ops::EltOp::Relu, src, nullptr, y, "write y");
  s.run();
  EXPECT_EQ(copy.download(), iota(1 << 15, 1));
  EXPECT_EQ(x.download(), std::vector<float>(1 << 15, 0.0f));  // relu(-5) through the shared bytes
  EXPECT_GE(s.barrier_count(), 1u);
  EXPECT_EQ(d.validation_messages(), 0u);
}

TEST(Transfers, DirectAndStagedRoundTripsAgree) {
  for (bool staging : {false, true}) {
    rt::DeviceOptions o = options();
    o.force_staging = staging;
    rt::Device d(o);
    rt::Tensor a(d, {1000}), b(d, {1000}), c(d, {1000});
    a.upload(iota(1000));
    b.upload(iota(1000, 5));
    EXPECT_EQ(a.download(), iota(1000));
    if (staging) {
      EXPECT_EQ(a.slice().mapped, nullptr) << "forced staging must not map device memory";
    }
    rt::Stream s(d);
    rt::ops::eltwise(s, rt::ops::EltOp::Add, a, &b, c);
    s.run();
    const auto r = c.download();
    for (int i = 0; i < 1000; ++i) ASSERT_EQ(r[i], 2.0f * i + 5) << "staging=" << staging;
    EXPECT_EQ(d.validation_messages(), 0u);
  }
}

TEST(Transfers, SizeMismatchIsAnError) {
  rt::Device d(options());
  rt::Tensor a(d, {10}, rt::DType::F32, "weights");
  try {
    a.upload(iota(9));
    FAIL();
  } catch (const rt::Error& e) {
    EXPECT_NE(std::string(e.what()).find("weights"), std::string::npos);
  }
}

TEST(BufferRange, TensorsPastTheRangeLimitAreBoundAsSubRanges) {
  // One block larger than maxStorageBufferRange, with a tensor placed past that limit: each
  // binding is its own slice, so the kernel still sees only its tensor.
  rt::DeviceOptions o = options();
  rt::Device probe(o);
  const uint64_t limit = probe.caps().max_storage_buffer_range;
  if (limit > (uint64_t(1) << 30)) GTEST_SKIP() << "range limit too large to exceed cheaply";
  o.block_bytes = limit + (uint64_t(32) << 20);
  rt::Device d(o);
  rt::Tensor filler(d, {int64_t(limit / 4 + 1024)}, rt::DType::F32, "filler");
  rt::Tensor a(d, {4096}), b(d, {4096});
  ASSERT_EQ(a.slice().buffer, filler.slice().buffer);
  ASSERT_GT(a.slice().offset, limit);
  a.upload(iota(4096));
  rt::Stream s(d);
  rt::ops::eltwise(s, rt::ops::EltOp::Relu, a, nullptr, b);
  s.run();
  EXPECT_EQ(b.download(), iota(4096));
  EXPECT_EQ(d.validation_messages(), 0u);
}

TEST(BufferRange, BindingLargerThanTheLimitIsRejected) {
  rt::DeviceOptions o = options();
  o.tier = rt::Tier::Portable;  // storage-buffer bindings
  rt::Device d(o);
  const uint64_t limit = d.caps().max_storage_buffer_range;
  if (limit > (uint64_t(1) << 30)) GTEST_SKIP() << "range limit too large to exceed cheaply";
  rt::Tensor huge(d, {int64_t(limit / 4 + 16)}, rt::DType::F32, "huge"), out(d, {int64_t(limit / 4 + 16)});
  rt::Stream s(d);
  try {
    rt::ops::eltwise(s, rt::ops::EltOp::Relu, huge, nullptr, out);
    FAIL() << "expected an error";
  } catch (const rt::Error& e) {
    EXPECT_NE(std::string(e.what()).find("maxStorageBufferRange"), std::string::npos) << e.what();
  }
}

TEST(Half, ConversionsAreExactAndRoundToNearestEven) {
  EXPECT_EQ(rt::float_to_half(1.0f), 0x3c00);
  EXPECT_EQ(rt::float_to_half(-2.0f), 0xc000);
  EXPECT_EQ(rt::float_to_half(65504.0f), 0x7bff);
  EXPECT_EQ(rt::float_to_half(65520.0f), 0x7c00) << "rounds to infinity";
  EXPECT_EQ(rt::float_to_half(0.0f), 0x0000);
  EXPECT_EQ(rt::float_to_half(-0.0f), 0x8000);
  EXPECT_EQ(rt::float_to_half(5.9604645e-8f), 0x0001) << "smallest subnormal, 2^-24";
  EXPECT_EQ(rt::float_to_half(2.9802322e-8f), 0x0000) << "2^-25 ties to even (zero)";
  EXPECT_EQ(rt::float_to_half(1.0f + 1.0f / 2048), 0x3c00) << "tie rounds to even";
  EXPECT_EQ(rt::float_to_half(1.0f + 3.0f / 2048), 0x3c02) << "tie rounds to even";
  EXPECT_EQ(rt::half_to_float(0x3555), 0.333251953125f);
  EXPECT_EQ(rt::half_to_float(0x0001), 5.9604645e-8f);
  EXPECT_TRUE(std::isinf(rt::half_to_float(0x7c00)));
  EXPECT_TRUE(std::isnan(rt::half_to_float(rt::float_to_half(std::nanf("")))));
  for (uint32_t h = 0; h < 0x7c00; ++h)  // every finite half survives a round trip
    ASSERT_EQ(rt::float_to_half(rt::half_to_float(uint16_t(h))), h);
}

}  // namespace
}  // namespace odam::test
