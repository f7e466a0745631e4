#pragma once
// A dense tensor in device memory: a slice of an Allocator block, a shape and a storage type.
// Layouts are the ops' business (see docs/runtime.md); the tensor only knows its element count.
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "runtime/device.h"

namespace odam::rt {

enum class DType : uint8_t { F32, F16 };
inline size_t dtype_bytes(DType t) { return t == DType::F16 ? 2 : 4; }

class Tensor {
 public:
  Tensor() = default;
  Tensor(Device& device, std::vector<int64_t> shape, DType dtype = DType::F32, std::string name = {});
  // A tensor in `bytes()` of memory that `within` already holds, `offset` bytes into it (a
  // multiple of the allocator's alignment): it frees nothing, and its owner keeps `within` alive
  // while it lives. Tensors whose lifetimes do not overlap can share memory this way
  // (host/detector/activation_pool.h); the stream's hazard tracking works on byte ranges, so it
  // orders their accesses as it orders any others. Throws Error when it does not fit.
  static Tensor view(Device& device, const BufferSlice& within, VkDeviceSize offset, std::vector<int64_t> shape,
                     DType dtype, std::string name);
  ~Tensor();
  Tensor(Tensor&& o) noexcept;
  Tensor& operator=(Tensor&& o) noexcept;
  Tensor(const Tensor&) = delete;
  Tensor& operator=(const Tensor&) = delete;

  // Converts to the storage type on the way in and back to fp32 on the way out.
  void upload(std::span<const float> values);
  std::vector<float> download() const;

  const std::vector<int64_t>& shape() const { return shape_; }
  int64_t numel() const { return numel_; }
  size_t bytes() const { return static_cast<size_t>(numel_) * dtype_bytes(dtype_); }
  DType dtype() const { return dtype_; }
  const BufferSlice& slice() const { return slice_; }
  const std::string& name() const { return name_; }
  Device* device() const { return device_; }
  bool empty() const { return device_ == nullptr; }

 private:
  void reset();
  Device* device_ = nullptr;
  BufferSlice slice_;
  std::vector<int64_t> shape_;
  int64_t numel_ = 0;
  DType dtype_ = DType::F32;
  std::string name_;
  bool owns_ = true;  // false for a view
};

std::string shape_string(const std::vector<int64_t>& shape);

}  // namespace odam::rt
