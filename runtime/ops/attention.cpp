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

void attention(Stream& s, AttnInput q, AttnInput k, AttnInput v, const Tensor* key_padding_mask, Tensor& out,
               const AttentionShape& sh, const std::string& name) {
  if (sh.batch == 0 || sh.q_len == 0 || sh.kv_len == 0 || sh.heads == 0 || sh.head_dim == 0)
    throw Error(name + ": attention shape has a zero dimension");
  if (sh.head_dim > 128) throw Error(name + ": head_dim " + std::to_string(sh.head_dim) + " above 128");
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
  for (const Tensor* in : {oq.t, ok.t, ov.t, key_padding_mask}) {
    if (!in) continue;
    const BufferSlice &a = in->slice(), &o = out.slice();
    if (a.buffer == o.buffer && a.offset < o.offset + o.size && o.offset < a.offset + a.size)
      throw Error(name + ": output '" + out.name() + "' overlaps input '" + in->name() + "'");
  }

  const bool cpu = s.device().tier() == Tier::CpuDriver;
  const bool interleaved = sh.layout == HeadLayout::Interleaved;
  const float scale = sh.scale != 0 ? sh.scale : 1.0f / std::sqrt(float(sh.head_dim));
  std::vector<uint32_t> constants{shape_constant(s, sh.q_len),
                                  shape_constant(s, sh.kv_len),
                                  shape_constant(s, sh.heads),
                                  shape_constant(s, oq.offset),
                                  shape_constant(s, oq.stride),
                                  shape_constant(s, ok.offset),
                                  shape_constant(s, ok.stride),
                                  shape_constant(s, ov.offset),
                                  shape_constant(s, ov.stride),
                                  sh.head_dim,
                                  interleaved ? 1u : 0u,
                                  key_padding_mask ? 1u : 0u,
                                  spec_float(scale)};
  struct {
    uint32_t q_len, kv_len, heads, q_off, q_stride, k_off, k_stride, v_off, v_stride;
  } push{sh.q_len, sh.kv_len, sh.heads, oq.offset, oq.stride, ok.offset, ok.stride, ov.offset, ov.stride};
  const Tensor& mask = key_padding_mask ? *key_padding_mask : *oq.t;  // unread without a mask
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
    const Kernel& kern = s.device().pipelines().get(
        {variant(s, "attention"), {r, r, r, k4, k4, r, BindingKind::Storage}, sizeof(push), {local, 1, 1}, constants});
    s.dispatch(kern,
               {Arg(*oq.t, Access::Read), Arg(*ok.t, Access::Read), Arg(*ov.t, Access::Read), Arg(*ok.t, Access::Read),
                Arg(*ov.t, Access::Read), Arg(mask, Access::Read), Arg(out, Access::Write)},
               push, {ceil_div(sh.q_len, local), sh.heads, sh.batch}, name);
    return;
  }
  // K and V tiles in shared memory: 2 * tile * d4 * 16 bytes <= 16 KiB.
  const uint32_t local = 64, tile = std::min<uint32_t>(64, 512 / d4);
  constants.push_back(tile);
  const BindingKind b = BindingKind::Storage;
  const Kernel& kern =
      s.device().pipelines().get({variant(s, "attention"), {b, b, b, b, b}, sizeof(push), {local, 1, 1}, constants});
  s.dispatch(kern,
             {Arg(*oq.t, Access::Read), Arg(*ok.t, Access::Read), Arg(*ov.t, Access::Read), Arg(mask, Access::Read),
              Arg(out, Access::Write)},
             push, {ceil_div(sh.q_len, local), sh.heads, sh.batch}, name);
}

}  // namespace odam::rt::ops
