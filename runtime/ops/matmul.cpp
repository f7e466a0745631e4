#include "runtime/ops/matmul.h"

#include <algorithm>
#include <bit>

#include "runtime/error.h"
#include "runtime/ops/op_support.h"

namespace odam::rt::ops {

std::vector<float> pack_b4(std::span<const float> nk, uint32_t N, uint32_t K) {
  if (nk.size() != size_t(N) * K)
    throw Error("pack_b4: " + std::to_string(nk.size()) + " values, expected " + std::to_string(size_t(N) * K));
  const uint32_t blocks = (N + 3) / 4;
  std::vector<float> packed(size_t(blocks) * K * 4, 0.0f);
  for (uint32_t n = 0; n < N; ++n)
    for (uint32_t k = 0; k < K; ++k) packed[(size_t(n / 4) * K + k) * 4 + n % 4] = nk[size_t(n) * K + k];
  return packed;
}

}  // namespace odam::rt::ops

namespace odam::rt::ops::detail {

namespace {
constexpr uint32_t F_TRANS_A = 1, F_TRANS_B = 2, F_BIAS = 4, F_RESIDUAL = 8, F_RELU = 16, F_VEC_A = 32, F_VEC_B = 64;
constexpr uint32_t kPortableLocal = 16, kPortableK = 16;
// Rows per lane group on the cpu tier, capped at the subgroup (a row is broadcast from its lane).
// 16 at llvmpipe's 16 lanes spills accumulators yet halves B's gathers per flop: 1.3x over 8
// (docs/kernels.md, "Vector width"); at 8 lanes 8 stays best (6 and 7 were slower).
constexpr uint32_t kCpuRows = 16;

// Workgroup rows of the portable tier: 16 (a 16x16 workgroup) where the device allows 256
// invocations, else the largest power of two that fits (16x8 at Vulkan's minimum of 128). The
// shader sizes its tile and shared memory from WG_X and WG_Y.
uint32_t portable_rows(const Capabilities& c) {
  const uint32_t fit =
      std::min({kPortableLocal, c.max_workgroup_invocations / kPortableLocal, c.max_workgroup_size[1]});
  return std::bit_floor(std::max(fit, 1u));
}
}  // namespace

void dispatch_matmul(Stream& s, const MatmulCall& call, const Tensor& a, const Tensor& b, Tensor& c,
                     const Epilogue& epi, const std::string& name) {
  const MatmulPush& p = call.p;
  if (p.M == 0 || p.N == 0) return;
  const DType dt = storage_type(s, true);
  const char* op = call.conv ? "conv2d" : "gemm";
  // fp16 weights beside fp32 activations: the _w16 variants read B through halves.
  const bool w16 = dt == DType::F32 && b.dtype() == DType::F16;
  if (w16 && !s.device().fp16_weights())
    throw Error(name + ": weights '" + b.name() + "' are fp16, which this device's " + tier_name(s.device().tier()) +
                " tier cannot read; upload them as fp32");
  for (const Tensor* t : {&a, static_cast<const Tensor*>(&c), epi.bias, epi.residual})
    if (t) expect_dtype(op, *t, dt);
  if (!w16) expect_dtype(op, b, dt);
  if (a.slice().buffer == c.slice().buffer && a.slice().offset == c.slice().offset)
    throw Error(name + ": the output must not alias the input '" + a.name() + "'");
  if (epi.bias) expect_numel(op, *epi.bias, p.N);
  if (epi.residual && epi.residual->numel() < c.numel())
    throw Error(name + ": residual '" + epi.residual->name() + "' is smaller than the output");

  const bool cpu = s.device().tier() == Tier::CpuDriver;
  uint32_t flags = (call.trans_a ? F_TRANS_A : 0) | (call.b_layout == BLayout::NK ? F_TRANS_B : 0) |
                   (epi.bias ? F_BIAS : 0) | (epi.residual ? F_RESIDUAL : 0) | (epi.relu ? F_RELU : 0);
  if (cpu) flags |= (call.vec_a ? F_VEC_A : 0) | (call.vec_b ? F_VEC_B : 0);

  const uint32_t sg = s.device().caps().subgroup_size;
  const uint32_t tile = cpu ? std::min(kCpuRows, sg) : kPortableK;
  const uint32_t rows = cpu ? 1 : portable_rows(s.device().caps());
  const std::array<uint32_t, 3> local =
      cpu ? std::array<uint32_t, 3>{sg, 1, 1} : std::array<uint32_t, 3>{kPortableLocal, rows, 1};
  auto sc = [&](uint32_t v) { return shape_constant(s, v); };
  std::vector<uint32_t> constants = {sc(p.M),
                                     sc(p.N),
                                     sc(p.K),
                                     sc(p.lda),
                                     sc(p.ldb),
                                     sc(p.ldc),
                                     sc(p.sa),
                                     sc(p.sb),
                                     sc(p.sc),
                                     flags,
                                     spec_float(epi.alpha),
                                     tile,
                                     sc(p.H),
                                     sc(p.W),
                                     sc(p.cin),
                                     sc(p.oh),
                                     sc(p.ow),
                                     sc(p.kh),
                                     sc(p.kw),
                                     sc(p.stride),
                                     sc(p.pad),
                                     sc(p.bbs),
                                     sc(p.dil)};

  const Tensor& bias = epi.bias ? *epi.bias : b;
  const Tensor& res = epi.residual ? *epi.residual : a;
  const Access c_access = epi.residual == &c ? Access::ReadWrite : Access::Write;
  const std::string family = call.conv ? "conv2d" : "gemm";
  const std::string shader = w16 ? family + (cpu ? "_cpu_w16" : "_portable_w16") : variant(s, family, true);
  const BindingKind b4 = w16 ? BindingKind::TexelRGBA16F : BindingKind::TexelRGBA32F;
  const BindingKind b1 = w16 ? BindingKind::TexelR16F : BindingKind::TexelR32F;
  if (cpu) {
    const Kernel& k =
        s.device().pipelines().get({shader,
                                    {BindingKind::TexelRGBA32F, BindingKind::TexelR32F, b4, b1, BindingKind::TexelR32F,
                                     BindingKind::TexelR32F, BindingKind::Storage, BindingKind::TexelRGBA32F},
                                    sizeof(MatmulPush),
                                    local,
                                    constants});
    s.dispatch(k,
               {Arg(a, Access::Read), Arg(a, Access::Read), Arg(b, Access::Read), Arg(b, Access::Read),
                Arg(bias, Access::Read), Arg(res, Access::Read), Arg(c, c_access), Arg(res, Access::Read)},
               p, {ceil_div(p.N, 4ull * sg), ceil_div(p.M, tile), call.batch}, name);
  } else {
    const Kernel& k = s.device().pipelines().get(
        {shader, std::vector<BindingKind>(5, BindingKind::Storage), sizeof(MatmulPush), local, constants});
    s.dispatch(
        k,
        {Arg(a, Access::Read), Arg(b, Access::Read), Arg(bias, Access::Read), Arg(res, Access::Read), Arg(c, c_access)},
        p, {ceil_div(p.N, 4ull * kPortableLocal), ceil_div(p.M, 4ull * rows), call.batch}, name);
  }
}

}  // namespace odam::rt::ops::detail
