// odam-variants: portable cpu
// Winograd input transform V = B^T d B for 4 channels of one tile (see winograd.glsl).
#version 450
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"
#include "winograd.glsl"

#ifdef TIER_CPU
layout(binding = 0, rgba32f) uniform readonly imageBuffer X4;
layout(binding = 1, r32f) uniform readonly imageBuffer X1;
#else
layout(std430, binding = 0) readonly buffer X4_ssbo { float X4[]; };
layout(std430, binding = 1) readonly buffer X1_ssbo { float X1[]; };
#endif
layout(std430, binding = 2) writeonly buffer V_ssbo { vec4 V[]; };

// Channels c..c+3 of NHWC element index `base` (channel 0 of a pixel), zero past C.
vec4 load_pixel(uint base, uint c) {
  const uint C = P_C;
#ifdef TIER_CPU
  if (VEC) return imageLoad(X4, int((base + c) >> 2));
  return vec4(imageLoad(X1, int(base + c)).x, c + 1u < C ? imageLoad(X1, int(base + c + 1u)).x : 0.0,
              c + 2u < C ? imageLoad(X1, int(base + c + 2u)).x : 0.0,
              c + 3u < C ? imageLoad(X1, int(base + c + 3u)).x : 0.0);
#else
  return vec4(X1[base + c], c + 1u < C ? X1[base + c + 1u] : 0.0, c + 2u < C ? X1[base + c + 2u] : 0.0,
              c + 3u < C ? X1[base + c + 3u] : 0.0);
#endif
}

// The 1D transform B^T x of ALPHA values, in place: each output sums its inputs once, with the
// coefficients of B^T (the error analysis in docs/kernels.md counts on that).
void bt(inout vec4 x[8]) {
  if (TILE_M == 2u) {  // B^T = [1 0 -1 0; 0 1 1 0; 0 -1 1 0; 0 1 0 -1]
    const vec4 r0 = x[0] - x[2], r1 = x[1] + x[2], r2 = x[2] - x[1], r3 = x[1] - x[3];
    x[0] = r0, x[1] = r1, x[2] = r2, x[3] = r3;
  } else if (TILE_M == 4u) {  // F(4,3), points 0, -1, 1, -2, 2, inf (Lavin & Gray)
    const vec4 r0 = 4.0 * x[0] - 5.0 * x[2] + x[4];
    const vec4 r1 = (x[3] + x[4]) - 4.0 * (x[1] + x[2]);
    const vec4 r2 = (x[4] - x[3]) + 4.0 * (x[1] - x[2]);
    const vec4 r3 = (x[4] - x[2]) + 2.0 * (x[3] - x[1]);
    const vec4 r4 = (x[4] - x[2]) - 2.0 * (x[3] - x[1]);
    const vec4 r5 = 4.0 * x[1] - 5.0 * x[3] + x[5];
    x[0] = r0, x[1] = r1, x[2] = r2, x[3] = r3, x[4] = r4, x[5] = r5;
  } else {  // F(6,3), points 0, 1, -1, 2, -2, 1/2, -1/2, inf
    const vec4 e1 = x[2] + x[6] - 4.25 * x[4], o1 = x[1] + x[5] - 4.25 * x[3];
    const vec4 e3 = 0.25 * x[2] - 1.25 * x[4] + x[6], o3 = 0.5 * x[1] - 2.5 * x[3] + 2.0 * x[5];
    const vec4 e5 = 4.0 * x[2] - 5.0 * x[4] + x[6], o5 = 2.0 * x[1] - 2.5 * x[3] + 0.5 * x[5];
    const vec4 r0 = (x[0] - x[6]) + 5.25 * (x[4] - x[2]);
    const vec4 r7 = (x[7] - x[1]) + 5.25 * (x[3] - x[5]);
    x[0] = r0, x[1] = e1 + o1, x[2] = e1 - o1, x[3] = e3 + o3, x[4] = e3 - o3, x[5] = e5 + o5, x[6] = e5 - o5;
    x[7] = r7;
  }
}

void main() {
  Tile tl;
  if (!decode_tile(tl)) return;
  const uint H = P_H, W = P_W, C = P_C, dil = P_DIL;
  const int y0 = int(tl.oy0) - int(P_PAD), x0 = int(tl.ox0) - int(P_PAD);
  vec4 d[8][8];  // d[row][column] of the ALPHA x ALPHA input window
  for (uint l = 0u; l < ALPHA; ++l) {
    const int iy = y0 + int(l * dil);
    for (uint k = 0u; k < ALPHA; ++k) {
      const int ix = x0 + int(k * dil);
      const bool inside = iy >= 0 && ix >= 0 && iy < int(H) && ix < int(W);
      // Clamped, so the load stays inside the map even where it is discarded.
      const uint cy = uint(clamp(iy, 0, int(H) - 1)), cx = uint(clamp(ix, 0, int(W) - 1));
      const vec4 v = load_pixel(((tl.n * H + cy) * W + cx) * C, tl.c0);
      d[l][k] = inside ? v : vec4(0.0);
    }
  }
  for (uint l = 0u; l < ALPHA; ++l) bt(d[l]);  // rows: d B
  const uint C4 = (C + 3u) & ~3u, stride = P_BATCH * P_TILES_Y * P_TILES_X * (C4 >> 2);
  const uint out0 = tl.t * (C4 >> 2) + (tl.c0 >> 2);
  for (uint k = 0u; k < ALPHA; ++k) {  // columns: B^T (d B)
    vec4 col[8];
    for (uint l = 0u; l < ALPHA; ++l) col[l] = d[l][k];
    bt(col);
    for (uint l = 0u; l < ALPHA; ++l) V[(l * ALPHA + k) * stride + out0] = col[l];
  }
}
