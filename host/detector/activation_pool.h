#pragma once
// Activation tensors of one recorded network, placed by lifetime (issue 23: the full detector at
// 1071x800 held 296 MiB when tensors were shared only between equal shapes).
//
// A network is recorded twice. The first recording (no plan) shares a tensor between acquires of
// the same shape, as before, and logs every acquire and release. plan_activations() turns that
// log into offsets in one arena: tensors whose lifetimes overlap never share bytes, and the
// others may. The second recording, given the plan, places each acquire at its offset as a view
// of the arena (rt::Tensor::view); the first recording's memory is gone by then. Reuse is safe
// because the stream orders a write after every earlier read of the same bytes (runtime/hazard.h).
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "runtime/device.h"
#include "runtime/tensor.h"

namespace odam::detector {

// One acquire's bytes and the span of the log during which it is live: from its acquire to its
// release (or to the end of the recording when it is never released, as the outputs are).
struct ActivationLifetime {
  size_t bytes = 0;
  size_t first = 0, last = 0;  // positions in the log, inclusive
};

struct ActivationPlan {
  std::vector<size_t> offsets;  // per acquire, in order, multiples of the alignment
  size_t bytes = 0;             // the arena: the largest offset + size
};

// Greedy by size (the largest tensor first, each at the lowest aligned offset where it overlaps
// no placed tensor live at the same time): an offline placement that comes within a few percent
// of the largest set of simultaneously live bytes on networks like this one.
ActivationPlan plan_activations(const std::vector<ActivationLifetime>& lifetimes, size_t alignment);

class ActivationPool {
 public:
  // Without a plan: the first recording. With one: the second, in an arena of plan->bytes.
  explicit ActivationPool(rt::Device& device, std::optional<ActivationPlan> plan = std::nullopt);

  rt::Tensor& acquire(const std::vector<int64_t>& shape, const std::string& name);
  void release(const rt::Tensor& t);
  // The device memory the pool holds.
  size_t bytes() const;
  // Every acquire of this recording so far, with its lifetime.
  std::vector<ActivationLifetime> lifetimes() const;

 private:
  struct Entry {
    std::unique_ptr<rt::Tensor> tensor;
    bool busy;
    size_t acquire = 0;  // the index of the acquire that holds it
  };
  rt::Device& device_;
  std::optional<ActivationPlan> plan_;
  std::optional<rt::Tensor> arena_;
  std::vector<Entry> entries_;
  std::vector<ActivationLifetime> log_;
  size_t events_ = 0;  // acquires and releases so far
};

}  // namespace odam::detector
