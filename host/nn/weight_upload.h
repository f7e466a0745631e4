#pragma once
// Turns checkpoint tensors (or values derived from them) into device tensors in the layouts
// the ops read: folded convolutions, gemm weights packed on the cpu tier, biases and norms.
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "host/io/checkpoint.h"
#include "host/nn/layers.h"
#include "runtime/device.h"
#include "runtime/ops/matmul.h"
#include "runtime/tensor.h"

namespace odam::nn {

class WeightUploader {
 public:
  WeightUploader(rt::Device& device, const io::Checkpoint& ckpt, rt::ops::BLayout layout,
                 rt::DType weight_type = rt::DType::F32)
      : device_(device), ckpt_(ckpt), layout_(layout), weight_type_(weight_type) {}

  rt::ops::BLayout layout() const { return layout_; }
  // A checkpoint tensor's values (float16 widened).
  std::vector<float> values(const std::string& key) const;

  rt::Tensor tensor(std::span<const float> values, std::vector<int64_t> shape, const std::string& name,
                    rt::DType type = rt::DType::F32) const;
  // An N x K gemm weight (nn.Linear's layout), packed when the layout is Packed4, stored as the
  // weight type.
  rt::Tensor matrix(std::span<const float> nk, uint32_t n, uint32_t k, const std::string& name) const;
  // nn.Linear `key`.weight and `key`.bias.
  Linear linear(const std::string& key) const;
  Linear linear(std::span<const float> nk, std::span<const float> bias, uint32_t n, uint32_t k,
                const std::string& name) const;
  Norm norm(const std::string& key) const;
  // `conv`.weight (OIHW, square kernel) with the FrozenBatchNorm `bn` folded in (eps 1e-5), or
  // with `conv`.bias when bn is empty; input channels zero-padded to a multiple of pad_in. Stride-1
  // 3x3 convolutions get Winograd weights where rt::ops::resolve_conv_algorithm picks Winograd.
  Conv conv(const std::string& conv, const std::string& bn, uint32_t stride, uint32_t pad, uint32_t pad_in = 1,
            uint32_t dilation = 1) const;

 private:
  rt::Device& device_;
  const io::Checkpoint& ckpt_;
  rt::ops::BLayout layout_;
  rt::DType weight_type_;  // of matrix(): gemm and conv B operands
};

}  // namespace odam::nn
