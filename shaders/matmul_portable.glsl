// The portable tier of gemm/conv2d: a WG_X x WG_Y workgroup computes a (4*WG_Y) x (4*WG_X)
// tile of C, each invocation a 4x4 block, staging TILE-deep slices of A and B in shared memory
// (2 * TILE * 64 floats = 8 KiB at the default 16x16x16). Subgroup-size independent; fp16
// storage with FP16, fp16 weights only with WEIGHTS_F16; fp32 accumulation always.
layout(std430, binding = 0) readonly buffer A_ssbo { STORE_T A[]; };
layout(std430, binding = 1) readonly buffer B_ssbo { WEIGHT_T B[]; };
layout(std430, binding = 2) readonly buffer BIAS_ssbo { STORE_T BIAS[]; };
layout(std430, binding = 3) readonly buffer RES_ssbo { STORE_T RES[]; };
layout(std430, binding = 4) writeonly buffer C_ssbo { STORE_T C[]; };

const uint BM = WG_Y * 4u, BN = WG_X * 4u;
shared float As[TILE * BM];
shared float Bs[TILE * BN];

uint a_base, b_base;

float load_a(uint m, uint k) {
  if (m >= P_M || k >= P_K) return 0.0;
#ifdef CONV
  const uint cin = P_CIN, tap = k / cin, ci = k - tap * cin;
  const int base = conv_input_index(decode_pixel(m), tap / P_KW, tap - (tap / P_KW) * P_KW);
  return base < 0 ? 0.0 : float(A[uint(base) + ci]);
#else
  return float(A[a_base + (TRANS_A ? k * P_LDA + m : m * P_LDA + k)]);
#endif
}

float load_b(uint n, uint k) {
  if (n >= P_N || k >= P_K) return 0.0;
  return float(B[b_base + (TRANS_B ? n * P_LDB + k : (n >> 2) * P_BBS + k * P_LDB + (n & 3u))]);
}

void main() {
  const uint K = P_K, M = P_M, N = P_N;
  const uint tx = gl_LocalInvocationID.x, ty = gl_LocalInvocationID.y;
  const uint tid = ty * WG_X + tx, threads = WG_X * WG_Y;
  const uint m0 = gl_WorkGroupID.y * BM, n0 = gl_WorkGroupID.x * BN, batch = gl_WorkGroupID.z;
  a_base = batch * P_SA;
  b_base = batch * P_SB;

  float acc[4][4];
  for (uint i = 0u; i < 4u; ++i)
    for (uint j = 0u; j < 4u; ++j) acc[i][j] = 0.0;

  // Neighbouring invocations read neighbouring addresses: K-fastest where K is contiguous.
  const bool a_k_fast = !TRANS_A;
  const bool b_k_fast = TRANS_B;
  for (uint k0 = 0u; k0 < K; k0 += TILE) {
    for (uint i = tid; i < TILE * BM; i += threads) {
      const uint kk = a_k_fast ? i % TILE : i / BM, mm = a_k_fast ? i / TILE : i % BM;
      As[kk * BM + mm] = load_a(m0 + mm, k0 + kk);
    }
    for (uint i = tid; i < TILE * BN; i += threads) {
      const uint kk = b_k_fast ? i % TILE : i / BN, nn = b_k_fast ? i / TILE : i % BN;
      Bs[kk * BN + nn] = load_b(n0 + nn, k0 + kk);
    }
    barrier();
    for (uint kk = 0u; kk < TILE; ++kk) {
      float a[4], b[4];
      for (uint i = 0u; i < 4u; ++i) a[i] = As[kk * BM + ty * 4u + i];
      for (uint j = 0u; j < 4u; ++j) b[j] = Bs[kk * BN + tx * 4u + j];
      for (uint i = 0u; i < 4u; ++i)
        for (uint j = 0u; j < 4u; ++j) acc[i][j] += a[i] * b[j];
    }
    barrier();
  }

  const uint ldc = P_LDC, c_base = batch * P_SC;
  for (uint i = 0u; i < 4u; ++i) {
    const uint m = m0 + ty * 4u + i;
    if (m >= M) break;
    for (uint j = 0u; j < 4u; ++j) {
      const uint n = n0 + tx * 4u + j;
      if (n >= N) break;
      float v = ALPHA * acc[i][j];
      if (HAS_BIAS) v += float(BIAS[n]);
      if (HAS_RESIDUAL) v += float(RES[c_base + m * ldc + n]);
      if (RELU) v = max(v, 0.0);
      C[c_base + m * ldc + n] = STORE_T(v);
    }
  }
}
