// odam-variants: portable cpu portable_f16
// Row softmax of a row-major [rows, cols] tensor: out = exp(x - max) / sum(exp(x - max)), fp32
// math whatever the storage type. The row is re-read, not held: pass 1 the max, pass 2 the sum,
// pass 3 the output, each element read and written by the same invocation (out may alias x).
//   cpu tier: one row per invocation; its loads are texel gathers across rows.
//   portable tier: ROW_THREADS invocations per row, combined through shared memory.
#version 450
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"

layout(constant_id = 3) const uint SPEC_ROWS = 0;
layout(constant_id = 4) const uint SPEC_COLS = 0;
layout(constant_id = 5) const uint ROW_THREADS = 1;  // a power of two dividing WG_X; 1 on the cpu tier

DECLARE_INPUT(0, src);
DECLARE_OUTPUT(1, dst);
layout(push_constant) uniform Push { uint rows, cols; } pc;

#ifdef TIER_PORTABLE
shared float red[WG_X];
#endif

// Combines v over the ROW_THREADS invocations of a row (a tree in shared memory).
float row_max(float v) {
#ifdef TIER_PORTABLE
  const uint lid = gl_LocalInvocationID.x, t = lid % ROW_THREADS;
  red[lid] = v;
  for (uint s = ROW_THREADS / 2u; s > 0u; s >>= 1u) {
    barrier();
    if (t < s) red[lid] = max(red[lid], red[lid + s]);
  }
  barrier();
  v = red[lid - t];
  barrier();  // red is reused
#endif
  return v;
}
float row_sum(float v) {
#ifdef TIER_PORTABLE
  const uint lid = gl_LocalInvocationID.x, t = lid % ROW_THREADS;
  red[lid] = v;
  for (uint s = ROW_THREADS / 2u; s > 0u; s >>= 1u) {
    barrier();
    if (t < s) red[lid] += red[lid + s];
  }
  barrier();
  v = red[lid - t];
  barrier();
#endif
  return v;
}

void main() {
  const uint rows = SHAPE(SPEC_ROWS, pc.rows), cols = SHAPE(SPEC_COLS, pc.cols);
  const uint g = flat_index();
  // Invocations past the last row work on a copy of it and store nothing: barriers need them.
  const uint row = min(g / ROW_THREADS, rows - 1u), t = g % ROW_THREADS;
  const uint base = row * cols;
  float m = -3.402823466e38;
  for (uint c = t; c < cols; c += ROW_THREADS) m = max(m, LOAD(src, base + c));
  m = row_max(m);
  float sum = 0.0;
  for (uint c = t; c < cols; c += ROW_THREADS) sum += exp(LOAD(src, base + c) - m);
  const float inv = 1.0 / row_sum(sum);
  if (g / ROW_THREADS >= rows) return;
  for (uint c = t; c < cols; c += ROW_THREADS) STORE(dst, base + c, exp(LOAD(src, base + c) - m) * inv);
}
