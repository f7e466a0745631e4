#include "runtime/ops/attention.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "runtime/error.h"
#include "runtime/ops/op_support.h"

namespace odam::rt::ops {

namespace {

struct Operand {
  const Tensor* t;
  uint32_t offset, stride;
};

Operand check_operand(const std::string& name, const char* what, const AttnInput& in, uint64_t rows,
                      uint64_t channels) {
  if (!in.tensor) throw Error(name + ": attention needs a " + what + " tensor");
  const uint64_t stride = in.row_stride ? in.row_stride : channels;
  if (in.col_offset + channels > stride)
    throw Error(name + ": " + what + " columns " + std::to_string(in.col_offset) + ".." +
                std::to_string(in.col_offset + channels) + " do not fit in a row of " + std::to_string(stride));
  expect_numel("attention", *in.tensor, int64_t(rows * stride));
  expect_dtype("attention", *in.tensor, DType::F32);
  return {in.tensor, in.col_offset, uint32_t(stride)};
}

}  // namespace

namespace {

// 0: no mask, 1: key-padding mask, 2: key weights (shaders/attention.comp's HAS_MASK).
enum class KeyMode : uint32_t { None = 0, Mask = 1, Weights = 2 };

void check_shape(const AttentionShape& sh, const std::string& name) {
  if (sh.batch == 0 || sh.heads == 0 || sh.head_dim == 0) throw Error(name + ": attention shape has a zero dimension");
  if (sh.head_dim > 128) throw Error(name + ": head_dim " + std::to_string(sh.head_dim) + " above 128");
}

void check_no_overlap(std::initializer_list<const Tensor*> inputs, const Tensor& out, const std::string& name) {
  for (const Tensor* in : inputs) {
    if (!in) continue;
    const BufferSlice &a = in->slice(), &o = out.slice();
    if (a.buffer == o.buffer && a.offset < o.offset + o.size && o.offset < a.offset + a.size)
      throw Error(name + ": output '" + out.name() + "' overlaps input '" + in->name() + "'");
  }
}

// Records the dispatch: grid x covers q_len queries, y the heads, z the batch. `keys` is the
// mask or the key weights (unread with KeyMode::None), `segments` the sequence table (unread
// unless segmented).
void record(Stream& s, const Operand& oq, const Operand& ok, const Operand& ov, KeyMode mode, const Tensor* keys,
            const Tensor* segments, Tensor& out, const AttentionShape& sh, const std::string& name) {
  const bool cpu = s.device().tier() == Tier::CpuDriver;
  const bool interleaved = sh.layout == HeadLayout::Interleaved;
  const bool segmented = segments != nullptr;
  const float scale = sh.scale != 0 ? sh.scale : 1.0f / std::sqrt(float(sh.head_dim));
  // Segmented: the lengths come from the table, so no shape constant may bake them in.
  std::vector<uint32_t> constants{segmented ? 0u : shape_constant(s, sh.q_len),
                                  segmented ? 0u : shape_constant(s, sh.kv_len),
                                  shape_constant(s, sh.heads),
                                  shape_constant(s, oq.offset),
                                  shape_constant(s, oq.stride),
                                  shape_constant(s, ok.offset),
                                  shape_constant(s, ok.stride),
                                  shape_constant(s, ov.offset),
                                  shape_constant(s, ov.stride),
                                  sh.head_dim,
                                  interleaved ? 1u : 0u,
                                  uint32_t(mode),
                                  spec_float(scale),
                                  segmented ? 1u : 0u};
  struct {
    uint32_t q_len, kv_len, heads, q_off, q_stride, k_off, k_stride, v_off, v_stride;
  } push{sh.q_len, sh.kv_len, sh.heads, oq.offset, oq.stride, ok.offset, ok.stride, ov.offset, ov.stride};
  const Tensor& mask = keys ? *keys : *oq.t;           // unread without a mask or weights
  const Tensor& table = segments ? *segments : *oq.t;  // unread unless segmented
  const uint32_t d4 = (sh.head_dim + 3) / 4;

  if (cpu) {
    // rgba32f texels need every head row of K and V to start on a multiple of 4 floats.
    const bool vec4 = !interleaved && sh.head_dim % 4 == 0 && ok.offset % 4 == 0 && ok.stride % 4 == 0 &&
                      ov.offset % 4 == 0 && ov.stride % 4 == 0;
    const uint32_t sg = s.device().caps().subgroup_size;
    const uint32_t local = ceil_div(32, sg) * sg;  // whole subgroups: the shader shuffles
    constants.insert(constants.end(), {vec4 ? 1u : 0u, sg});
    // Bindings 3 and 4 (K and V as rgba32f) are read only when vec4. They are bound with the
    // format the shader declares either way; a view reaching the end of its tensor covers the
    // slice's padding, so even a tensor shorter than one texel has one.
    const BindingKind k4 = BindingKind::TexelRGBA32F;
    const BindingKind r = BindingKind::TexelR32F;
    const Kernel& kern = s.device().pipelines().get({variant(s, "attention"),
                                                     {r, r, r, k4, k4, r, BindingKind::Storage, r},
                                                     sizeof(push),
                                                     {local, 1, 1},
                                                     constants});
    s.dispatch(kern,
               {Arg(*oq.t, Access::Read), Arg(*ok.t, Access::Read), Arg(*ov.t, Access::Read), Arg(*ok.t, Access::Read),
                Arg(*ov.t, Access::Read), Arg(mask, Access::Read), Arg(out, Access::Write), Arg(table, Access::Read)},
               push, {ceil_div(sh.q_len, local), sh.heads, sh.batch}, name);
    return;
  }
  // K and V tiles in shared memory: 2 * tile * d4 * 16 bytes <= 16 KiB.
  const uint32_t local = 64, tile = std::min<uint32_t>(64, 512 / d4);
  constants.push_back(tile);
  const BindingKind b = BindingKind::Storage;
  const Kernel& kern =
      s.device().pipelines().get({variant(s, "attention"), {b, b, b, b, b, b}, sizeof(push), {local, 1, 1}, constants});
  s.dispatch(kern,
             {Arg(*oq.t, Access::Read), Arg(*ok.t, Access::Read), Arg(*ov.t, Access::Read), Arg(mask, Access::Read),
              Arg(out, Access::Write), Arg(table, Access::Read)},
             push, {ceil_div(sh.q_len, local), sh.heads, sh.batch}, name);
}

}  // namespace

void attention(Stream& s, AttnInput q, AttnInput k, AttnInput v, const Tensor* key_padding_mask, Tensor& out,
               const AttentionShape& sh, const std::string& name) {
  check_shape(sh, name);
  if (sh.q_len == 0 || sh.kv_len == 0) throw Error(name + ": attention shape has a zero dimension");
  // 64-bit until the sizes are known to match real tensors, which keep every index in 32 bits.
  const uint64_t channels = uint64_t(sh.heads) * sh.head_dim;
  const Operand oq = check_operand(name, "q", q, uint64_t(sh.batch) * sh.q_len, channels);
  const Operand ok = check_operand(name, "k", k, uint64_t(sh.batch) * sh.kv_len, channels);
  const Operand ov = check_operand(name, "v", v, uint64_t(sh.batch) * sh.kv_len, channels);
  expect_numel("attention", out, int64_t(uint64_t(sh.batch) * sh.q_len * channels));
  expect_dtype("attention", out, DType::F32);
  if (key_padding_mask) {
    expect_numel("attention", *key_padding_mask, int64_t(sh.batch) * sh.kv_len);
    expect_dtype("attention", *key_padding_mask, DType::F32);
  }
  check_no_overlap({oq.t, ok.t, ov.t, key_padding_mask}, out, name);
  record(s, oq, ok, ov, key_padding_mask ? KeyMode::Mask : KeyMode::None, key_padding_mask, nullptr, out, sh, name);
}

void segmented_attention(Stream& s, AttnInput q, AttnInput k, AttnInput v, const AttentionSegments& seg, Tensor& out,
                         const AttentionShape& shape, const std::string& name) {
  check_shape(shape, name);
  if (!seg.blocks || !seg.key_weights) throw Error(name + ": segmented attention needs blocks and key weights");
  if (seg.rows == 0) throw Error(name + ": segmented attention over no rows");
  const uint64_t channels = uint64_t(shape.heads) * shape.head_dim;
  const Operand oq = check_operand(name, "q", q, seg.rows, channels);
  const Operand ok = check_operand(name, "k", k, seg.rows, channels);
  const Operand ov = check_operand(name, "v", v, seg.rows, channels);
  expect_numel("segmented_attention", out, int64_t(uint64_t(seg.rows) * channels));
  expect_dtype("segmented_attention", out, DType::F32);
  expect_numel("segmented_attention", *seg.blocks, int64_t(shape.batch) * 3);
  expect_dtype("segmented_attention", *seg.blocks, DType::F32);
  expect_numel("segmented_attention", *seg.key_weights, int64_t(seg.rows));
  expect_dtype("segmented_attention", *seg.key_weights, DType::F32);
  check_no_overlap({oq.t, ok.t, ov.t, seg.blocks, seg.key_weights}, out, name);
  AttentionShape sh = shape;
  sh.q_len = sh.kv_len = kSegmentQueries;  // the grid; the shader reads each item's rows
  record(s, oq, ok, ov, KeyMode::Weights, seg.key_weights, seg.blocks, out, sh, name);
}

std::vector<float> segment_query_blocks(const std::vector<float>& sequences, size_t items) {
  std::vector<float> blocks;
  for (size_t b = 0; b + 1 < sequences.size(); b += 2)
    for (uint32_t q = 0; q < uint32_t(sequences[b + 1]); q += kSegmentQueries)
      blocks.insert(blocks.end(), {sequences[b], sequences[b + 1], float(q)});
  if (blocks.size() > items * 3)
    throw Error("segment_query_blocks: " + std::to_string(blocks.size() / 3) + " blocks for a table of " +
                std::to_string(items));
  blocks.resize(items * 3, 0.0f);
  return blocks;
}

}  // namespace odam::rt::ops
