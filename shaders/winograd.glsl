// Shared by winograd_input.comp and winograd_output.comp: Winograd F(m x m, 3 x 3) for stride-1
// 3x3 convolutions over NHWC maps, dilated or not (see docs/kernels.md, "Winograd").
//
// A dilated 3x3 convolution (taps DIL pixels apart) is an ordinary one over each sub-lattice of
// pixels DIL apart, so an output tile is m x m output pixels DIL apart: tile row ty covers output
// rows oy0 + DIL*i (i < m) with oy0 = (ty / DIL) * m * DIL + ty % DIL, and reads input rows
// oy0 - PAD + DIL*l (l < ALPHA = m + 2), zero outside the map; columns alike. TILES_Y =
// DIL * ceil(OH / (m * DIL)). A dispatch covers one band of tile rows, ty0 to ty0 + TILES_Y - 1 here
// (TILES_Y is the band's height; rows past the map write nothing). Its tile t = (n * TILES_Y +
// ty - ty0) * TILES_X + tx, and the transformed values of element (xi, eta) of the ALPHA x ALPHA
// tile lie in matrix b = xi * ALPHA + eta:
//   V[b][t][c] (input, C = CIN padded to 4),  M[b][t][c] (product, C = COUT padded to 4).
// One invocation transforms 4 channels of one tile; every loop has a constant trip count
// (llvmpipe's loop cap, docs/kernels.md).
layout(constant_id = 3) const uint TILE_M = 4;  // output tile side m: 2, 4 or 6
layout(constant_id = 4) const uint SPEC_BATCH = 0;
layout(constant_id = 5) const uint SPEC_H = 0;  // the input map (input stage) or output map (output stage)
layout(constant_id = 6) const uint SPEC_W = 0;
layout(constant_id = 7) const uint SPEC_C = 0;  // CIN (input stage) or COUT (output stage)
layout(constant_id = 8) const uint SPEC_PAD = 0;
layout(constant_id = 9) const uint SPEC_DIL = 0;
layout(constant_id = 10) const uint SPEC_TILES_Y = 0;
layout(constant_id = 11) const uint SPEC_TILES_X = 0;
layout(constant_id = 12) const uint FLAGS = 0;

const uint F_BIAS = 1u, F_RESIDUAL = 2u, F_RELU = 4u, F_VEC = 8u;
const bool HAS_BIAS = (FLAGS & F_BIAS) != 0u;
const bool HAS_RESIDUAL = (FLAGS & F_RESIDUAL) != 0u;
const bool RELU = (FLAGS & F_RELU) != 0u;
const bool VEC = (FLAGS & F_VEC) != 0u;  // C % 4 == 0: NHWC pixels read and written as vec4
const uint ALPHA = TILE_M + 2u;

layout(push_constant) uniform Push { uint batch, h, w, c, pad, dil, tiles_y, tiles_x, ty0; } pc;

#define P_BATCH SHAPE(SPEC_BATCH, pc.batch)
#define P_H SHAPE(SPEC_H, pc.h)
#define P_W SHAPE(SPEC_W, pc.w)
#define P_C SHAPE(SPEC_C, pc.c)
#define P_PAD SHAPE(SPEC_PAD, pc.pad)
#define P_DIL SHAPE(SPEC_DIL, pc.dil)
#define P_TILES_Y SHAPE(SPEC_TILES_Y, pc.tiles_y)
#define P_TILES_X SHAPE(SPEC_TILES_X, pc.tiles_x)

// This invocation's tile and first channel; false past the last one.
struct Tile {
  uint t, n, c0;
  uint oy0, ox0;  // output coordinates of the tile's first pixel
};
bool decode_tile(out Tile tl) {
  const uint groups = (P_C + 3u) / 4u, tiles = P_TILES_Y * P_TILES_X;
  const uint i = flat_index();
  if (i >= P_BATCH * tiles * groups) return false;
  tl.c0 = (i % groups) * 4u;
  tl.t = i / groups;
  tl.n = tl.t / tiles;
  const uint r = tl.t - tl.n * tiles, band_ty = r / P_TILES_X, tx = r - band_ty * P_TILES_X;
  const uint ty = pc.ty0 + band_ty;
  const uint dil = P_DIL, span = TILE_M * dil;
  tl.oy0 = (ty / dil) * span + ty % dil;
  tl.ox0 = (tx / dil) * span + tx % dil;
  return true;
}
