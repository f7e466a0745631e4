#include "host/detector/activation_pool.h"

#include "host/core/error.h"

namespace odam::detector {

rt::Tensor& ActivationPool::acquire(const std::vector<int64_t>& shape, const std::string& name) {
  for (auto& e : entries_)
    if (!e.busy && e.tensor->shape() == shape) {
      e.busy = true;
      return *e.tensor;
    }
  entries_.push_back({std::make_unique<rt::Tensor>(device_, shape, rt::DType::F32, name), true});
  return *entries_.back().tensor;
}

void ActivationPool::release(const rt::Tensor& t) {
  for (auto& e : entries_)
    if (e.tensor.get() == &t) {
      e.busy = false;
      return;
    }
  throw Error("activation pool: tensor '" + t.name() + "' was not acquired from this pool");
}

size_t ActivationPool::bytes() const {
  size_t n = 0;
  for (const auto& e : entries_) n += e.tensor->bytes();
  return n;
}

}  // namespace odam::detector
