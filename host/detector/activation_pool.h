#pragma once
// Activation tensors of one recorded network, reused by shape: a tensor released during
// recording is handed to a later acquire of the same shape, so the backbone's feature maps
// share a few buffers instead of holding one each. Reuse is safe because the stream orders
// a later write after every earlier read of the same memory (write-after-read barriers).
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "runtime/device.h"
#include "runtime/tensor.h"

namespace odam::detector {

class ActivationPool {
 public:
  explicit ActivationPool(rt::Device& device) : device_(device) {}

  rt::Tensor& acquire(const std::vector<int64_t>& shape, const std::string& name);
  void release(const rt::Tensor& t);
  size_t bytes() const;

 private:
  struct Entry {
    std::unique_ptr<rt::Tensor> tensor;
    bool busy;
  };
  rt::Device& device_;
  std::vector<Entry> entries_;
};

}  // namespace odam::detector
