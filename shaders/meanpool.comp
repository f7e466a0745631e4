// odam-variants: portable cpu portable_f16
// out[b, c] = mean over r of in[b, r, c]: one invocation per output, summing in fp32. Columns
// are innermost, so neighbouring invocations read neighbouring addresses.
#version 450
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"

layout(constant_id = 3) const uint SPEC_BATCH = 0;
layout(constant_id = 4) const uint SPEC_ROWS = 0;
layout(constant_id = 5) const uint SPEC_COLS = 0;

DECLARE_INPUT(0, src);
DECLARE_OUTPUT(1, dst);
layout(push_constant) uniform Push { uint batch, rows, cols; } pc;

void main() {
  const uint batch = SHAPE(SPEC_BATCH, pc.batch), rows = SHAPE(SPEC_ROWS, pc.rows), cols = SHAPE(SPEC_COLS, pc.cols);
  const uint i = flat_index();
  if (i >= batch * cols) return;
  const uint base = (i / cols) * rows * cols + i % cols;
  float sum = 0.0;
  for (uint r = 0u; r < rows; ++r) sum += LOAD(src, base + r * cols);
  STORE(dst, i, sum / float(rows));
}
