#pragma once
// CPU references, in double precision, for the row softmax and LayerNorm kernels.
#include <vector>

namespace odam::ref {

// Softmax of each row of a row-major [rows, cols] matrix.
std::vector<double> softmax_rows(const std::vector<float>& x, int rows, int cols);

// LayerNorm(x + residual) over each row, PyTorch semantics (biased variance, eps inside the
// square root); residual may be empty.
std::vector<double> layernorm(const std::vector<float>& x, const std::vector<float>& residual,
                              const std::vector<float>& gamma, const std::vector<float>& beta, int rows, int cols,
                              double eps);

}  // namespace odam::ref
