#pragma once
// Records the detector's layers into a stream: one function per part of the network, sharing
// the stream, the activation pool, the weight layout and the architecture.
#include <cstdint>
#include <string>

#include "host/detector/activation_pool.h"
#include "host/detector/architecture.h"
#include "host/detector/weights.h"
#include "runtime/stream.h"

namespace odam::detector {

// An NHWC map [1, height, width, channels] of the pool (or the input image).
struct FeatureMap {
  rt::Tensor* tensor = nullptr;
  uint32_t height = 0, width = 0, channels = 0;
};

struct HeadOutputs {
  rt::Tensor *logits, *boxes, *rest;  // [Q, classes + 1], [Q, 4] after sigmoid, [Q, rest_width]
};

struct Recorder {
  rt::Stream& stream;
  ActivationPool& pool;
  rt::ops::BLayout layout;
  const Architecture& arch;

  // out = relu?(conv(in) + bias (+ out when accumulate)); out is a new pool tensor unless
  // `accumulate` is given, which is then both the residual and the output.
  FeatureMap conv(const nn::Conv& c, const FeatureMap& in, bool relu, const std::string& name,
                  FeatureMap* accumulate = nullptr);
  // out[rows, l.out] = relu?(x l.weight^T + l.bias + residual); residual may be out itself.
  void linear(const rt::Tensor& x, const nn::Linear& l, rt::Tensor& out, uint32_t rows, const rt::Tensor* residual,
              bool relu, const std::string& name);

  // Each part's dispatches, in network order.
  FeatureMap backbone(const Backbone& w, FeatureMap image);
  // src [tokens, d] in place.
  void encoder(const std::vector<EncoderLayer>& w, rt::Tensor& src, const rt::Tensor& pos, uint32_t tokens);
  // The decoder's output after decoder.norm, [Q, d].
  rt::Tensor& decoder(const Decoder& w, const rt::Tensor& memory, const rt::Tensor& pos, uint32_t tokens);
  HeadOutputs heads(const Heads& w, const rt::Tensor& hs);
};

}  // namespace odam::detector
