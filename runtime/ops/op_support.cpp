#include "runtime/ops/op_support.h"

#include <algorithm>
#include <bit>

#include "runtime/error.h"

namespace odam::rt::ops {

std::string variant(const Stream& s, const std::string& family, bool has_f16) {
  if (s.device().tier() == Tier::CpuDriver) return family + "_cpu";
  return family + (storage_type(s, has_f16) == DType::F16 ? "_portable_f16" : "_portable");
}

DType storage_type(const Device& d, bool has_f16) {
  return has_f16 && d.fp16() && d.tier() == Tier::Portable ? DType::F16 : DType::F32;
}

DType weight_type(const Device& d, bool fp16_weights) {
  return fp16_weights && d.fp16_weights() && storage_type(d, true) == DType::F32 ? DType::F16 : storage_type(d, true);
}

BindingKind input_kind(const Stream& s) {
  return s.device().tier() == Tier::CpuDriver ? BindingKind::TexelR32F : BindingKind::Storage;
}

uint32_t fit_local_1d(const Capabilities& caps, uint32_t preferred) {
  const uint32_t limit = std::min(caps.max_workgroup_invocations, caps.max_workgroup_size[0]);
  if (limit == 0) throw Error("Vulkan device '" + caps.name + "' reports no compute workgroup size");
  const uint32_t fit = std::bit_floor(std::min(std::max(preferred, 1u), limit));
  const uint32_t subgroup = std::bit_floor(std::max(caps.subgroup_size, 1u));
  return subgroup <= limit ? std::max(fit, subgroup) : fit;
}

uint32_t local_1d(const Stream& s) {
  const Device& d = s.device();
  return fit_local_1d(d.caps(), d.tier() == Tier::CpuDriver ? kCpuLocal1d : kPortableLocal1d);
}

std::array<uint32_t, 3> grid_1d(const Stream& s, uint64_t items, uint32_t local) {
  const uint64_t groups = (items + local - 1) / local;
  const uint64_t max_x = s.device().caps().max_workgroup_count[0];
  if (groups <= max_x) return {static_cast<uint32_t>(groups), 1, 1};
  return {static_cast<uint32_t>(max_x), static_cast<uint32_t>((groups + max_x - 1) / max_x), 1};
}

void expect_numel(const char* op, const Tensor& t, int64_t expected) {
  if (t.numel() != expected)
    throw Error(std::string(op) + ": tensor '" + t.name() + "' " + shape_string(t.shape()) + " has " +
                std::to_string(t.numel()) + " elements, expected " + std::to_string(expected));
}

void expect_dtype(const char* op, const Tensor& t, DType want) {
  if (t.dtype() != want)
    throw Error(std::string(op) + ": tensor '" + t.name() + "' is stored as " +
                (t.dtype() == DType::F16 ? "fp16" : "fp32") + ", expected " + (want == DType::F16 ? "fp16" : "fp32"));
}

}  // namespace odam::rt::ops
