// odam-variants: portable cpu
// Log-domain Sinkhorn with a dustbin (SuperGlue's log_optimal_transport), one workgroup per
// batch item. u and v live in shared memory; each pass gives an invocation a row (then a
// column) of the couplings Z = [[scores, bin], [bin, bin]] and its log-sum-exp. Z is read from
// the scores every pass rather than kept: it never needs to fit in shared memory.
#version 450
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"

layout(constant_id = 3) const uint ITERS = 100;
layout(constant_id = 4) const uint SPEC_M = 0;
layout(constant_id = 5) const uint SPEC_N = 0;

DECLARE_INPUT(0, scores);
DECLARE_INPUT(1, bin);
DECLARE_OUTPUT(2, dst);
layout(push_constant) uniform Push { uint m, n; } pc;

const uint MAX_SIDE = 1024u;  // m + 1 and n + 1; kSinkhornMaxSide + 1 in runtime/ops/sinkhorn.h
shared float u[MAX_SIDE], v[MAX_SIDE];

uint m, n, base;
float bin_score;

float coupling(uint i, uint j) { return i < m && j < n ? LOAD(scores, base + i * n + j) : bin_score; }

void main() {
  m = SHAPE(SPEC_M, pc.m);
  n = SHAPE(SPEC_N, pc.n);
  base = gl_WorkGroupID.x * m * n;
  bin_score = LOAD(bin, 0);
  const uint lid = gl_LocalInvocationID.x;
  const float norm = -log(float(m + n));
  const float log_mu_bin = log(float(n)) + norm, log_nu_bin = log(float(m)) + norm;

  for (uint i = lid; i <= m; i += WG_X) u[i] = 0.0;
  for (uint j = lid; j <= n; j += WG_X) v[j] = 0.0;
  barrier();
  for (uint it = 0u; it < ITERS; ++it) {
    for (uint i = lid; i <= m; i += WG_X) {
      float top = coupling(i, 0u) + v[0];
      for (uint j = 1u; j <= n; ++j) top = max(top, coupling(i, j) + v[j]);
      float sum = 0.0;
      for (uint j = 0u; j <= n; ++j) sum += exp(coupling(i, j) + v[j] - top);
      u[i] = (i < m ? norm : log_mu_bin) - (top + log(sum));
    }
    barrier();
    for (uint j = lid; j <= n; j += WG_X) {
      float top = coupling(0u, j) + u[0];
      for (uint i = 1u; i <= m; ++i) top = max(top, coupling(i, j) + u[i]);
      float sum = 0.0;
      for (uint i = 0u; i <= m; ++i) sum += exp(coupling(i, j) + u[i] - top);
      v[j] = (j < n ? norm : log_nu_bin) - (top + log(sum));
    }
    barrier();
  }
  const uint cols = n + 1u, out_base = gl_WorkGroupID.x * (m + 1u) * cols;
  for (uint k = lid; k < (m + 1u) * cols; k += WG_X) {
    const uint i = k / cols, j = k % cols;
    STORE(dst, out_base + k, coupling(i, j) + u[i] + v[j] - norm);
  }
}
