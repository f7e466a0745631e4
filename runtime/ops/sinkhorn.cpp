#include "runtime/ops/sinkhorn.h"

#include "runtime/error.h"
#include "runtime/ops/op_support.h"

namespace odam::rt::ops {

void log_sinkhorn(Stream& s, const Tensor& scores, const Tensor& bin_score, Tensor& out, uint32_t batch, uint32_t m,
                  uint32_t n, uint32_t iters, const std::string& name) {
  if (batch == 0) throw Error(name + ": batch must be at least 1");
  if (m == 0 || n == 0 || m > kSinkhornMaxSide || n > kSinkhornMaxSide)
    throw Error(name + ": " + std::to_string(m) + "x" + std::to_string(n) + " scores, expected both sides in 1.." +
                std::to_string(kSinkhornMaxSide));
  expect_numel("log_sinkhorn", scores, int64_t(batch) * m * n);
  expect_numel("log_sinkhorn", bin_score, 1);
  expect_numel("log_sinkhorn", out, int64_t(batch) * (m + 1) * (n + 1));
  for (const Tensor* t : {&scores, &bin_score, static_cast<const Tensor*>(&out)})
    expect_dtype("log_sinkhorn", *t, DType::F32);

  // One workgroup per batch item; an invocation per row (then column) of the couplings.
  const uint32_t local = 64;
  const BindingKind in = input_kind(s);
  const Kernel& k = s.device().pipelines().get({variant(s, "sinkhorn"), {in, in, BindingKind::Storage}, 8,
                                                {local, 1, 1}, {iters, shape_constant(s, m), shape_constant(s, n)}});
  struct {
    uint32_t m, n;
  } push{m, n};
  s.dispatch(k, {Arg(scores, Access::Read), Arg(bin_score, Access::Read), Arg(out, Access::Write)}, push,
             {batch, 1, 1}, name);
}

}  // namespace odam::rt::ops
