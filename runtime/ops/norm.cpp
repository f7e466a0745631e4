#include "runtime/ops/norm.h"

#include <algorithm>
#include <bit>

#include "runtime/error.h"
#include "runtime/ops/op_support.h"

namespace odam::rt::ops {

namespace {

// The cpu tier gives each row one invocation, in workgroups small enough to spread a few
// hundred rows over the cores. The portable tier gives a row about one invocation per 4
// columns, a power of two up to the workgroup (itself a power of two: local_1d).
struct RowLaunch {
  uint32_t local, row_threads;
};
RowLaunch row_launch(const Stream& s, uint32_t cols) {
  if (s.device().tier() == Tier::CpuDriver) return {fit_local_1d(s.device().caps(), 64), 1};
  const uint32_t local = local_1d(s);
  return {local, std::min(local, std::bit_ceil(ceil_div(cols, 4)))};
}

// Read, or ReadWrite when `in` is `out` itself (in place); a partial overlap would let one
// invocation overwrite what another still has to read.
Access input_access(const std::string& name, const Tensor& in, const Tensor& out) {
  const BufferSlice &a = in.slice(), &b = out.slice();
  if (a.buffer != b.buffer || a.offset + a.size <= b.offset || b.offset + b.size <= a.offset) return Access::Read;
  if (a.offset == b.offset && a.size == b.size) return Access::ReadWrite;
  throw Error(name + ": output '" + out.name() + "' partly overlaps input '" + in.name() + "'");
}

void check_rows(const std::string& name, uint32_t rows, uint32_t cols) {
  if (rows == 0 || cols == 0)
    throw Error(name + ": empty " + std::to_string(rows) + "x" + std::to_string(cols) +
                " input, expected rows and cols > 0");
}

}  // namespace

void softmax_rows(Stream& s, const Tensor& x, Tensor& out, uint32_t rows, uint32_t cols, const std::string& name) {
  check_rows(name, rows, cols);
  expect_numel("softmax", x, int64_t(rows) * cols);
  expect_numel("softmax", out, int64_t(rows) * cols);
  const DType dt = storage_type(s, true);
  expect_dtype("softmax", x, dt);
  expect_dtype("softmax", out, dt);
  const RowLaunch rl = row_launch(s, cols);
  const Kernel& k = s.device().pipelines().get({variant(s, "softmax", true),
                                                {input_kind(s), BindingKind::Storage},
                                                8,
                                                {rl.local, 1, 1},
                                                {shape_constant(s, rows), shape_constant(s, cols), rl.row_threads}});
  struct {
    uint32_t rows, cols;
  } push{rows, cols};
  s.dispatch(k, {Arg(x, input_access(name, x, out)), Arg(out, Access::Write)}, push,
             grid_1d(s, uint64_t(rows) * rl.row_threads, rl.local), name);
}

void layernorm(Stream& s, const Tensor& x, const Tensor* residual, const Tensor& gamma, const Tensor& beta, Tensor& out,
               uint32_t rows, uint32_t cols, float eps, const std::string& name) {
  check_rows(name, rows, cols);
  const Tensor& res = residual ? *residual : x;  // unread without a residual
  expect_numel("layernorm", x, int64_t(rows) * cols);
  expect_numel("layernorm", res, int64_t(rows) * cols);
  expect_numel("layernorm", out, int64_t(rows) * cols);
  expect_numel("layernorm", gamma, cols);
  expect_numel("layernorm", beta, cols);
  const DType dt = storage_type(s, true);
  for (const Tensor* t : {&x, &res, &gamma, &beta, static_cast<const Tensor*>(&out)}) expect_dtype("layernorm", *t, dt);
  const RowLaunch rl = row_launch(s, cols);
  const BindingKind in = input_kind(s);
  const Kernel& k = s.device().pipelines().get(
      {variant(s, "layernorm", true),
       {in, in, in, in, BindingKind::Storage},
       8,
       {rl.local, 1, 1},
       {shape_constant(s, rows), shape_constant(s, cols), rl.row_threads, residual ? 1u : 0u, spec_float(eps)}});
  struct {
    uint32_t rows, cols;
  } push{rows, cols};
  s.dispatch(
      k,
      {Arg(x, input_access(name, x, out)), Arg(res, input_access(name, res, out)),
       Arg(gamma, input_access(name, gamma, out)), Arg(beta, input_access(name, beta, out)), Arg(out, Access::Write)},
      push, grid_1d(s, uint64_t(rows) * rl.row_threads, rl.local), name);
}

}  // namespace odam::rt::ops
