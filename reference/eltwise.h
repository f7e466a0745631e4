#pragma once
// CPU references, in double precision, for the elementwise kernels.
#include <cstdint>
#include <vector>

namespace odam::ref {

enum class Elt { Add, Mul, Relu, Sigmoid, AddRelu };

// out[i] = op(a[i], b[i % b.size()]); b unused for unary ops.
std::vector<double> eltwise(Elt op, const std::vector<float>& a, const std::vector<float>& b);

}  // namespace odam::ref
