#include "host/nn/weight_upload.h"

#include "runtime/ops/conv2d.h"
#include "runtime/ops/winograd.h"

namespace odam::nn {

std::vector<float> WeightUploader::values(const std::string& key) const { return ckpt_.tensor(key).as_float(); }

rt::Tensor WeightUploader::tensor(std::span<const float> values, std::vector<int64_t> shape, const std::string& name,
                                  rt::DType type) const {
  rt::Tensor t(device_, std::move(shape), type, name);
  t.upload(values);
  return t;
}

rt::Tensor WeightUploader::matrix(std::span<const float> nk, uint32_t n, uint32_t k, const std::string& name) const {
  if (layout_ != rt::ops::BLayout::Packed4) return tensor(nk, {n, k}, name, weight_type_);
  return tensor(rt::ops::pack_b4(nk, n, k), {(n + 3) / 4, k, 4}, name, weight_type_);
}

Linear WeightUploader::linear(std::span<const float> nk, std::span<const float> bias, uint32_t n, uint32_t k,
                              const std::string& name) const {
  Linear l;
  l.out = n, l.in = k;
  l.weight = matrix(nk, n, k, name + ".weight");
  if (!bias.empty()) l.bias = tensor(bias, {n}, name + ".bias");
  return l;
}

Linear WeightUploader::linear(const std::string& key) const {
  const auto& w = ckpt_.tensor(key + ".weight");
  return linear(w.as_float(), values(key + ".bias"), uint32_t(w.shape()[0]), uint32_t(w.shape()[1]), key);
}

Norm WeightUploader::norm(const std::string& key) const {
  const auto g = values(key + ".weight"), b = values(key + ".bias");
  return {tensor(g, {int64_t(g.size())}, key + ".weight"), tensor(b, {int64_t(b.size())}, key + ".bias")};
}

Conv WeightUploader::conv(const std::string& conv, const std::string& bn, uint32_t stride, uint32_t pad,
                          uint32_t pad_in, uint32_t dilation) const {
  const auto& w = ckpt_.tensor(conv + ".weight");
  const uint32_t out = uint32_t(w.shape()[0]), in = uint32_t(w.shape()[1]), k = uint32_t(w.shape()[2]);
  std::vector<float> gamma, beta, mean, var, bias;
  rt::ops::BatchNorm norm;
  if (!bn.empty()) {
    gamma = values(bn + ".weight"), beta = values(bn + ".bias");
    mean = values(bn + ".running_mean"), var = values(bn + ".running_var");
    norm = {gamma, beta, mean, var, 1e-5f};
  } else {
    bias = values(conv + ".bias");
  }
  const rt::ops::FoldedConv f =
      rt::ops::fold_batchnorm(w.as_float(), out, in, k, k, bn.empty() ? nullptr : &norm, bias, pad_in);
  Conv c;
  c.in = f.in_channels, c.out = out, c.kernel = k, c.stride = stride, c.pad = pad, c.dilation = dilation;
  // Stride-1 3x3 convolutions go through Winograd where resolve_conv_algorithm picks it (the
  // cpu tier; $ODAM_CONV forces either way); only the weights that path reads are uploaded.
  const rt::ops::ConvAlgorithm algo =
      rt::ops::resolve_conv_algorithm(device_, rt::ops::conv_algorithm_from_env(), k, k, stride, weight_type_);
  c.winograd = rt::ops::winograd_tile(algo);
  if (c.winograd) {
    const auto u = rt::ops::winograd_weights(f.weight, out, f.in_channels, c.winograd, layout_);
    c.weight = tensor(u, {int64_t(u.size())}, conv + ".weight.winograd");
  } else {
    c.weight = matrix(f.weight, out, k * k * f.in_channels, conv + ".weight");
  }
  c.bias = tensor(f.bias, {out}, conv + ".bias");
  return c;
}

}  // namespace odam::nn
