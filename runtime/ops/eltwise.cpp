#include "runtime/ops/eltwise.h"

#include "runtime/error.h"
#include "runtime/ops/op_support.h"

namespace odam::rt::ops {

void eltwise(Stream& s, EltOp op, const Tensor& a, const Tensor* b, Tensor& out, const std::string& name) {
  const bool binary = op == EltOp::Add || op == EltOp::Mul || op == EltOp::AddRelu;
  if (binary && !b) throw Error(name + ": this elementwise op needs a second operand");
  const Tensor& rhs = binary ? *b : a;
  expect_numel("eltwise", out, a.numel());
  if (rhs.numel() == 0 || a.numel() % rhs.numel() != 0)
    throw Error(name + ": operand '" + rhs.name() + "' with " + std::to_string(rhs.numel()) +
                " elements neither matches nor divides " + std::to_string(a.numel()));
  const DType dt = storage_type(s, true);
  for (const Tensor* t : {&a, &rhs, static_cast<const Tensor*>(&out)}) expect_dtype("eltwise", *t, dt);

  const uint32_t local = local_1d(s);
  const BindingKind in = input_kind(s);
  const Kernel& k = s.device().pipelines().get(
      {variant(s, "eltwise", true),
       {in, in, BindingKind::Storage},
       8,
       {local, 1, 1},
       {static_cast<uint32_t>(op), shape_constant(s, a.numel()), shape_constant(s, rhs.numel())}});
  struct {
    uint32_t n, nb;
  } push{static_cast<uint32_t>(a.numel()), static_cast<uint32_t>(rhs.numel())};
  const bool in_place = out.slice().buffer == a.slice().buffer && out.slice().offset == a.slice().offset;
  s.dispatch(k, {Arg(a, in_place ? Access::ReadWrite : Access::Read), Arg(rhs, Access::Read), Arg(out, Access::Write)},
             push, grid_1d(s, a.numel(), local), name);
}

}  // namespace odam::rt::ops
