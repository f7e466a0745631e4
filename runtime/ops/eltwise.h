#pragma once
// Elementwise add, mul, relu, sigmoid and add+relu. The second operand either has as many
// elements as the first or divides it, and is then broadcast over rows (a per-channel bias
// on a [rows, C] tensor). Portable tier also in fp16 storage.
#include "runtime/stream.h"
#include "runtime/tensor.h"

namespace odam::rt::ops {

enum class EltOp : uint32_t { Add = 0, Mul = 1, Relu = 2, Sigmoid = 3, AddRelu = 4 };

// out = op(a, b); b is ignored (may be null) for Relu and Sigmoid. out may alias a.
void eltwise(Stream& s, EltOp op, const Tensor& a, const Tensor* b, Tensor& out, const std::string& name = "eltwise");

}  // namespace odam::rt::ops
