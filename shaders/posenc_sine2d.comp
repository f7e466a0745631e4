// odam-variants: portable cpu
// DETR's 2D sine encoding, one invocation per output element of [h * w, 2 * features]. The
// cumulative sums of the not-padded mask (the top-left vh x vw rectangle) have a closed form:
// along y, min(y + 1, vh) inside the valid columns and 0 in padded ones; likewise along x.
// There is no input, so both tiers are the same code.
#version 450
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"

layout(constant_id = 3) const uint NORMALIZE = 1;
layout(constant_id = 4) const float LOG2_TEMPERATURE = 13.287712;
layout(constant_id = 5) const float SCALE = 6.2831855;
layout(constant_id = 6) const uint SPEC_H = 0;
layout(constant_id = 7) const uint SPEC_W = 0;
layout(constant_id = 8) const uint SPEC_VH = 0;
layout(constant_id = 9) const uint SPEC_VW = 0;
layout(constant_id = 10) const uint SPEC_FEATURES = 0;

DECLARE_OUTPUT(0, dst);
layout(push_constant) uniform Push { uint h, w, vh, vw, features; } pc;

void main() {
  const uint h = SHAPE(SPEC_H, pc.h), w = SHAPE(SPEC_W, pc.w), vh = SHAPE(SPEC_VH, pc.vh),
             vw = SHAPE(SPEC_VW, pc.vw), features = SHAPE(SPEC_FEATURES, pc.features);
  const uint i = flat_index();
  if (i >= h * w * 2u * features) return;
  const uint ch = i % (2u * features), token = i / (2u * features);
  const uint y = token / w, x = token % w;
  const bool along_y = ch < features;
  const uint j = along_y ? ch : ch - features;
  // The running count at (y, x) and the count at the end of its column (or row).
  uint count, total;
  if (along_y) {
    count = x < vw ? min(y + 1u, vh) : 0u;
    total = x < vw ? vh : 0u;
  } else {
    count = y < vh ? min(x + 1u, vw) : 0u;
    total = y < vh ? vw : 0u;
  }
  float embed = float(count);
  if (NORMALIZE != 0u) embed = embed / (float(total) + 1e-6) * SCALE;
  const float angle = embed * exp2(-LOG2_TEMPERATURE * float(2u * (j / 2u)) / float(features));
  STORE(dst, i, (j & 1u) == 0u ? sin(angle) : cos(angle));
}
