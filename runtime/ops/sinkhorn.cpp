#include "runtime/ops/sinkhorn.h"

#include "runtime/error.h"
#include "runtime/ops/op_support.h"

namespace odam::rt::ops {

void log_sinkhorn(Stream& s, const Tensor& scores, const Tensor& bin_score, Tensor& potentials, Tensor& out,
                  uint32_t batch, uint32_t m, uint32_t n, uint32_t iters, const std::string& name) {
  if (batch == 0) throw Error(name + ": batch must be at least 1");
  if (m == 0 || n == 0 || m > kSinkhornMaxSide || n > kSinkhornMaxSide)
    throw Error(name + ": " + std::to_string(m) + "x" + std::to_string(n) + " scores, expected both sides in 1.." +
                std::to_string(kSinkhornMaxSide));
  expect_numel("log_sinkhorn", scores, int64_t(batch) * m * n);
  expect_numel("log_sinkhorn", bin_score, 1);
  expect_numel("log_sinkhorn", potentials, int64_t(batch) * (m + 1 + n + 1));
  expect_numel("log_sinkhorn", out, int64_t(batch) * (m + 1) * (n + 1));
  for (const Tensor* t :
       {&scores, &bin_score, static_cast<const Tensor*>(&potentials), static_cast<const Tensor*>(&out)})
    expect_dtype("log_sinkhorn", *t, DType::F32);

  const uint32_t local = 64;
  const BindingKind in = input_kind(s), rw = BindingKind::Storage;
  struct {
    uint32_t m, n, batch;
  } push{m, n, batch};
  // Invocations per batch item of each pass: u and v, the rows, the columns, the entries.
  const uint64_t per_item[] = {uint64_t(m) + n + 2, uint64_t(m) + 1, uint64_t(n) + 1, (uint64_t(m) + 1) * (n + 1)};
  // One pipeline per pass, looked up once: the iterations record 2 * iters dispatches of two.
  const Kernel* kernels[4];
  for (uint32_t p = 0; p < 4; ++p)
    kernels[p] =
        &s.device().pipelines().get({variant(s, "sinkhorn"),
                                     {in, in, rw, rw},
                                     sizeof(push),
                                     {local, 1, 1},
                                     {p, shape_constant(s, m), shape_constant(s, n), shape_constant(s, batch)}});
  auto pass = [&](uint32_t p, const std::string& suffix) {
    s.dispatch(*kernels[p],
               {Arg(scores, Access::Read), Arg(bin_score, Access::Read),
                Arg(potentials, p == 3   ? Access::Read
                                : p == 0 ? Access::Write
                                         : Access::ReadWrite),
                Arg(out, p == 3 ? Access::Write : Access::Read)},  // bound, unread, before the last pass
               push, grid_1d(s, batch * per_item[p], local), name + suffix);
  };
  pass(0, ".clear");
  for (uint32_t it = 0; it < iters; ++it) {
    pass(1, ".rows");
    pass(2, ".columns");
  }
  pass(3, ".assignment");
}

}  // namespace odam::rt::ops
