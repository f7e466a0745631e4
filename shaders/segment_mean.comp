// odam-variants: portable cpu
// out[b, c] = scale * sum over the rows r of sequence b of weight[r] * in[r, c], sequence b being
// rows seg[2b] .. seg[2b] + seg[2b + 1] - 1 (ODAM's average pool of a track's packed window, its
// padding row weighted by the padding rows it stands for). One invocation per output, fp32 sums.
#version 450
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"

layout(constant_id = 3) const uint SPEC_BATCH = 0;
layout(constant_id = 4) const uint SPEC_COLS = 0;
layout(constant_id = 5) const float SCALE = 1.0;

DECLARE_INPUT(0, src);
DECLARE_INPUT(1, seg);
DECLARE_INPUT(2, weight);
DECLARE_OUTPUT(3, dst);
layout(push_constant) uniform Push { uint batch, cols; } pc;

void main() {
  const uint batch = SHAPE(SPEC_BATCH, pc.batch), cols = SHAPE(SPEC_COLS, pc.cols);
  const uint i = flat_index();
  if (i >= batch * cols) return;
  const uint b = i / cols, c = i % cols;
  const uint first = uint(LOAD(seg, 2u * b)), rows = uint(LOAD(seg, 2u * b + 1u));
  float sum = 0.0;
  for (uint r = first; r < first + rows; ++r) sum += LOAD(weight, r) * LOAD(src, r * cols + c);
  STORE(dst, i, sum * SCALE);
}
