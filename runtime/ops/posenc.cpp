#include "runtime/ops/posenc.h"

#include <cmath>

#include "runtime/error.h"
#include "runtime/ops/op_support.h"

namespace odam::rt::ops {

void sine_position_2d(Stream& s, Tensor& out, const SinePosition2d& p, const std::string& name) {
  if (p.height == 0 || p.width == 0 || p.features == 0)
    throw Error(name + ": empty encoding " + std::to_string(p.height) + "x" + std::to_string(p.width) + " with " +
                std::to_string(p.features) + " features");
  if (p.valid_height > p.height || p.valid_width > p.width)
    throw Error(name + ": valid region " + std::to_string(p.valid_height) + "x" + std::to_string(p.valid_width) +
                " exceeds the " + std::to_string(p.height) + "x" + std::to_string(p.width) + " map");
  if (!(p.temperature > 0.0f)) throw Error(name + ": temperature must be positive");
  const uint32_t valid_h = p.valid_height ? p.valid_height : p.height;
  const uint32_t valid_w = p.valid_width ? p.valid_width : p.width;
  const int64_t outputs = int64_t(p.height) * p.width * 2 * p.features;
  expect_numel("sine_position_2d", out, outputs);
  expect_dtype("sine_position_2d", out, DType::F32);

  const uint32_t local = local_1d(s);
  // log2(temperature) in double: dim_t is then one exp2 in the shader instead of a pow.
  const float log2_t = static_cast<float>(std::log2(static_cast<double>(p.temperature)));
  const Kernel& k =
      s.device().pipelines().get({variant(s, "posenc_sine2d"),
                                  {BindingKind::Storage},
                                  20,
                                  {local, 1, 1},
                                  {p.normalize ? 1u : 0u, spec_float(log2_t), spec_float(p.scale),
                                   shape_constant(s, p.height), shape_constant(s, p.width), shape_constant(s, valid_h),
                                   shape_constant(s, valid_w), shape_constant(s, p.features)}});
  struct {
    uint32_t height, width, valid_h, valid_w, features;
  } push{p.height, p.width, valid_h, valid_w, p.features};
  s.dispatch(k, {Arg(out, Access::Write)}, push, grid_1d(s, outputs, local), name);
}

void sinusoidal_1d(Stream& s, const Tensor& positions, Tensor& out, uint32_t count, uint32_t dim,
                   const std::string& name) {
  if (count == 0 || dim == 0)
    throw Error(name + ": empty encoding of " + std::to_string(count) + " positions into " + std::to_string(dim) +
                " channels");
  expect_numel("sinusoidal_1d", positions, count);
  expect_numel("sinusoidal_1d", out, int64_t(count) * dim);
  expect_dtype("sinusoidal_1d", positions, DType::F32);
  expect_dtype("sinusoidal_1d", out, DType::F32);

  const uint32_t local = local_1d(s);
  const Kernel& k = s.device().pipelines().get({variant(s, "posenc_1d"),
                                                {input_kind(s), BindingKind::Storage},
                                                8,
                                                {local, 1, 1},
                                                {shape_constant(s, count), shape_constant(s, dim)}});
  struct {
    uint32_t count, dim;
  } push{count, dim};
  s.dispatch(k, {Arg(positions, Access::Read), Arg(out, Access::Write)}, push, grid_1d(s, int64_t(count) * dim, local),
             name);
}

}  // namespace odam::rt::ops
