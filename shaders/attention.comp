// odam-variants: portable cpu
// Fused multi-head attention, one dispatch: out[b, i, head h] = softmax(scale q_i k^T + mask) v.
// Online softmax: each query keeps a running max and sum and rescales its accumulator when the
// max grows, so no q_len x kv_len scores ever reach memory. One query per invocation; a
// workgroup's queries share one (batch, head) and walk the keys together. Scores are in base 2
// (q is pre-scaled by scale * log2(e)).
//   cpu tier: each key row is loaded once per subgroup, spread over the lanes, and broadcast
//     chunk by chunk with shuffles (rgba32f texels when rows are 4-float aligned, else r32f);
//     keys go in blocks of KB with one rescale per block.
//   portable tier: K/V tiles of TILE_K keys are staged in shared memory, read as broadcasts.
// HAS_MASK 1: a key-padding mask (non-zero ignores the key). HAS_MASK 2: key weights, each key
// counting as many times as its weight (0 ignores it), so one row can stand for identical ones.
// SEGMENTED: batch item b is a block of up to QBLOCK queries of a packed self-attention sequence:
// rows segb[3b] (first row) .. + segb[3b + 1] (rows) of q, k, v and out, the block's queries from
// row segb[3b + 2] of the sequence on; they attend over the sequence's rows only. An item of 0
// rows does nothing. Blocks rather than whole sequences, so that a short sequence costs one
// workgroup per head, not as many as the longest needs.
#version 450
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_control_flow_attributes : require
#extension GL_KHR_shader_subgroup_shuffle : enable
#include "common.glsl"

layout(constant_id = 3) const uint SPEC_Q_LEN = 0;
layout(constant_id = 4) const uint SPEC_KV_LEN = 0;
layout(constant_id = 5) const uint SPEC_HEADS = 0;
layout(constant_id = 6) const uint SPEC_Q_OFF = 0;
layout(constant_id = 7) const uint SPEC_Q_STRIDE = 0;
layout(constant_id = 8) const uint SPEC_K_OFF = 0;
layout(constant_id = 9) const uint SPEC_K_STRIDE = 0;
layout(constant_id = 10) const uint SPEC_V_OFF = 0;
layout(constant_id = 11) const uint SPEC_V_STRIDE = 0;
// Register arrays are sized by HEAD_DIM; the default only has to compile.
layout(constant_id = 12) const uint HEAD_DIM = 32;
layout(constant_id = 13) const uint INTERLEAVED = 0;  // channel d * heads + h, else h * HEAD_DIM + d
layout(constant_id = 14) const uint HAS_MASK = 0;  // 0 none, 1 key-padding mask, 2 key weights
layout(constant_id = 15) const float SCALE = 1.0;
layout(constant_id = 16) const uint SEGMENTED = 0;
const uint QBLOCK = 32u;  // queries per segmented item: rt::ops::kSegmentQueries
#ifdef TIER_CPU
layout(constant_id = 17) const uint VEC4 = 0;  // K/V rows through the rgba32f views
layout(constant_id = 18) const uint SG = 8;    // subgroup size
#else
layout(constant_id = 17) const uint TILE_K = 64;  // keys per shared-memory tile
#endif

layout(push_constant) uniform Push {
  uint q_len, kv_len, heads, q_off, q_stride, k_off, k_stride, v_off, v_stride;
} pc;

const uint D4 = (HEAD_DIM + 3u) / 4u;
const float M0 = -1e30;  // running max before any key: finite, so exp2(M0 - max) is 0, never NaN
const float LOG2E = 1.4426950408889634;

DECLARE_INPUT(0, qb);
DECLARE_INPUT(1, kb);
DECLARE_INPUT(2, vb);
#ifdef TIER_CPU
layout(binding = 3, rgba32f) uniform readonly imageBuffer kb4;
layout(binding = 4, rgba32f) uniform readonly imageBuffer vb4;
DECLARE_INPUT(5, maskb);
DECLARE_OUTPUT(6, dst);
DECLARE_INPUT(7, segb);
#else
DECLARE_INPUT(3, maskb);
DECLARE_OUTPUT(4, dst);
DECLARE_INPUT(5, segb);
#endif

uint heads;
uint channel(uint h, uint d) { return INTERLEAVED != 0u ? d * heads + h : h * HEAD_DIM + d; }

#ifdef TIER_CPU
const uint KB = 8u;
// The current key (or value) row: slot s of lane l holds texel (VEC4) or element s * SG + l.
const uint NS4 = (D4 + SG - 1u) / SG, NS1 = (HEAD_DIM + SG - 1u) / SG;
vec4 row4[NS4];
float row1[NS1];
#define DEFINE_LOAD_ROW(fn, img4, img1)                                                            \
  void fn(uint row, uint h) {                                                                      \
    const uint lane = gl_SubgroupInvocationID;                                                     \
    if (VEC4 != 0u) {                                                                              \
      [[unroll]] for (uint s = 0; s < NS4; ++s)                                                    \
        row4[s] = imageLoad(img4, int((row + h * HEAD_DIM) / 4u + min(s * SG + lane, D4 - 1u)));   \
    } else {                                                                                       \
      [[unroll]] for (uint s = 0; s < NS1; ++s)                                                    \
        row1[s] = imageLoad(img1, int(row + channel(h, min(s * SG + lane, HEAD_DIM - 1u)))).x;     \
    }                                                                                              \
  }
DEFINE_LOAD_ROW(load_k_row, kb4, kb)
DEFINE_LOAD_ROW(load_v_row, vb4, vb)

// Dims 4c..4c+3 of the loaded row (zero past HEAD_DIM), in every lane.
vec4 row_chunk(uint c) {
  if (VEC4 != 0u) return subgroupShuffle(row4[c / SG], c % SG);
  vec4 v = vec4(0.0);
  [[unroll]] for (uint e = 0; e < 4u; ++e)
    if (4u * c + e < HEAD_DIM) v[e] = subgroupShuffle(row1[(4u * c + e) / SG], (4u * c + e) % SG);
  return v;
}
#else
shared vec4 ks[TILE_K * D4], vs[TILE_K * D4];
#endif

uint kv_len, key0, k_off, k_stride, v_off, v_stride;
vec4 q[D4], acc[D4];
float m = M0, l = 0.0;  // running max (base 2) and sum of exp2(score - m)

#ifdef TIER_CPU
// Keys jb .. jb + KB - 1, those past kv_len ignored. Lanes run in lockstep, so the accumulator
// is rescaled once per block rather than whenever some lane's max grows.
void attend_block(uint h, uint jb) {
  float s[KB], w[KB];
  bool keep[KB];
  float mb = m;
  [[unroll]] for (uint t = 0; t < KB; ++t) {
    const uint j = min(jb + t, kv_len - 1u);
    load_k_row(k_off + (key0 + j) * k_stride, h);
    float qk = 0.0;
    [[unroll]] for (uint c = 0; c < D4; ++c) qk += dot(q[c], row_chunk(c));
    keep[t] = jb + t < kv_len;
    w[t] = 1.0;
    if (HAS_MASK == 1u) keep[t] = keep[t] && LOAD(maskb, key0 + j) == 0.0;
    if (HAS_MASK == 2u) {
      w[t] = LOAD(maskb, key0 + j);
      keep[t] = keep[t] && w[t] > 0.0;
    }
    s[t] = keep[t] ? qk : M0;
    mb = max(mb, s[t]);
  }
  const float rescale = exp2(m - mb);
  l *= rescale;
  [[unroll]] for (uint c = 0; c < D4; ++c) acc[c] *= rescale;
  [[unroll]] for (uint t = 0; t < KB; ++t) {
    const float p = keep[t] ? w[t] * exp2(s[t] - mb) : 0.0;
    l += p;
    load_v_row(v_off + (key0 + min(jb + t, kv_len - 1u)) * v_stride, h);
    [[unroll]] for (uint c = 0; c < D4; ++c) acc[c] += p * row_chunk(c);
  }
  m = mb;
}
#else
// Key jj of the staged tile. The accumulator is rescaled only when this query's max grows,
// which soon becomes rare; a masked key is skipped by the whole workgroup.
void attend_key(uint jj, uint j) {
  if (HAS_MASK == 1u && LOAD(maskb, key0 + j) != 0.0) return;
  const float w = HAS_MASK == 2u ? LOAD(maskb, key0 + j) : 1.0;
  if (!(w > 0.0)) return;
  float qk = 0.0;
  [[unroll]] for (uint c = 0; c < D4; ++c) qk += dot(q[c], ks[jj * D4 + c]);
  if (qk > m) {
    const float rescale = exp2(m - qk);
    l *= rescale;
    [[unroll]] for (uint c = 0; c < D4; ++c) acc[c] *= rescale;
    m = qk;
  }
  const float p = w * exp2(qk - m);
  l += p;
  [[unroll]] for (uint c = 0; c < D4; ++c) acc[c] += p * vs[jj * D4 + c];
}
#endif

void main() {
  uint q_len = SHAPE(SPEC_Q_LEN, pc.q_len);
  kv_len = SHAPE(SPEC_KV_LEN, pc.kv_len);
  heads = SHAPE(SPEC_HEADS, pc.heads);
  const uint q_off = SHAPE(SPEC_Q_OFF, pc.q_off), q_stride = SHAPE(SPEC_Q_STRIDE, pc.q_stride);
  k_off = SHAPE(SPEC_K_OFF, pc.k_off);
  k_stride = SHAPE(SPEC_K_STRIDE, pc.k_stride);
  v_off = SHAPE(SPEC_V_OFF, pc.v_off);
  v_stride = SHAPE(SPEC_V_STRIDE, pc.v_stride);
  const uint h = gl_WorkGroupID.y, b = gl_WorkGroupID.z;
  uint i = gl_WorkGroupID.x * WG_X + gl_LocalInvocationID.x;
  // Rows of this batch item's queries (and keys) begin at row0 (q, out) and key0 (k, v).
  uint row0 = b * q_len;
  key0 = b * kv_len;
  if (SEGMENTED != 0u) {
    row0 = key0 = uint(LOAD(segb, 3u * b));
    kv_len = uint(LOAD(segb, 3u * b + 1u));
    const uint q0 = uint(LOAD(segb, 3u * b + 2u));
    // The whole workgroup at once (uniform, before any barrier): an empty item, or past the block.
    if (kv_len == 0u || q0 >= kv_len || gl_WorkGroupID.x * WG_X >= min(kv_len - q0, QBLOCK)) return;
    i += q0;
    q_len = min(kv_len, q0 + QBLOCK);
  }
#ifdef TIER_CPU
  if (i - gl_SubgroupInvocationID >= q_len) return;  // the whole subgroup is past the last query
#endif
  // Other tail invocations compute a duplicate query and store nothing: the cpu tier's shuffles
  // need the whole subgroup, the portable tier's barriers the whole workgroup.
  const uint qi = min(i, q_len - 1u);

  const uint qrow = q_off + (row0 + qi) * q_stride;
  [[unroll]] for (uint c = 0; c < D4; ++c) {
    vec4 v = vec4(0.0);
    [[unroll]] for (uint e = 0; e < 4u; ++e)
      if (4u * c + e < HEAD_DIM) v[e] = LOAD(qb, qrow + channel(h, 4u * c + e));
    q[c] = v * (SCALE * LOG2E);
    acc[c] = vec4(0.0);
  }

#ifdef TIER_CPU
  for (uint jb = 0; jb < kv_len; jb += KB) attend_block(h, jb);
#else
  const uint lid = gl_LocalInvocationID.x;
  // Dims past HEAD_DIM in the last chunk stay zero: tile loads never write them.
  if (HEAD_DIM % 4u != 0u)
    for (uint jj = lid; jj < TILE_K; jj += WG_X) {
      ks[jj * D4 + D4 - 1u] = vec4(0.0);
      vs[jj * D4 + D4 - 1u] = vec4(0.0);
    }
  for (uint j0 = 0; j0 < kv_len; j0 += TILE_K) {
    barrier();  // the previous tile is consumed
    for (uint f = lid; f < TILE_K * HEAD_DIM; f += WG_X) {
      const uint jj = f / HEAD_DIM, d = f % HEAD_DIM;
      const uint j = key0 + min(j0 + jj, kv_len - 1u);
      ks[jj * D4 + d / 4u][d % 4u] = LOAD(kb, k_off + j * k_stride + channel(h, d));
      vs[jj * D4 + d / 4u][d % 4u] = LOAD(vb, v_off + j * v_stride + channel(h, d));
    }
    barrier();
    for (uint jj = 0; jj < min(TILE_K, kv_len - j0); ++jj) attend_key(jj, j0 + jj);
  }
#endif
  if (i >= q_len) return;
  const float inv = l > 0.0 ? 1.0 / l : 0.0;  // every key masked: zeros
  const uint orow = (row0 + i) * heads * HEAD_DIM;
  [[unroll]] for (uint c = 0; c < D4; ++c)
    [[unroll]] for (uint e = 0; e < 4u; ++e)
      if (4u * c + e < HEAD_DIM) STORE(dst, orow + channel(h, 4u * c + e), acc[c][e] * inv);
}
