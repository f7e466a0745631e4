#pragma once
// Small helpers every op wrapper uses: variant naming per tier and precision, shape constants
// for the two shape paths, grid sizing, and argument checks with one-line errors.
#include <array>
#include <cstdint>
#include <string>

#include "runtime/pipeline.h"
#include "runtime/stream.h"
#include "runtime/tensor.h"

namespace odam::rt::ops {

inline uint32_t ceil_div(uint64_t a, uint64_t b) { return static_cast<uint32_t>((a + b - 1) / b); }

// The specialization-constant value for a shape: the value itself when the stream bakes
// shapes in, 0 (meaning "read the push constant") otherwise.
inline uint32_t shape_constant(const Stream& s, uint64_t v) {
  return s.shape_mode() == ShapeMode::Specialize ? static_cast<uint32_t>(v) : 0u;
}

// "<family>_cpu", "<family>_portable" or "<family>_portable_f16" for this stream's device.
std::string variant(const Stream& s, const std::string& family, bool has_f16 = false);

// Whether tensors for `family` should be stored as fp16 on this device (portable tier only).
DType storage_type(const Device& d, bool has_f16);
inline DType storage_type(const Stream& s, bool has_f16) { return storage_type(s.device(), has_f16); }

// The storage type for gemm/conv weights when the caller wants them halved (fp16_weights),
// falling back to the activations' type where the device cannot read fp16 weights.
DType weight_type(const Device& d, bool fp16_weights);

// Binding kind of a plain float input: r32f texel buffer on the cpu tier, SSBO otherwise.
BindingKind input_kind(const Stream& s);

// The workgroup size of the 1D kernels (eltwise, pools, position encodings, row reductions):
// the largest power of two <= `preferred` within maxComputeWorkGroupInvocations and
// maxComputeWorkGroupSize[0], raised to the subgroup size where the limits allow it. A power of
// two, so the portable tier's shared-memory tree reductions (softmax, layernorm) fit any result.
// Throws Error for a device that reports no compute workgroup at all.
uint32_t fit_local_1d(const Capabilities& caps, uint32_t preferred);
// What the 1D kernels prefer before the limits: 256 on the portable tier (GPUs); on the cpu
// tier measured on lavapipe (docs/kernels.md, "Workgroup sizes").
inline constexpr uint32_t kPortableLocal1d = 256, kCpuLocal1d = 256;
// fit_local_1d of this stream's tier's preference.
uint32_t local_1d(const Stream& s);

// 1D work of `items` invocations in workgroups of `local`, folded into x and y.
std::array<uint32_t, 3> grid_1d(const Stream& s, uint64_t items, uint32_t local);

// Throws "op: tensor 'name' [shape] has N elements, expected M".
void expect_numel(const char* op, const Tensor& t, int64_t expected);
// Throws if the tensor's storage type differs from what the chosen variant reads.
void expect_dtype(const char* op, const Tensor& t, DType want);

}  // namespace odam::rt::ops
