// The cpu-driver tier of gemm/conv2d, shaped for llvmpipe: one subgroup per workgroup, each
// lane owns 4 adjacent output columns of TILE rows (TILE <= the subgroup size). Lane r loads row
// r's next 4 K values and the others take them with subgroupShuffle at a constant index, so A is
// read once per workgroup; B is read as vec4 texels. No shared memory.
#extension GL_KHR_shader_subgroup_basic : require
#extension GL_KHR_shader_subgroup_shuffle : require

layout(binding = 0, rgba32f) uniform readonly imageBuffer A4;
layout(binding = 1, r32f) uniform readonly imageBuffer A1;
#ifdef WEIGHTS_F16  // the view converts: B4/B1 still read as fp32 values
layout(binding = 2, rgba16f) uniform readonly imageBuffer B4;
layout(binding = 3, r16f) uniform readonly imageBuffer B1;
#else
layout(binding = 2, rgba32f) uniform readonly imageBuffer B4;
layout(binding = 3, r32f) uniform readonly imageBuffer B1;
#endif
layout(binding = 4, r32f) uniform readonly imageBuffer BIAS;
layout(binding = 5, r32f) uniform readonly imageBuffer RES;
layout(std430, binding = 6) writeonly buffer C_ssbo { vec4 C4[]; };
layout(binding = 7, rgba32f) uniform readonly imageBuffer RES4;

vec4 acc[TILE];
uint col0, a_base, b_base;

float a1(uint i) { return imageLoad(A1, int(i)).x; }
float b1(uint i) { return imageLoad(B1, int(i)).x; }
uint b_kn(uint k, uint n) { return b_base + (n >> 2) * P_BBS + k * P_LDB + (n & 3u); }

// Texel indices of this lane's 4 B columns at k = 0 (vec4 path). Columns past N are clamped
// onto column N-1: their sums are garbage but never stored, which keeps the K loop free of
// lane-divergent branches.
int b_texel[4];
void init_b_texels() {
  const uint N = P_N, ldb = P_LDB;
  for (uint c = 0u; c < 4u; ++c) {
    const uint n = TRANS_B ? min(col0 + c, N - 1u) : min(col0, ((N + 3u) & ~3u) - 4u);
    b_texel[c] = int((b_base + (TRANS_B ? n * ldb : (n >> 2) * P_BBS + c * ldb)) >> 2);
  }
}

// B's values at K index k..k+3 for this lane's 4 columns, as bk[j] = 4 columns at k+j.
void load_b(uint k, out vec4 bk[4]) {
  const uint N = P_N, K = P_K, ldb = P_LDB;
  if (VEC_B && TRANS_B) {
    vec4 bc[4];  // bc[c] = column c's K values k..k+3
    for (uint c = 0u; c < 4u; ++c) bc[c] = imageLoad(B4, b_texel[c] + int(k >> 2));
    for (uint j = 0u; j < 4u; ++j) bk[j] = vec4(bc[0][j], bc[1][j], bc[2][j], bc[3][j]);
  } else if (VEC_B) {  // K x N, N % 4 == 0: 4 columns of row k + j in one texel
    for (uint j = 0u; j < 4u; ++j) bk[j] = imageLoad(B4, b_texel[j] + int((k * ldb) >> 2));
  } else if (TRANS_B) {
    vec4 bc[4];
    for (uint c = 0u; c < 4u; ++c) {
      const uint base = b_base + min(col0 + c, N - 1u) * ldb + k;
      bc[c] = vec4(k < K ? b1(base) : 0.0, k + 1u < K ? b1(base + 1u) : 0.0, k + 2u < K ? b1(base + 2u) : 0.0,
                   k + 3u < K ? b1(base + 3u) : 0.0);
    }
    for (uint j = 0u; j < 4u; ++j) bk[j] = vec4(bc[0][j], bc[1][j], bc[2][j], bc[3][j]);
  } else {
    for (uint j = 0u; j < 4u; ++j) {
      const uint kk = min(k + j, K - 1u);
      bk[j] = k + j < K ? vec4(b1(b_kn(kk, min(col0, N - 1u))), b1(b_kn(kk, min(col0 + 1u, N - 1u))),
                               b1(b_kn(kk, min(col0 + 2u, N - 1u))), b1(b_kn(kk, min(col0 + 3u, N - 1u))))
                        : vec4(0.0);
    }
  }
}

// acc[r] += A[row r][k..k+3] . B[k..k+3][cols]; `a` holds this lane's row's 4 values.
void step(vec4 a, uint k) {
  vec4 bk[4];
  load_b(k, bk);
  for (uint r = 0u; r < TILE; ++r) {
    const vec4 ar = subgroupShuffle(a, r);
    acc[r] += ar.x * bk[0] + ar.y * bk[1] + ar.z * bk[2] + ar.w * bk[3];
  }
}

#ifdef CONV
float conv_a(Pixel p, uint k) {  // any K index: decode the tap and channel
  const uint cin = P_CIN, tap = k / cin, ci = k - tap * cin;
  const int base = conv_input_index(p, tap / P_KW, tap - (tap / P_KW) * P_KW);
  return base < 0 ? 0.0 : a1(uint(base) + ci);
}
#else
float gemm_a(uint m, uint k) {
  if (m >= P_M || k >= P_K) return 0.0;
  return a1(a_base + (TRANS_A ? k * P_LDA + m : m * P_LDA + k));
}
#endif

void main() {
  const uint lane = gl_SubgroupInvocationID;
  const uint M = P_M, N = P_N, K = P_K;
  const uint batch = gl_WorkGroupID.z;
  col0 = (gl_WorkGroupID.x * WG_X + lane) * 4u;
  const uint row0 = gl_WorkGroupID.y * TILE;
  const uint my_row = row0 + lane % TILE;
  a_base = batch * P_SA;
  b_base = batch * P_SB;
  for (uint r = 0u; r < TILE; ++r) acc[r] = vec4(0.0);
  if (VEC_B) init_b_texels();

#ifdef CONV
  const Pixel px = decode_pixel(my_row);
  if (VEC_A) {  // CIN % 4 == 0: whole vec4s of channels per tap
    const uint cin = P_CIN, kw = P_KW, taps = P_KH * kw;
    for (uint tap = 0u; tap < taps; ++tap) {
      const int base = conv_input_index(px, tap / kw, tap - (tap / kw) * kw);
      for (uint ci = 0u; ci < cin; ci += 4u) {
        const vec4 a = base < 0 ? vec4(0.0) : imageLoad(A4, (base + int(ci)) >> 2);
        step(a, tap * cin + ci);
      }
    }
  } else {
    for (uint k = 0u; k < K; k += 4u)
      step(vec4(conv_a(px, k), k + 1u < K ? conv_a(px, k + 1u) : 0.0, k + 2u < K ? conv_a(px, k + 2u) : 0.0,
                k + 3u < K ? conv_a(px, k + 3u) : 0.0), k);
  }
#else
  if (VEC_A) {  // row-major A, lda and the base 4-aligned, K % 4 == 0; rows past M are
                // clamped like B's columns: computed, never stored
    const int row_texel = int((a_base + min(my_row, M - 1u) * P_LDA) >> 2);
    for (uint k = 0u; k < K; k += 4u) step(imageLoad(A4, row_texel + int(k >> 2)), k);
  } else {
    for (uint k = 0u; k < K; k += 4u)
      step(vec4(gemm_a(my_row, k), gemm_a(my_row, k + 1u), gemm_a(my_row, k + 2u), gemm_a(my_row, k + 3u)), k);
  }
#endif

  // Where the lane's 4 columns are whole and 16-byte aligned, its residual is one texel and its
  // output one vec4 store: llvmpipe stores to an SSBO in a loop over the lanes, so this runs that
  // loop once per row, not 4 times. Stores are much of a short reduction's time (docs/kernels.md).
  const uint ldc = P_LDC, c_base = batch * P_SC;
  const bool whole = col0 + 3u < N && (ldc & 3u) == 0u && (c_base & 3u) == 0u;
  vec4 bias = vec4(0.0);
  if (HAS_BIAS)
    for (uint c = 0u; c < 4u; ++c) bias[c] = imageLoad(BIAS, int(min(col0 + c, N - 1u))).x;
  for (uint r = 0u; r < TILE; ++r) {
    const uint m = row0 + r;
    if (m >= M) break;
    const uint at = c_base + m * ldc + col0;
    vec4 v = ALPHA * acc[r] + bias;
    if (whole) {
      if (HAS_RESIDUAL) v += imageLoad(RES4, int(at >> 2));
      if (RELU) v = max(v, vec4(0.0));
      C4[at >> 2] = v;
      continue;
    }
    for (uint c = 0u; c < 4u; ++c) {
      if (col0 + c >= N) break;
      float x = v[c];
      if (HAS_RESIDUAL) x += imageLoad(RES, int(at + c)).x;
      if (RELU) x = max(x, 0.0);
      C4[(at + c) >> 2][(at + c) & 3u] = x;
    }
  }
}
