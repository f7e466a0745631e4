#pragma once
// The detector's weights on the device, prepared once at load: batch norm folded into the
// convolutions, nn.MultiheadAttention's in_proj split into its q/k/v row blocks, projections
// that share an input concatenated into one matrix, and the terms that depend only on the
// learned queries (query_pos, and the whole first self-attention, whose target is zero)
// computed on the host in double precision. On the cpu tier every gemm/conv weight is packed
// (BLayout::Packed4, the fastest layout there).
#include <cstdint>
#include <optional>
#include <vector>

#include "host/detector/architecture.h"
#include "host/io/checkpoint.h"
#include "host/nn/layers.h"
#include "runtime/device.h"
#include "runtime/ops/matmul.h"
#include "runtime/tensor.h"

namespace odam::detector {

struct ResidualBlock {
  nn::Conv conv1, conv2;
  std::optional<nn::Conv> conv3;       // Bottleneck only
  std::optional<nn::Conv> downsample;  // the first block of a layer that changes stride or width
};

struct Backbone {
  nn::Conv stem;
  std::vector<std::vector<ResidualBlock>> layers;
};

struct EncoderLayer {
  nn::Linear qk;  // [2d, d]: q and k rows of in_proj, applied to src + pos
  nn::Linear v;   // [d, d], applied to src
  nn::Linear out, linear1, linear2;
  nn::Norm norm1, norm2;
};

struct DecoderLayer {
  // Self-attention q|k|v = tgt W_in^T + self_residual, with self_residual [Q, 3d] =
  // [query_pos W_q^T + b_q | query_pos W_k^T + b_k | b_v]. Empty in the first layer.
  nn::Linear self_qkv;
  rt::Tensor self_residual;
  nn::Linear self_out;
  // Cross-attention q = tgt W_q^T + cross_q_residual, with cross_q_residual [Q, d] =
  // query_pos W_q^T + b_q. Empty in the first layer.
  nn::Linear cross_q;
  rt::Tensor cross_q_residual;
  nn::Linear cross_out, linear1, linear2;
  nn::Norm norm1, norm2, norm3;
};

struct Decoder {
  // The first layer starts from tgt = 0, so its self-attention returns b_v for every query:
  // tgt after norm1 is one constant row (first_tgt, [Q, d]) and its cross-attention queries
  // are (first_tgt + query_pos) W_q^T + b_q (first_cross_q, [Q, d]).
  rt::Tensor first_tgt, first_cross_q;
  std::vector<DecoderLayer> layers;
  // The cross-attention K (of memory + pos) and V (of memory) projections of every layer as
  // one [layers * d, d] matrix each; layer l's columns are l*d .. (l+1)*d.
  nn::Linear memory_k, memory_v;
  nn::Norm norm;
};

struct Heads {
  nn::Linear cls;               // [classes + 1, d]
  nn::Linear hidden1;           // the five MLPs' first layers stacked: [5h, d], relu
  rt::Tensor hidden2_weight;    // their second layers, five [h, h] matrices (one batched gemm)
  rt::Tensor hidden2_residual;  // [Q, 5h]: their biases, in the layout of the gemm's output
  nn::Linear box;               // bbox_embed's last layer [4, h], then sigmoid
  nn::Linear rest;              // offset/angle/size/depth last layers [2 + bins + 3 + 1, 5h], block-diagonal
                                // over the hidden columns (zero over bbox's)
  uint32_t rest_width = 0;
};

struct Weights {
  rt::ops::BLayout layout = rt::ops::BLayout::NK;  // of every gemm and conv weight
  Backbone backbone;
  nn::Conv input_proj;
  std::vector<EncoderLayer> encoder;
  Decoder decoder;
  Heads heads;
};

// Uploads everything the network reads; `a` must come from infer_architecture(ckpt).
// Gemm and conv weights are stored as `weight_type`; biases and norms stay fp32.
Weights load_weights(rt::Device& device, const io::Checkpoint& ckpt, const Architecture& a, rt::DType weight_type);

}  // namespace odam::detector
