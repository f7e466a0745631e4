#include "host/detector/activation_pool.h"

#include <algorithm>
#include <numeric>

#include "host/core/error.h"

namespace odam::detector {

ActivationPlan plan_activations(const std::vector<ActivationLifetime>& lifetimes, size_t alignment) {
  const auto aligned = [&](size_t b) { return (b + alignment - 1) / alignment * alignment; };
  std::vector<size_t> order(lifetimes.size());
  std::iota(order.begin(), order.end(), size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t a, size_t b) { return lifetimes[a].bytes > lifetimes[b].bytes; });
  ActivationPlan plan;
  plan.offsets.assign(lifetimes.size(), 0);
  std::vector<size_t> placed;
  for (const size_t i : order) {
    const ActivationLifetime& t = lifetimes[i];
    // The placed tensors live at the same time, by offset; t goes into the first gap it fits.
    std::vector<std::pair<size_t, size_t>> busy;  // [begin, end) in bytes
    for (const size_t j : placed)
      if (lifetimes[j].first <= t.last && t.first <= lifetimes[j].last)
        busy.push_back({plan.offsets[j], plan.offsets[j] + aligned(lifetimes[j].bytes)});
    std::sort(busy.begin(), busy.end());
    size_t offset = 0;
    for (const auto& [begin, end] : busy) {
      if (offset + aligned(t.bytes) <= begin) break;
      offset = std::max(offset, end);
    }
    plan.offsets[i] = offset;
    plan.bytes = std::max(plan.bytes, offset + aligned(t.bytes));
    placed.push_back(i);
  }
  return plan;
}

ActivationPool::ActivationPool(rt::Device& device, std::optional<ActivationPlan> plan)
    : device_(device), plan_(std::move(plan)) {
  if (plan_ && plan_->bytes > 0)
    arena_.emplace(device_, std::vector<int64_t>{int64_t(plan_->bytes / sizeof(float))}, rt::DType::F32, "activations");
}

rt::Tensor& ActivationPool::acquire(const std::vector<int64_t>& shape, const std::string& name) {
  const size_t index = log_.size();
  size_t bytes = sizeof(float);
  for (const int64_t d : shape) bytes *= size_t(std::max<int64_t>(d, 0));
  log_.push_back({bytes, events_, SIZE_MAX});
  ++events_;
  if (plan_) {
    if (index >= plan_->offsets.size())
      throw Error("activation pool: acquire " + std::to_string(index) + " ('" + name + "') beyond the plan's " +
                  std::to_string(plan_->offsets.size()));
    entries_.push_back({std::make_unique<rt::Tensor>(rt::Tensor::view(device_, arena_->slice(), plan_->offsets[index],
                                                                      shape, rt::DType::F32, name)),
                        true, index});
    return *entries_.back().tensor;
  }
  for (auto& e : entries_)
    if (!e.busy && e.tensor->shape() == shape) {
      e.busy = true;
      e.acquire = index;
      return *e.tensor;
    }
  entries_.push_back({std::make_unique<rt::Tensor>(device_, shape, rt::DType::F32, name), true, index});
  return *entries_.back().tensor;
}

void ActivationPool::release(const rt::Tensor& t) {
  for (auto& e : entries_)
    if (e.tensor.get() == &t && e.busy) {
      e.busy = false;
      log_[e.acquire].last = events_++;
      return;
    }
  throw Error("activation pool: tensor '" + t.name() + "' was not acquired from this pool");
}

size_t ActivationPool::bytes() const {
  if (plan_) return arena_ ? arena_->bytes() : 0;
  size_t n = 0;
  for (const auto& e : entries_) n += e.tensor->bytes();
  return n;
}

std::vector<ActivationLifetime> ActivationPool::lifetimes() const {
  std::vector<ActivationLifetime> out = log_;
  for (auto& t : out)
    if (t.last == SIZE_MAX) t.last = events_;  // live to the end
  return out;
}

}  // namespace odam::detector
