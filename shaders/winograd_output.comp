// odam-variants: portable cpu
// Winograd output transform Y = A^T m A for 4 channels of one tile (see winograd.glsl), with
// the fused epilogue: bias (folded batch norm), residual add, relu; NHWC output as conv2d's.
#version 450
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"
#include "winograd.glsl"

// Bindings 4..6 view the output, the residual and the bias as vec4s (VEC: C % 4 == 0).
#ifdef TIER_CPU
layout(binding = 0, rgba32f) uniform readonly imageBuffer M4;
layout(binding = 1, r32f) uniform readonly imageBuffer BIAS;
layout(binding = 2, r32f) uniform readonly imageBuffer RES;
layout(binding = 5, rgba32f) uniform readonly imageBuffer RES4;
layout(binding = 6, rgba32f) uniform readonly imageBuffer BIAS4;
float bias_at(uint i) { return imageLoad(BIAS, int(i)).x; }
float res_at(uint i) { return imageLoad(RES, int(i)).x; }
vec4 m_at(uint i) { return imageLoad(M4, int(i)); }
vec4 res4_at(uint i) { return imageLoad(RES4, int(i)); }
vec4 bias4_at(uint i) { return imageLoad(BIAS4, int(i)); }
#else
layout(std430, binding = 0) readonly buffer M4_ssbo { vec4 M4[]; };
layout(std430, binding = 1) readonly buffer BIAS_ssbo { float BIAS[]; };
layout(std430, binding = 2) readonly buffer RES_ssbo { float RES[]; };
layout(std430, binding = 5) readonly buffer RES4_ssbo { vec4 RES4[]; };
layout(std430, binding = 6) readonly buffer BIAS4_ssbo { vec4 BIAS4[]; };
float bias_at(uint i) { return BIAS[i]; }
float res_at(uint i) { return RES[i]; }
vec4 m_at(uint i) { return M4[i]; }
vec4 res4_at(uint i) { return RES4[i]; }
vec4 bias4_at(uint i) { return BIAS4[i]; }
#endif
layout(std430, binding = 3) writeonly buffer Y_ssbo { float Y[]; };
layout(std430, binding = 4) writeonly buffer Y4_ssbo { vec4 Y4[]; };

// The 1D transform A^T x: TILE_M outputs from ALPHA inputs, each input summed once.
void at(inout vec4 x[8]) {
  if (TILE_M == 2u) {  // A^T = [1 1 1 0; 0 1 -1 -1]
    const vec4 o0 = x[0] + x[1] + x[2], o1 = x[1] - x[2] - x[3];
    x[0] = o0, x[1] = o1;
  } else if (TILE_M == 4u) {  // A^T = [1 1 1 1 1 0; 0 1 -1 2 -2 0; 0 1 1 4 4 0; 0 1 -1 8 -8 1]
    const vec4 s12 = x[1] + x[2], d12 = x[1] - x[2], s34 = x[3] + x[4], d34 = x[3] - x[4];
    const vec4 o0 = x[0] + s12 + s34, o1 = d12 + 2.0 * d34, o2 = s12 + 4.0 * s34, o3 = d12 + 8.0 * d34 + x[5];
    x[0] = o0, x[1] = o1, x[2] = o2, x[3] = o3;
  } else {  // A^T row i: 1 at x0 for i = 0; (+-1)^i at x1, x2; (+-2)^i at x3, x4; (+-1/2)^i at x5, x6; 1 at x7 for i = 5
    const vec4 s12 = x[1] + x[2], d12 = x[1] - x[2], s34 = x[3] + x[4], d34 = x[3] - x[4];
    const vec4 s56 = x[5] + x[6], d56 = x[5] - x[6];
    const vec4 o0 = x[0] + s12 + s34 + s56, o1 = d12 + 2.0 * d34 + 0.5 * d56, o2 = s12 + 4.0 * s34 + 0.25 * s56;
    const vec4 o3 = d12 + 8.0 * d34 + 0.125 * d56, o4 = s12 + 16.0 * s34 + 0.0625 * s56;
    const vec4 o5 = d12 + 32.0 * d34 + 0.03125 * d56 + x[7];
    x[0] = o0, x[1] = o1, x[2] = o2, x[3] = o3, x[4] = o4, x[5] = o5;
  }
}

void main() {
  Tile tl;
  if (!decode_tile(tl)) return;
  const uint OH = P_H, OW = P_W, C = P_C, dil = P_DIL;
  const uint C4 = (C + 3u) & ~3u, stride = P_BATCH * P_TILES_Y * P_TILES_X * (C4 >> 2);
  const uint in0 = tl.t * (C4 >> 2) + (tl.c0 >> 2);
  vec4 r[8][6];  // r[xi][j] = (m A)[xi][j]
  for (uint xi = 0u; xi < ALPHA; ++xi) {
    vec4 row[8];
    for (uint eta = 0u; eta < ALPHA; ++eta) row[eta] = m_at((xi * ALPHA + eta) * stride + in0);
    at(row);
    for (uint j = 0u; j < TILE_M; ++j) r[xi][j] = row[j];
  }
  vec4 bias = vec4(0.0);
  if (HAS_BIAS && VEC) bias = bias4_at(tl.c0 >> 2);
  else if (HAS_BIAS)
    for (uint c = 0u; c < 4u; ++c) bias[c] = tl.c0 + c < C ? bias_at(tl.c0 + c) : 0.0;
  for (uint j = 0u; j < TILE_M; ++j) {
    vec4 col[8];
    for (uint xi = 0u; xi < ALPHA; ++xi) col[xi] = r[xi][j];
    at(col);  // col[i] = (A^T m A)[i][j]
    const uint ox = tl.ox0 + j * dil;
    for (uint i = 0u; i < TILE_M; ++i) {
      const uint oy = tl.oy0 + i * dil;
      if (oy >= OH || ox >= OW) continue;
      const uint base = ((tl.n * OH + oy) * OW + ox) * C + tl.c0;
      if (VEC) {
        vec4 v = col[i] + bias;
        if (HAS_RESIDUAL) v += res4_at(base >> 2);
        if (RELU) v = max(v, vec4(0.0));
        Y4[base >> 2] = v;
        continue;
      }
      for (uint c = 0u; c < 4u; ++c) {
        if (tl.c0 + c >= C) break;
        float v = col[i][c] + bias[c];
        if (HAS_RESIDUAL) v += res_at(base + c);
        if (RELU) v = max(v, 0.0);
        Y[base + c] = v;
      }
    }
  }
}
