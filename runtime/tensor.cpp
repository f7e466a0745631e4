#include "runtime/tensor.h"

#include <utility>

#include "runtime/error.h"
#include "runtime/half.h"

namespace odam::rt {

std::string shape_string(const std::vector<int64_t>& shape) {
  std::string s = "[";
  for (size_t i = 0; i < shape.size(); ++i) s += (i ? "," : "") + std::to_string(shape[i]);
  return s + "]";
}

Tensor::Tensor(Device& device, std::vector<int64_t> shape, DType dtype, std::string name)
    : device_(&device), shape_(std::move(shape)), dtype_(dtype), name_(std::move(name)) {
  numel_ = 1;
  for (auto d : shape_) {
    if (d < 0) throw Error("tensor " + name_ + ": negative dimension in shape " + shape_string(shape_));
    numel_ *= d;
  }
  slice_ = device.memory().allocate(bytes());
}

Tensor Tensor::view(Device& device, const BufferSlice& within, VkDeviceSize offset, std::vector<int64_t> shape,
                    DType dtype, std::string name) {
  Tensor t;
  t.shape_ = std::move(shape);
  t.dtype_ = dtype;
  t.name_ = std::move(name);
  t.numel_ = 1;
  for (auto d : t.shape_) {
    if (d < 0) throw Error("tensor " + t.name_ + ": negative dimension in shape " + shape_string(t.shape_));
    t.numel_ *= d;
  }
  if (offset % device.memory().alignment() != 0 || offset > within.size || t.bytes() > within.size - offset)
    throw Error("tensor " + t.name_ + " " + shape_string(t.shape_) + ": a view of " + std::to_string(t.bytes()) +
                " bytes at " + std::to_string(offset) + " does not fit an aligned place in " +
                std::to_string(within.size) + " bytes");
  t.device_ = &device;
  t.owns_ = false;
  t.slice_ = BufferSlice{within.buffer, within.offset + offset, t.bytes(), within.mapped, within.block};
  return t;
}

Tensor::~Tensor() { reset(); }

void Tensor::reset() {
  if (device_ && owns_) device_->memory().release(slice_);
  device_ = nullptr;
  slice_ = {};
  owns_ = true;
}

Tensor::Tensor(Tensor&& o) noexcept { *this = std::move(o); }

Tensor& Tensor::operator=(Tensor&& o) noexcept {
  if (this != &o) {
    reset();
    device_ = std::exchange(o.device_, nullptr);
    slice_ = std::exchange(o.slice_, {});
    shape_ = std::move(o.shape_);
    numel_ = o.numel_;
    dtype_ = o.dtype_;
    name_ = std::move(o.name_);
    owns_ = std::exchange(o.owns_, true);
  }
  return *this;
}

void Tensor::upload(std::span<const float> values) {
  if (static_cast<int64_t>(values.size()) != numel_)
    throw Error("tensor " + name_ + " " + shape_string(shape_) + ": upload of " + std::to_string(values.size()) +
                " values, expected " + std::to_string(numel_));
  if (dtype_ == DType::F32) {
    device_->upload(slice_, values.data(), bytes());
    return;
  }
  std::vector<uint16_t> h(values.size());
  for (size_t i = 0; i < h.size(); ++i) h[i] = float_to_half(values[i]);
  device_->upload(slice_, h.data(), bytes());
}

std::vector<float> Tensor::download() const {
  std::vector<float> out(static_cast<size_t>(numel_));
  if (dtype_ == DType::F32) {
    device_->download(slice_, out.data(), bytes());
    return out;
  }
  std::vector<uint16_t> h(out.size());
  device_->download(slice_, h.data(), bytes());
  for (size_t i = 0; i < h.size(); ++i) out[i] = half_to_float(h[i]);
  return out;
}

}  // namespace odam::rt
