// Parameters shared by gemm.comp and conv2d.comp (one push block, one set of constants).
//   C[b] (M x N) = epilogue(alpha * op(A[b]) . op(B[b]))
// A is M x K (K x M when TRANS_A); B is N x K when TRANS_B (nn.Linear weights), else K x N
// with element (k, n) at (n / 4) * BBS + k * LDB + n % 4: BBS = 4 for a plain row-major K x N
// matrix, BBS = 4K with LDB = 4 for weights packed as [N/4][K][4] (see runtime/ops/gemm.h).
// With CONV, A is the implicit im2col matrix of an NHWC input: M = batch*OH*OW output pixels,
// K = KH*KW*CIN taps, and B the [COUT][KH][KW][CIN] weights (N = COUT, TRANS_B).
layout(constant_id = 3) const uint SPEC_M = 0;
layout(constant_id = 4) const uint SPEC_N = 0;
layout(constant_id = 5) const uint SPEC_K = 0;
layout(constant_id = 6) const uint SPEC_LDA = 0;
layout(constant_id = 7) const uint SPEC_LDB = 0;
layout(constant_id = 8) const uint SPEC_LDC = 0;
layout(constant_id = 9) const uint SPEC_SA = 0;   // batch strides, elements
layout(constant_id = 10) const uint SPEC_SB = 0;
layout(constant_id = 11) const uint SPEC_SC = 0;
layout(constant_id = 12) const uint FLAGS = 0;
layout(constant_id = 13) const float ALPHA = 1.0;
layout(constant_id = 14) const uint TILE = 8;     // cpu tier: rows per lane group; portable: K tile
layout(constant_id = 15) const uint SPEC_H = 0;
layout(constant_id = 16) const uint SPEC_W = 0;
layout(constant_id = 17) const uint SPEC_CIN = 0;
layout(constant_id = 18) const uint SPEC_OH = 0;
layout(constant_id = 19) const uint SPEC_OW = 0;
layout(constant_id = 20) const uint SPEC_KH = 0;
layout(constant_id = 21) const uint SPEC_KW = 0;
layout(constant_id = 22) const uint SPEC_STRIDE = 0;
layout(constant_id = 23) const uint SPEC_PAD = 0;
layout(constant_id = 24) const uint SPEC_BBS = 0;  // K x N B: elements between 4-column blocks
layout(constant_id = 25) const uint SPEC_DIL = 0;  // conv: input pixels between adjacent taps

const uint F_TRANS_A = 1u, F_TRANS_B = 2u, F_BIAS = 4u, F_RESIDUAL = 8u, F_RELU = 16u, F_VEC_A = 32u, F_VEC_B = 64u;
const bool TRANS_A = (FLAGS & F_TRANS_A) != 0u;
const bool TRANS_B = (FLAGS & F_TRANS_B) != 0u;
const bool HAS_BIAS = (FLAGS & F_BIAS) != 0u;
const bool HAS_RESIDUAL = (FLAGS & F_RESIDUAL) != 0u;
const bool RELU = (FLAGS & F_RELU) != 0u;
const bool VEC_A = (FLAGS & F_VEC_A) != 0u;  // A rows (or conv pixels' channels) read as vec4
const bool VEC_B = (FLAGS & F_VEC_B) != 0u;

layout(push_constant) uniform Push {
  uint M, N, K, lda, ldb, ldc, sa, sb, sc;
  uint H, W, cin, oh, ow, kh, kw, stride, pad;
  uint bbs, dil;
} pc;

#define P_M SHAPE(SPEC_M, pc.M)
#define P_N SHAPE(SPEC_N, pc.N)
#define P_K SHAPE(SPEC_K, pc.K)
#define P_LDA SHAPE(SPEC_LDA, pc.lda)
#define P_LDB SHAPE(SPEC_LDB, pc.ldb)
#define P_LDC SHAPE(SPEC_LDC, pc.ldc)
#define P_SA SHAPE(SPEC_SA, pc.sa)
#define P_SB SHAPE(SPEC_SB, pc.sb)
#define P_SC SHAPE(SPEC_SC, pc.sc)
#define P_H SHAPE(SPEC_H, pc.H)
#define P_W SHAPE(SPEC_W, pc.W)
#define P_CIN SHAPE(SPEC_CIN, pc.cin)
#define P_OH SHAPE(SPEC_OH, pc.oh)
#define P_OW SHAPE(SPEC_OW, pc.ow)
#define P_KH SHAPE(SPEC_KH, pc.kh)
#define P_KW SHAPE(SPEC_KW, pc.kw)
#define P_STRIDE SHAPE(SPEC_STRIDE, pc.stride)
#define P_PAD SHAPE(SPEC_PAD, pc.pad)
#define P_BBS SHAPE(SPEC_BBS, pc.bbs)
#define P_DIL SHAPE(SPEC_DIL, pc.dil)

// An output pixel of the convolution, decoded once per row.
struct Pixel {
  uint n;
  int y0, x0;  // input coordinates of the top-left tap
  bool valid;
};
Pixel decode_pixel(uint m) {
  Pixel p;
  const uint per_image = P_OH * P_OW;
  p.valid = m < P_M;
  const uint mm = p.valid ? m : 0u;
  p.n = mm / per_image;
  const uint r = mm - p.n * per_image;
  const uint oy = r / P_OW, ox = r - (r / P_OW) * P_OW;
  p.y0 = int(oy * P_STRIDE) - int(P_PAD);
  p.x0 = int(ox * P_STRIDE) - int(P_PAD);
  return p;
}
// Element index into the NHWC input of tap (ky, kx), channel 0, or -1 in the padding.
int conv_input_index(Pixel p, uint ky, uint kx) {
  const int iy = p.y0 + int(ky * P_DIL), ix = p.x0 + int(kx * P_DIL);
  if (!p.valid || iy < 0 || ix < 0 || iy >= int(P_H) || ix >= int(P_W)) return -1;
  return int(((p.n * P_H + uint(iy)) * P_W + uint(ix)) * P_CIN);
}
