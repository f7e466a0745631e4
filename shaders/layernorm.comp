// odam-variants: portable cpu portable_f16
// LayerNorm over the last dim of row-major [rows, cols], PyTorch semantics:
// y = x + residual; out = (y - mean) / sqrt(var + eps) * gamma + beta, var biased. fp32 math
// whatever the storage type. Two passes for the statistics (mean, then the squared deviations
// from it: no E[y^2] - mean^2 cancellation), a third for the output; the row is re-read, each
// element by the same invocation that writes it (out may alias x).
//   cpu tier: one row per invocation; its loads are texel gathers across rows.
//   portable tier: ROW_THREADS invocations per row, combined through shared memory.
#version 450
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"

layout(constant_id = 3) const uint SPEC_ROWS = 0;
layout(constant_id = 4) const uint SPEC_COLS = 0;
layout(constant_id = 5) const uint ROW_THREADS = 1;  // a power of two dividing WG_X; 1 on the cpu tier
layout(constant_id = 6) const uint HAS_RESIDUAL = 0;
layout(constant_id = 7) const float EPS = 1e-5;

DECLARE_INPUT(0, src);
DECLARE_INPUT(1, res);
DECLARE_INPUT(2, gamma);
DECLARE_INPUT(3, beta);
DECLARE_OUTPUT(4, dst);
layout(push_constant) uniform Push { uint rows, cols; } pc;

#ifdef TIER_PORTABLE
shared float red[WG_X];
#endif

// Sums v over the ROW_THREADS invocations of a row (a tree in shared memory).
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
  barrier();  // red is reused
#endif
  return v;
}

float input_at(uint i) { return HAS_RESIDUAL != 0u ? LOAD(src, i) + LOAD(res, i) : LOAD(src, i); }

void main() {
  const uint rows = SHAPE(SPEC_ROWS, pc.rows), cols = SHAPE(SPEC_COLS, pc.cols);
  const uint g = flat_index();
  // Invocations past the last row work on a copy of it and store nothing: barriers need them.
  const uint row = min(g / ROW_THREADS, rows - 1u), t = g % ROW_THREADS;
  const uint base = row * cols;
  float sum = 0.0;
  for (uint c = t; c < cols; c += ROW_THREADS) sum += input_at(base + c);
  const float mean = row_sum(sum) / float(cols);
  float sq = 0.0;
  for (uint c = t; c < cols; c += ROW_THREADS) {
    const float d = input_at(base + c) - mean;
    sq += d * d;
  }
  const float rstd = 1.0 / sqrt(row_sum(sq) / float(cols) + EPS);
  if (g / ROW_THREADS >= rows) return;
  for (uint c = t; c < cols; c += ROW_THREADS)
    STORE(dst, base + c, (input_at(base + c) - mean) * rstd * LOAD(gamma, c) + LOAD(beta, c));
}
