#pragma once
// The parts of load_weights (host/detector/weights.h), one file each: the checkpoint's tensors
// of each part of the network, prepared and uploaded.
#include <vector>

#include "host/detector/architecture.h"
#include "host/detector/weights.h"
#include "host/nn/weight_upload.h"

namespace odam::detector {

Backbone load_backbone(const nn::WeightUploader& up, const Architecture& a);
std::vector<EncoderLayer> load_encoder(const nn::WeightUploader& up, const Architecture& a);
Decoder load_decoder(const nn::WeightUploader& up, const Architecture& a);
Heads load_heads(const nn::WeightUploader& up, const Architecture& a);

}  // namespace odam::detector
