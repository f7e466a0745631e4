#include "runtime/ops/pool.h"

#include "runtime/error.h"
#include "runtime/ops/op_support.h"

namespace odam::rt::ops {
namespace {

uint32_t pooled_size(uint32_t size, uint32_t kernel, uint32_t stride, uint32_t pad) {
  if (stride == 0 || size + 2 * pad < kernel) return 0;
  return (size + 2 * pad - kernel) / stride + 1;
}

}  // namespace

uint32_t Pool2dShape::out_height() const { return pooled_size(height, kernel, stride, pad); }
uint32_t Pool2dShape::out_width() const { return pooled_size(width, kernel, stride, pad); }

void maxpool2d(Stream& s, const Tensor& in, Tensor& out, const Pool2dShape& p, const std::string& name) {
  if (p.batch == 0 || p.height == 0 || p.width == 0 || p.channels == 0)
    throw Error(name + ": empty pooling shape " + std::to_string(p.batch) + "x" + std::to_string(p.height) + "x" +
                std::to_string(p.width) + "x" + std::to_string(p.channels));
  if (p.kernel == 0 || p.stride == 0)
    throw Error(name + ": kernel " + std::to_string(p.kernel) + " and stride " + std::to_string(p.stride) +
                " must be at least 1");
  if (2 * p.pad > p.kernel)
    throw Error(name + ": pad " + std::to_string(p.pad) + " exceeds half the kernel " + std::to_string(p.kernel));
  if (p.out_height() == 0 || p.out_width() == 0)
    throw Error(name + ": kernel " + std::to_string(p.kernel) + " does not fit the padded " + std::to_string(p.height) +
                "x" + std::to_string(p.width) + " map");
  expect_numel("maxpool2d", in, int64_t(p.batch) * p.height * p.width * p.channels);
  const int64_t outputs = int64_t(p.batch) * p.out_height() * p.out_width() * p.channels;
  expect_numel("maxpool2d", out, outputs);
  const DType dt = storage_type(s, true);
  expect_dtype("maxpool2d", in, dt);
  expect_dtype("maxpool2d", out, dt);

  const uint32_t local = local_1d(s);
  const Kernel& k =
      s.device().pipelines().get({variant(s, "maxpool", true),
                                  {input_kind(s), BindingKind::Storage},
                                  16,
                                  {local, 1, 1},
                                  {p.kernel, p.stride, p.pad, shape_constant(s, p.batch), shape_constant(s, p.height),
                                   shape_constant(s, p.width), shape_constant(s, p.channels)}});
  struct {
    uint32_t batch, height, width, channels;
  } push{p.batch, p.height, p.width, p.channels};
  s.dispatch(k, {Arg(in, Access::Read), Arg(out, Access::Write)}, push, grid_1d(s, outputs, local), name);
}

void mean_rows(Stream& s, const Tensor& in, Tensor& out, uint32_t batch, uint32_t rows, uint32_t cols,
               const std::string& name) {
  if (batch == 0 || rows == 0 || cols == 0)
    throw Error(name + ": empty shape " + std::to_string(batch) + "x" + std::to_string(rows) + "x" +
                std::to_string(cols));
  expect_numel("mean_rows", in, int64_t(batch) * rows * cols);
  expect_numel("mean_rows", out, int64_t(batch) * cols);
  const DType dt = storage_type(s, true);
  expect_dtype("mean_rows", in, dt);
  expect_dtype("mean_rows", out, dt);

  const uint32_t local = local_1d(s);
  const Kernel& k =
      s.device().pipelines().get({variant(s, "meanpool", true),
                                  {input_kind(s), BindingKind::Storage},
                                  12,
                                  {local, 1, 1},
                                  {shape_constant(s, batch), shape_constant(s, rows), shape_constant(s, cols)}});
  struct {
    uint32_t batch, rows, cols;
  } push{batch, rows, cols};
  s.dispatch(k, {Arg(in, Access::Read), Arg(out, Access::Write)}, push, grid_1d(s, int64_t(batch) * cols, local), name);
}

void segment_mean(Stream& s, const Tensor& in, const Tensor& segments, const Tensor& weights, Tensor& out,
                  uint32_t batch, uint32_t rows, uint32_t cols, float scale, const std::string& name) {
  if (batch == 0 || rows == 0 || cols == 0)
    throw Error(name + ": empty shape " + std::to_string(batch) + " sequences of " + std::to_string(rows) + "x" +
                std::to_string(cols));
  expect_numel("segment_mean", in, int64_t(rows) * cols);
  expect_numel("segment_mean", segments, int64_t(batch) * 2);
  expect_numel("segment_mean", weights, int64_t(rows));
  expect_numel("segment_mean", out, int64_t(batch) * cols);
  for (const Tensor* t : {&in, &segments, &weights, static_cast<const Tensor*>(&out)})
    expect_dtype("segment_mean", *t, DType::F32);

  const uint32_t local = local_1d(s);
  const BindingKind r = input_kind(s);
  const Kernel& k =
      s.device().pipelines().get({variant(s, "segment_mean"),
                                  {r, r, r, BindingKind::Storage},
                                  8,
                                  {local, 1, 1},
                                  {shape_constant(s, batch), shape_constant(s, cols), spec_float(scale)}});
  struct {
    uint32_t batch, cols;
  } push{batch, cols};
  s.dispatch(k,
             {Arg(in, Access::Read), Arg(segments, Access::Read), Arg(weights, Access::Read), Arg(out, Access::Write)},
             push, grid_1d(s, int64_t(batch) * cols, local), name);
}

}  // namespace odam::rt::ops
