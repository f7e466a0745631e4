// Shared by every kernel. Tier-dependent element access: the cpu tier reads through storage
// texel buffers, which llvmpipe turns into vector gathers (SSBO loads at lane-varying
// addresses become per-lane loops there); the portable tier reads SSBOs, optionally fp16.
// All arithmetic and every reduction is fp32.
#extension GL_EXT_shader_explicit_arithmetic_types : enable
#if defined(FP16) || defined(WEIGHTS_F16)
#extension GL_EXT_shader_16bit_storage : require
#endif
#ifdef FP16
#define STORE_T float16_t
#else
#define STORE_T float
#endif
// Weights (gemm/conv B operands): fp16 with WEIGHTS_F16 while activations stay fp32.
#if defined(FP16) || defined(WEIGHTS_F16)
#define WEIGHT_T float16_t
#else
#define WEIGHT_T float
#endif

#ifdef TIER_CPU
#define DECLARE_INPUT(b, name) layout(binding = b, r32f) uniform readonly imageBuffer name
#define LOAD(name, i) imageLoad(name, int(i)).x
#else
#define DECLARE_INPUT(b, name) layout(std430, binding = b) readonly buffer name##_ssbo { STORE_T name[]; }
#define LOAD(name, i) float(name[i])
#endif
#define DECLARE_OUTPUT(b, name) layout(std430, binding = b) writeonly buffer name##_ssbo { STORE_T name[]; }
#define DECLARE_INOUT(b, name) layout(std430, binding = b) buffer name##_ssbo { STORE_T name[]; }
#define STORE(name, i, v) name[i] = STORE_T(v)

// Workgroup size: constant ids 0..2, always specialized by the runtime. Shaders read WG_X etc.,
// never gl_WorkGroupSize: lavapipe (Mesa 22.3) evaluates gl_WorkGroupSize with the SPIR-V
// defaults (1) instead of the specialized values.
layout(local_size_x_id = 0, local_size_y_id = 1, local_size_z_id = 2) in;
layout(constant_id = 0) const uint WG_X = 1;
layout(constant_id = 1) const uint WG_Y = 1;
layout(constant_id = 2) const uint WG_Z = 1;

// A shape value: the specialization constant when it is non-zero, else the push constant.
#define SHAPE(spec, push) ((spec) != 0u ? (spec) : (push))

// Invocation index over a 2D grid of 1D workgroups (x wraps at the workgroup-count limit).
uint flat_index() {
  return (gl_WorkGroupID.y * gl_NumWorkGroups.x + gl_WorkGroupID.x) * WG_X + gl_LocalInvocationID.x;
}
