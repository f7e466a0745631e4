// odam-variants: portable cpu portable_f16 portable_w16 cpu_w16
// NHWC convolution as an implicit gemm, with folded batch norm (bias), residual and relu fused.
#version 450
#extension GL_GOOGLE_include_directive : require
#define CONV 1
#include "common.glsl"
#include "matmul_params.glsl"
#ifdef TIER_CPU
#include "matmul_cpu.glsl"
#else
#include "matmul_portable.glsl"
#endif
