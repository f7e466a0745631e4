// odam-variants: portable cpu portable_f16 portable_w16 cpu_w16
// Batched matrix product with fused bias, residual and relu (see matmul_params.glsl).
#version 450
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"
#include "matmul_params.glsl"
#ifdef TIER_CPU
#include "matmul_cpu.glsl"
#else
#include "matmul_portable.glsl"
#endif
