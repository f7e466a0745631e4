// Fused attention against the Eigen reference, over tiers and shape paths (fp32 storage): both
// head layouts, the key-padding mask, q/k/v as column blocks of one projection output.
#include <cstdio>

#include "reference/attention.h"
#include "runtime/error.h"
#include "runtime/ops/attention.h"
#include "tests/support/vulkan_test.h"

namespace odam::test {
namespace {

using rt::ops::HeadLayout;

// A product over head_dim, a softmax and a weighted sum over kv_len: a few fp32 roundings.
constexpr double kTol = 1e-5;

struct Case {
  uint32_t batch, q_len, kv_len, heads, head_dim;
  HeadLayout layout;
};

std::string describe(const Case& c) {
  return "b" + std::to_string(c.batch) + " q" + std::to_string(c.q_len) + " kv" + std::to_string(c.kv_len) + " h" +
         std::to_string(c.heads) + "x" + std::to_string(c.head_dim) +
         (c.layout == HeadLayout::Interleaved ? " interleaved" : " contiguous");
}

rt::ops::AttentionShape shape_of(const Case& c, float scale = 0) {
  return {c.batch, c.q_len, c.kv_len, c.heads, c.head_dim, c.layout, scale};
}
ref::AttnShape ref_shape(const Case& c, float scale = 0) {
  return {int(c.batch), int(c.q_len), int(c.kv_len), int(c.heads), int(c.head_dim), c.layout == HeadLayout::Interleaved,
          scale};
}

class AttentionTest : public KernelTest {
 protected:
  // Separate dense q, k, v; values in [-2, 2) so the softmax is far from uniform.
  void check_dense(const Case& c, const std::vector<float>& mask, uint32_t seed, float scale = 0) {
    const int64_t ch = c.heads * c.head_dim;
    const auto q = random_values(size_t(c.batch) * c.q_len * ch, seed, -2, 2);
    const auto k = random_values(size_t(c.batch) * c.kv_len * ch, seed + 1, -2, 2);
    const auto v = random_values(size_t(c.batch) * c.kv_len * ch, seed + 2, -2, 2);
    auto tq = tensor(q, {c.batch * c.q_len, ch}, "q");
    auto tk = tensor(k, {c.batch * c.kv_len, ch}, "k");
    auto tv = tensor(v, {c.batch * c.kv_len, ch}, "v");
    rt::Tensor tm;
    if (!mask.empty()) tm = tensor(mask, {c.batch, c.kv_len}, "mask");
    auto out = zeros({c.batch * c.q_len, ch});
    rt::Stream s(device(), stream_options());
    rt::ops::attention(s, {&tq}, {&tk}, {&tv}, mask.empty() ? nullptr : &tm, out, shape_of(c, scale));
    s.run();
    expect_close(out.download(), ref::attention({&q}, {&k}, {&v}, mask, ref_shape(c, scale)), kTol, describe(c));
  }
};

TEST_P(AttentionTest, MatchesReference) {
  // Lengths 1 and not multiples of the workgroup or key block; head_dim 4-aligned or not.
  const Case cases[] = {{1, 1, 1, 1, 32, HeadLayout::Contiguous},    {1, 7, 33, 4, 64, HeadLayout::Interleaved},
                        {2, 100, 33, 8, 32, HeadLayout::Contiguous}, {1, 33, 100, 1, 7, HeadLayout::Contiguous},
                        {2, 7, 1, 3, 5, HeadLayout::Interleaved},    {1, 9, 70, 2, 128, HeadLayout::Contiguous},
                        {1, 65, 17, 2, 16, HeadLayout::Contiguous}};
  uint32_t seed = 1;
  for (const Case& c : cases) check_dense(c, {}, seed += 3);
}

// A large scale: peaked softmax whose running max jumps by tens along the keys.
TEST_P(AttentionTest, ExplicitScale) { check_dense({1, 20, 45, 2, 16, HeadLayout::Contiguous}, {}, 50, 2.0f); }

TEST_P(AttentionTest, KeyPaddingMask) {
  // Batch 0 masks a scattered third of its keys, batch 1 every key (its queries get zeros),
  // batch 2 all but the last key.
  for (HeadLayout layout : {HeadLayout::Contiguous, HeadLayout::Interleaved}) {
    const Case c{3, 13, 37, 2, 32, layout};
    std::vector<float> mask(size_t(c.batch) * c.kv_len, 0.0f);
    for (uint32_t j = 0; j < c.kv_len; ++j) {
      mask[j] = j % 3 == 1 ? 1.0f : 0.0f;
      mask[c.kv_len + j] = 1.0f;
      mask[2 * c.kv_len + j] = j + 1 < c.kv_len ? 1.0f : 0.0f;
    }
    check_dense(c, mask, 60);
  }
}

TEST_P(AttentionTest, ColumnBlocksOfOneProjection) {
  // Self-attention on one [tokens, stride] projection output, q/k/v at column offsets; the odd
  // head_dim and padded stride leave K/V rows unaligned to 4 floats.
  struct Packed {
    Case c;
    uint32_t stride;
  };
  const Packed packs[] = {{{2, 30, 30, 4, 16, HeadLayout::Contiguous}, 3 * 64},
                          {{1, 15, 15, 2, 32, HeadLayout::Contiguous}, 3 * 64 + 2},
                          {{1, 21, 21, 2, 7, HeadLayout::Interleaved}, 3 * 14 + 1}};
  uint32_t seed = 70;
  for (const auto& [c, stride] : packs) {
    const uint32_t ch = c.heads * c.head_dim, tokens = c.batch * c.q_len;
    const auto qkv = random_values(size_t(tokens) * stride, seed++, -2, 2);
    auto t = tensor(qkv, {tokens, stride}, "qkv");
    auto out = zeros({tokens, ch});
    rt::Stream s(device(), stream_options());
    rt::ops::attention(s, {&t, 0, stride}, {&t, ch, stride}, {&t, 2 * ch, stride}, nullptr, out, shape_of(c));
    s.run();
    const int st = int(stride), n = int(ch);
    expect_close(out.download(), ref::attention({&qkv, 0, st}, {&qkv, n, st}, {&qkv, 2 * n, st}, {}, ref_shape(c)),
                 kTol, "packed " + describe(c));
  }
  // Cross-attention: q dense, k and v column blocks of one [kv, 2C] tensor.
  const Case c{2, 9, 40, 8, 32, HeadLayout::Contiguous};
  const uint32_t ch = c.heads * c.head_dim;
  const auto q = random_values(size_t(c.batch) * c.q_len * ch, 80, -2, 2);
  const auto kv = random_values(size_t(c.batch) * c.kv_len * 2 * ch, 81, -2, 2);
  auto tq = tensor(q, {c.batch * c.q_len, ch}, "q");
  auto tkv = tensor(kv, {c.batch * c.kv_len, 2 * ch}, "kv");
  auto out = zeros({c.batch * c.q_len, ch});
  rt::Stream s(device(), stream_options());
  rt::ops::attention(s, {&tq}, {&tkv, 0, 2 * ch}, {&tkv, ch, 2 * ch}, nullptr, out, shape_of(c));
  s.run();
  const int n = int(ch);
  expect_close(out.download(), ref::attention({&q}, {&kv, 0, 2 * n}, {&kv, n, 2 * n}, {}, ref_shape(c)), kTol,
               "cross " + describe(c));
}

// Packed sequences of different lengths in one dispatch, each key weighted: the same as each
// sequence alone with every key repeated as often as its weight (ODAM's fuser folding a track's
// identical padding rows into one). Rows past the last sequence are left alone.
TEST_P(AttentionTest, SegmentedMatchesRepeatedKeys) {
  const uint32_t heads = 4;
  for (const uint32_t head_dim : {8u, 64u}) {
    const uint32_t lengths[] = {1, 2, 37, 100, 5, 33};
    const uint32_t ch = heads * head_dim, spare = 3;
    uint32_t rows = spare;
    std::vector<float> segments;
    for (uint32_t l : lengths) segments.insert(segments.end(), {float(rows - spare), float(l)}), rows += l;
    // q | k | v as column blocks of one [rows, 3 ch] projection, as the fuser has them.
    const auto qkv = random_values(size_t(rows) * 3 * ch, 7 + head_dim, -2, 2);
    std::vector<float> weights(rows, 1.0f);
    for (size_t b = 0; b < std::size(lengths); ++b)
      weights[size_t(segments[2 * b] + segments[2 * b + 1]) - 1] = float(b + 1);  // the last row of each counts b + 1
    auto t = tensor(qkv, {rows, 3 * ch}, "qkv");
    // Blocks of 32 queries (11 here), then two empty items.
    const std::vector<float> blocks = rt::ops::segment_query_blocks(segments, 13);
    EXPECT_EQ(blocks[10 * 3 + 1], 33.0f);  // the last sequence's second block: its 33rd query
    EXPECT_EQ(blocks[10 * 3 + 2], 32.0f);
    EXPECT_EQ(blocks[11 * 3 + 1], 0.0f);
    auto tseg = tensor(blocks, {13, 3}, "blocks");
    auto tw = tensor(weights, {rows}, "weights");
    auto out = tensor(std::vector<float>(size_t(rows) * ch, 7.0f), {rows, ch}, "out");
    rt::Stream s(device(), stream_options());
    const rt::ops::AttentionShape sh{13, 0, 0, heads, head_dim, HeadLayout::Interleaved};
    rt::ops::segmented_attention(s, {&t, 0, 3 * ch}, {&t, ch, 3 * ch}, {&t, 2 * ch, 3 * ch}, {&tseg, &tw, rows}, out,
                                 sh);
    s.run();
    const std::vector<float> got = out.download();
    for (size_t b = 0; b < std::size(lengths); ++b) {
      const uint32_t first = uint32_t(segments[2 * b]), len = lengths[b];
      std::vector<float> q, k, v;
      for (uint32_t r = first; r < first + len; ++r) {
        const float* row = &qkv[size_t(r) * 3 * ch];
        q.insert(q.end(), row, row + ch);
        for (int rep = 0; rep < int(weights[r]); ++rep) {
          k.insert(k.end(), row + ch, row + 2 * ch);
          v.insert(v.end(), row + 2 * ch, row + 3 * ch);
        }
      }
      const int kv = int(k.size() / ch);
      const std::vector<double> want =
          ref::attention({&q}, {&k}, {&v}, {}, {1, int(len), kv, int(heads), int(head_dim), true, 0});
      expect_close(std::vector<float>(got.begin() + long(first) * ch, got.begin() + long(first + len) * ch), want, kTol,
                   "sequence " + std::to_string(b) + " head_dim " + std::to_string(head_dim));
    }
    for (size_t i = size_t(rows - spare) * ch; i < got.size(); ++i) ASSERT_EQ(got[i], 7.0f) << "row of no sequence";
  }
}

TEST_P(AttentionTest, RejectsBadArguments) {
  auto a = zeros({4, 64}, "a");
  auto out = zeros({4, 64}, "out");
  rt::Stream s(device(), stream_options());
  const rt::ops::AttentionShape sh{1, 4, 4, 2, 32};
  EXPECT_THROW(rt::ops::attention(s, {&a}, {&a}, {&a}, nullptr, a, sh), rt::Error);       // out overlaps q
  EXPECT_THROW(rt::ops::attention(s, {&a, 8}, {&a}, {&a}, nullptr, out, sh), rt::Error);  // columns past the row
  EXPECT_THROW(rt::ops::attention(s, {&a}, {&a}, {&a}, nullptr, out, {1, 4, 4, 1, 64 * 3}), rt::Error);
  EXPECT_THROW(rt::ops::attention(s, {&a}, {&a}, {&a}, &a, out, sh), rt::Error);  // mask is [batch, kv_len]
}

// The DETR encoder's self-attention (850 tokens, 8 heads x 32), once, on the cpu tier.
// The full-size DETR encoder shape, once: on the cpu tier with specialized shapes.
class AttentionFullSizeTest : public AttentionTest {};

TEST_P(AttentionFullSizeTest, DetrEncoderShape) {
  const Case c{1, 850, 850, 8, 32, HeadLayout::Contiguous};
  const int64_t ch = c.heads * c.head_dim;
  const auto q = random_values(c.q_len * ch, 90, -2, 2), k = random_values(c.kv_len * ch, 91, -2, 2),
             v = random_values(c.kv_len * ch, 92, -2, 2);
  auto tq = tensor(q, {c.q_len, ch}, "q"), tk = tensor(k, {c.kv_len, ch}, "k"), tv = tensor(v, {c.kv_len, ch}, "v");
  auto out = zeros({c.q_len, ch});
  rt::Stream s(device(), {true, rt::ShapeMode::Specialize});
  rt::ops::attention(s, {&tq}, {&tk}, {&tv}, nullptr, out, shape_of(c));
  s.run();
  expect_close(out.download(), ref::attention({&q}, {&k}, {&v}, {}, ref_shape(c)), kTol, describe(c));
  s.run();  // timed again: the first run also woke the driver's worker threads
  const double ms = s.timings().empty() ? s.wall_ms() : s.timings()[0].gpu_ms;
  const double gflops = 4.0 * c.q_len * c.kv_len * ch / (ms * 1e6);
  std::printf("attention %s: %.2f ms, %.1f GFLOP/s\n", describe(c).c_str(), ms, gflops);
  RecordProperty("gflops", std::to_string(gflops));
}

INSTANTIATE_TEST_SUITE_P(Configs, AttentionTest, ::testing::ValuesIn(fp32_configs()), config_name);
INSTANTIATE_TEST_SUITE_P(CpuTier, AttentionFullSizeTest,
                         ::testing::Values(KernelConfig{rt::Tier::CpuDriver, rt::ShapeMode::Specialize, false}),
                         config_name);

}  // namespace
}  // namespace odam::test
