// odam-variants: portable cpu portable_f16
// NHWC max-pool, one invocation per output element. Channels are innermost, so neighbouring
// invocations read neighbouring addresses. The window is clipped to the map: padding is never
// compared (PyTorch), and PAD <= KERNEL / 2 keeps every clipped window non-empty.
#version 450
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"

layout(constant_id = 3) const uint KERNEL = 3;
layout(constant_id = 4) const uint STRIDE = 2;
layout(constant_id = 5) const uint PAD = 1;
layout(constant_id = 6) const uint SPEC_BATCH = 0;
layout(constant_id = 7) const uint SPEC_H = 0;
layout(constant_id = 8) const uint SPEC_W = 0;
layout(constant_id = 9) const uint SPEC_C = 0;

DECLARE_INPUT(0, src);
DECLARE_OUTPUT(1, dst);
layout(push_constant) uniform Push { uint batch, h, w, c; } pc;

void main() {
  const uint batch = SHAPE(SPEC_BATCH, pc.batch), h = SHAPE(SPEC_H, pc.h), w = SHAPE(SPEC_W, pc.w),
             c = SHAPE(SPEC_C, pc.c);
  const uint oh = (h + 2u * PAD - KERNEL) / STRIDE + 1u, ow = (w + 2u * PAD - KERNEL) / STRIDE + 1u;
  const uint i = flat_index();
  if (i >= batch * oh * ow * c) return;
  const uint ch = i % c, pixel = i / c;
  const uint ox = pixel % ow, oy = (pixel / ow) % oh, b = pixel / (ow * oh);
  const int y0 = int(oy * STRIDE) - int(PAD), x0 = int(ox * STRIDE) - int(PAD);
  const uint ys = uint(max(y0, 0)), ye = uint(min(y0 + int(KERNEL), int(h)));
  const uint xs = uint(max(x0, 0)), xe = uint(min(x0 + int(KERNEL), int(w)));
  const uint base = b * h * w * c + ch;
  float best = LOAD(src, base + (ys * w + xs) * c);
  for (uint y = ys; y < ye; ++y)
    for (uint x = xs; x < xe; ++x) best = max(best, LOAD(src, base + (y * w + x) * c));
  STORE(dst, i, best);
}
