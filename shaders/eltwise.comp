// odam-variants: portable cpu portable_f16
// out[i] = op(a[i], b[i % nb]): b either matches a or is broadcast over rows (a bias).
#version 450
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"

layout(constant_id = 3) const uint OP = 0;  // 0 add, 1 mul, 2 relu, 3 sigmoid, 4 add+relu
layout(constant_id = 4) const uint SPEC_N = 0;
layout(constant_id = 5) const uint SPEC_NB = 0;

DECLARE_INPUT(0, a);
DECLARE_INPUT(1, b);
DECLARE_OUTPUT(2, dst);
layout(push_constant) uniform Push { uint n, nb; } pc;

void main() {
  const uint n = SHAPE(SPEC_N, pc.n), nb = SHAPE(SPEC_NB, pc.nb);
  const uint i = flat_index();
  if (i >= n) return;
  const float x = LOAD(a, i);
  float y;
  if (OP == 0u) y = x + LOAD(b, i % nb);
  else if (OP == 1u) y = x * LOAD(b, i % nb);
  else if (OP == 2u) y = max(x, 0.0);
  else if (OP == 3u) y = 1.0 / (1.0 + exp(-x));
  else y = max(x + LOAD(b, i % nb), 0.0);
  STORE(dst, i, y);
}
