#include "host/detector/detector.h"

#include "host/core/error.h"
#include "host/detector/activation_pool.h"
#include "host/detector/recorder.h"
#include "runtime/ops/op_support.h"
#include "runtime/ops/posenc.h"

namespace odam::detector {

// Everything one input size needs; the stream is declared last, so it is destroyed first.
struct Detector::Recording {
  Recording(rt::Device& device, const ActivationPlan* plan)
      : pool(device, plan ? std::optional<ActivationPlan>(*plan) : std::nullopt) {}
  uint32_t height = 0, width = 0;
  ActivationPool pool;
  rt::Tensor image;
  HeadOutputs outputs{};
  std::unique_ptr<rt::Stream> stream;
};

Detector::Detector(rt::Device& device, const io::Checkpoint& ckpt, DetectorOptions options)
    : device_(device), options_(options), arch_(infer_architecture(ckpt)) {
  const size_t before = device.memory().bytes_in_use();
  weights_ = load_weights(device, ckpt, arch_, rt::ops::weight_type(device, options_.fp16_weights));
  weight_bytes_ = device.memory().bytes_in_use() - before;
}

Detector::~Detector() = default;

const rt::Stream* Detector::stream() const { return rec_ ? rec_->stream.get() : nullptr; }

size_t Detector::activation_bytes() const { return rec_ ? rec_->pool.bytes() + rec_->image.bytes() : 0; }

void Detector::record(uint32_t height, uint32_t width) {
  rec_.reset();
  // The first pass's tensors are freed before the second's arena is made.
  const std::vector<ActivationLifetime> lifetimes = record_pass(height, width, nullptr)->pool.lifetimes();
  const ActivationPlan plan = plan_activations(lifetimes, device_.memory().alignment());
  rec_ = record_pass(height, width, &plan);
}

std::unique_ptr<Detector::Recording> Detector::record_pass(uint32_t height, uint32_t width,
                                                           const ActivationPlan* plan) {
  auto rec = std::make_unique<Recording>(device_, plan);
  rec->height = height, rec->width = width;
  rec->image = rt::Tensor(device_, {1, height, width, 4}, rt::DType::F32, "image");
  rec->stream = std::make_unique<rt::Stream>(device_, rt::StreamOptions{options_.profile, options_.shapes});
  Recorder r{*rec->stream, rec->pool, weights_.layout, arch_};

  const FeatureMap features = r.backbone(weights_.backbone, {&rec->image, height, width, 4});
  const uint32_t tokens = features.height * features.width, d = arch_.d_model;
  // input_proj's NHWC output is the token sequence src [tokens, d] as it lies in memory.
  rt::Tensor& src = *r.conv(weights_.input_proj, features, false, "input_proj").tensor;
  rec->pool.release(*features.tensor);
  rt::Tensor& pos = rec->pool.acquire({tokens, d}, "pos");
  rt::ops::sine_position_2d(*rec->stream, pos, {features.height, features.width, 0, 0, d / 2}, "pos.sine2d");
  r.encoder(weights_.encoder, src, pos, tokens);
  const rt::Tensor& hs = r.decoder(weights_.decoder, src, pos, tokens);
  rec->outputs = r.heads(weights_.heads, hs);
  return rec;
}

RawOutputs Detector::run(std::span<const float> image, uint32_t height, uint32_t width) {
  if (image.size() != size_t(height) * width * 4)
    throw Error("detector: image of " + std::to_string(image.size()) + " values, expected " + std::to_string(height) +
                "x" + std::to_string(width) + "x4");
  if (!rec_ || rec_->height != height || rec_->width != width) record(height, width);
  rec_->image.upload(image);
  rec_->stream->run();

  const uint32_t q = arch_.queries;
  RawOutputs raw;
  raw.logits = {q, arch_.classes + 1, rec_->outputs.logits->download()};
  raw.boxes = {q, 4, rec_->outputs.boxes->download()};
  // The last layers of offset, angle, size and depth share one output, in that column order.
  const std::vector<float> rest = rec_->outputs.rest->download();
  const uint32_t stride = weights_.heads.rest_width;
  const auto widths = mlp_head_widths(arch_);
  Matrix* parts[] = {&raw.offset, &raw.angle, &raw.size, &raw.depth};  // kMlpHeads[1..4]
  uint32_t col = 0;
  for (size_t h = 0; h < 4; ++h) {
    Matrix& m = *parts[h];
    m.rows = q, m.cols = widths[h + 1];
    for (uint32_t i = 0; i < q; ++i)
      for (uint32_t c = 0; c < m.cols; ++c) m.values.push_back(rest[size_t(i) * stride + col + c]);
    col += m.cols;
  }
  return raw;
}

}  // namespace odam::detector
