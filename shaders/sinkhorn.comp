// odam-variants: portable cpu
// Log-domain Sinkhorn with a dustbin (SuperGlue's log_optimal_transport) as a chain of passes,
// an invocation per row, column or entry of the couplings Z = [[scores, bin], [bin, bin]]:
//   PASS 0 clears the potentials u, v; PASS 1 sets u_i = log_mu_i - logsumexp_j(Z_ij + v_j);
//   PASS 2 sets v_j = log_nu_j - logsumexp_i(Z_ij + u_i); PASS 3 writes Z + u_i + v_j - norm.
// The runtime records PASS 1 and 2 once per iteration. Keeping every iteration in one dispatch
// would make each invocation loop iterations x (m + n) times, and llvmpipe silently ends a
// shader's loops after 65535 iterations in all (docs/kernels.md); here one loops at most
// max(m, n) + 1 times. Z is read from the scores, never stored.
#version 450
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"

layout(constant_id = 3) const uint PASS = 0;
layout(constant_id = 4) const uint SPEC_M = 0;
layout(constant_id = 5) const uint SPEC_N = 0;
layout(constant_id = 6) const uint SPEC_BATCH = 0;

DECLARE_INPUT(0, scores);
DECLARE_INPUT(1, bin);
// Per batch item, u (m + 1 values) then v (n + 1 values).
layout(std430, binding = 2) buffer potentials_ssbo { float uv[]; };
DECLARE_OUTPUT(3, dst);
layout(push_constant) uniform Push { uint m, n, batch; } pc;

uint m, n, base;
float bin_score;

float coupling(uint i, uint j) { return i < m && j < n ? LOAD(scores, base + i * n + j) : bin_score; }

// log(sum_k exp(x_k)) in one pass: a running maximum, the sum rescaled when it rises.
struct LogSumExp {
  float top, sum;
};
LogSumExp lse_start(float x) { return LogSumExp(x, 1.0); }
LogSumExp lse_add(LogSumExp a, float x) {
  if (x > a.top) return LogSumExp(x, a.sum * exp(a.top - x) + 1.0);
  return LogSumExp(a.top, a.sum + exp(x - a.top));
}
float lse_value(LogSumExp a) { return a.top + log(a.sum); }

void main() {
  m = SHAPE(SPEC_M, pc.m);
  n = SHAPE(SPEC_N, pc.n);
  const uint batch = SHAPE(SPEC_BATCH, pc.batch);
  const uint rows = m + 1u, cols = n + 1u;
  const uint per_item = PASS == 1u ? rows : PASS == 2u ? cols : PASS == 3u ? rows * cols : rows + cols;
  const uint idx = flat_index();
  if (idx >= batch * per_item) return;
  const uint b = idx / per_item, k = idx % per_item;
  base = b * m * n;
  const uint u0 = b * (rows + cols), v0 = u0 + rows;
  bin_score = LOAD(bin, 0);
  const float norm = -log(float(m + n));

  if (PASS == 0u) {
    uv[u0 + k] = 0.0;
  } else if (PASS == 1u) {
    LogSumExp a = lse_start(coupling(k, 0u) + uv[v0]);
    for (uint j = 1u; j < cols; ++j) a = lse_add(a, coupling(k, j) + uv[v0 + j]);
    uv[u0 + k] = (k < m ? norm : log(float(n)) + norm) - lse_value(a);
  } else if (PASS == 2u) {
    LogSumExp a = lse_start(coupling(0u, k) + uv[u0]);
    for (uint i = 1u; i < rows; ++i) a = lse_add(a, coupling(i, k) + uv[u0 + i]);
    uv[v0 + k] = (k < n ? norm : log(float(m)) + norm) - lse_value(a);
  } else {
    const uint i = k / cols, j = k % cols;
    STORE(dst, b * rows * cols + k, coupling(i, j) + uv[u0 + i] + uv[v0 + j] - norm);
  }
}
