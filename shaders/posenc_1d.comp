// odam-variants: portable cpu
// ODAM's frame-id encoding, one invocation per output element of [count, dim]:
// out[i, 2k] = sin(pos[i] * 10000^(-2k / dim)), out[i, 2k + 1] = cos of the same.
#version 450
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"

layout(constant_id = 3) const uint SPEC_COUNT = 0;
layout(constant_id = 4) const uint SPEC_DIM = 0;

DECLARE_INPUT(0, positions);
DECLARE_OUTPUT(1, dst);
layout(push_constant) uniform Push { uint count, dim; } pc;

const float LOG2_10000 = 13.287712379549449;

void main() {
  const uint count = SHAPE(SPEC_COUNT, pc.count), dim = SHAPE(SPEC_DIM, pc.dim);
  const uint i = flat_index();
  if (i >= count * dim) return;
  const uint c = i % dim;
  const float angle = LOAD(positions, i / dim) * exp2(-LOG2_10000 * float(c & ~1u) / float(dim));
  STORE(dst, i, (c & 1u) == 0u ? sin(angle) : cos(angle));
}
