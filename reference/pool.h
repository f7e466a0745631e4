#pragma once
// CPU references, in double precision, for the pooling kernels.
#include <cstdint>
#include <vector>

namespace odam::ref {

// NHWC max-pool as PyTorch's nn.MaxPool2d: padded positions are skipped, the output size is
// floor((size + 2 pad - kernel) / stride) + 1.
std::vector<double> maxpool2d(const std::vector<float>& in, uint32_t batch, uint32_t height, uint32_t width,
                              uint32_t channels, uint32_t kernel, uint32_t stride, uint32_t pad);

// out[b, c] = mean over r of in[b, r, c].
std::vector<double> mean_rows(const std::vector<float>& in, uint32_t batch, uint32_t rows, uint32_t cols);

}  // namespace odam::ref
