#pragma once
// The associator's weights, prepared once at load: the encoder's Conv1d layers as gemm weights
// (its first input zero-padded to whole vec4s), and each AttentionalPropagation layer with its
// q/k/v projections in one matrix and the merge folded into the MLP on the host.
#include <cstdint>
#include <vector>

#include "host/associator/config.h"
#include "host/associator/observations.h"
#include "host/io/checkpoint.h"
#include "host/nn/layers.h"
#include "runtime/device.h"
#include "runtime/ops/matmul.h"
#include "runtime/tensor.h"

namespace odam::associator {

constexpr uint32_t kHeads = 4;               // SuperGlue's MultiHeadedAttention always has 4
constexpr uint32_t kFeatures = kObsDim - 1;  // values 1..78 feed the encoder
constexpr uint32_t kFeaturesPadded = 80;     // zero-padded so the first product reads whole vec4s

// One AttentionalPropagation layer, x += mlp([x, merge(attn(proj x, proj src))]), with the
// merge folded into mlp.0's message half on the host (double precision):
//   h = relu(W1x x + (W1m Wmerge) a + (b1 + W1m bmerge)), x += W2 h + b2.
struct PropagationLayer {
  nn::Linear qkv;      // [3d, d]: proj.0 | proj.1 | proj.2 rows
  nn::Linear mlp_x;    // [2d, d]: mlp.0 columns 0..d-1, with the folded bias
  nn::Linear mlp_msg;  // [2d, d]: mlp.0 columns d..2d-1 times merge, no bias
  nn::Linear mlp_out;  // [d, 2d]: mlp.2
};

// The associator's weights on the device, as load_weights prepares them.
struct Weights {
  rt::ops::BLayout layout = rt::ops::BLayout::NK;
  std::vector<nn::Linear> encoder;
  std::vector<PropagationLayer> fuser, gnn;
  nn::Linear final_proj;
  rt::Tensor bin_score;
};

// Checks every checkpoint key and shape against the config (naming the file and the key) and
// uploads the weights.
Weights load_weights(rt::Device& device, const io::Checkpoint& ckpt, const AssociatorConfig& config);

}  // namespace odam::associator
