#pragma once
// ODAM's detector on the device: weights uploaded once at construction, the whole network
// recorded into one stream for an input size (re-recorded when the size changes) and run per
// image. Input: a normalised image; output: the six raw per-query outputs.
#include <cstdint>
#include <memory>
#include <span>

#include "host/detector/architecture.h"
#include "host/detector/raw_outputs.h"
#include "host/detector/weights.h"
#include "host/io/checkpoint.h"
#include "runtime/device.h"
#include "runtime/stream.h"

namespace odam::detector {

struct ActivationPlan;

struct DetectorOptions {
  bool profile = false;  // per-dispatch GPU times in stream().timings()
  rt::ShapeMode shapes = rt::ShapeMode::Specialize;
  // Gemm and conv weights stored as fp16 (half the device memory; activations stay fp32).
  // Ignored where the device cannot read fp16 weights. Parity: docs/detector.md.
  bool fp16_weights = false;
};

class Detector {
 public:
  // Infers the architecture from the checkpoint (validating every key) and uploads the weights.
  Detector(rt::Device& device, const io::Checkpoint& ckpt, DetectorOptions options = {});
  ~Detector();
  Detector(const Detector&) = delete;
  Detector& operator=(const Detector&) = delete;

  const Architecture& architecture() const { return arch_; }

  // image: [height, width, 4] NHWC (RGB normalised with the ImageNet mean and std, channel 3
  // zero), as preprocess() makes it.
  RawOutputs run(std::span<const float> image, uint32_t height, uint32_t width);

  // The stream of the last run (dispatch names, counts and, when profiling, timings); null
  // before the first run.
  const rt::Stream* stream() const;
  // Device bytes of the weights and of the current recording's activations.
  size_t weight_bytes() const { return weight_bytes_; }
  size_t activation_bytes() const;

 private:
  struct Recording;
  // Records the network for this input size twice: once to learn its activations' lifetimes,
  // then with them placed in one arena (activation_pool.h).
  void record(uint32_t height, uint32_t width);
  std::unique_ptr<Recording> record_pass(uint32_t height, uint32_t width, const ActivationPlan* plan);

  rt::Device& device_;
  DetectorOptions options_;
  Architecture arch_;
  Weights weights_;
  size_t weight_bytes_ = 0;
  std::unique_ptr<Recording> rec_;
};

}  // namespace odam::detector
