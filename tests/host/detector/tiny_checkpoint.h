#pragma once
// A miniature detector state dict (BasicBlock ResNet with one block per layer, 1+1 transformer
// layers, d 16 unless told) written as .safetensors, for the architecture tests to break one key at a time.
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace odam::test {

struct TinyCheckpoint {
  // Keys in state-dict order with their shapes.
  std::vector<std::pair<std::string, std::vector<int64_t>>> tensors;

  explicit TinyCheckpoint(int64_t d = 16) : d_model(d) {
    const std::string body = "backbone.0.body.";
    auto conv_bn = [&](const std::string& conv, const std::string& bn, int64_t out, int64_t in, int64_t k) {
      add(conv + ".weight", {out, in, k, k});
      for (const char* p : {".weight", ".bias", ".running_mean", ".running_var"}) add(bn + p, {out});
    };
    conv_bn(body + "conv1", body + "bn1", 8, 3, 7);
    int64_t in = 8;
    for (int l = 0; l < 4; ++l) {
      const int64_t w = int64_t(8) << l;
      const std::string p = body + "layer" + std::to_string(l + 1) + ".0.";
      conv_bn(p + "conv1", p + "bn1", w, in, 3);
      conv_bn(p + "conv2", p + "bn2", w, w, 3);
      if (l > 0) conv_bn(p + "downsample.0", p + "downsample.1", w, in, 1);
      in = w;
    }
    add("input_proj.weight", {d_model, in, 1, 1});
    add("input_proj.bias", {d_model});
    auto attention = [&](const std::string& p) {
      add(p + ".in_proj_weight", {3 * d_model, d_model});
      add(p + ".in_proj_bias", {3 * d_model});
      linear(p + ".out_proj", d_model, d_model);
    };
    const std::string enc = "transformer.encoder.layers.0.", dec = "transformer.decoder.layers.0.";
    attention(enc + "self_attn");
    linear(enc + "linear1", 32, d_model);
    linear(enc + "linear2", d_model, 32);
    for (const char* n : {"norm1", "norm2"}) linear(enc + n, d_model, 0);
    attention(dec + "self_attn");
    attention(dec + "multihead_attn");
    linear(dec + "linear1", 32, d_model);
    linear(dec + "linear2", d_model, 32);
    for (const char* n : {"norm1", "norm2", "norm3"}) linear(dec + n, d_model, 0);
    linear("transformer.decoder.norm", d_model, 0);
    linear("class_embed", 3, d_model);
    const std::pair<const char*, int64_t> heads[] = {
        {"bbox_embed", 4}, {"offset_embed", 2}, {"angle_embed", 30}, {"size_embed", 3}, {"depth_embed", 1}};
    for (const auto& [name, out] : heads) {
      const std::string p = std::string(name) + ".layers.";
      linear(p + "0", d_model, d_model);
      linear(p + "1", d_model, d_model);
      linear(p + "2", out, d_model);
    }
    add("query_embed.weight", {5, d_model});
  }

  void add(const std::string& key, std::vector<int64_t> shape) { tensors.emplace_back(key, std::move(shape)); }
  // in == 0: a LayerNorm's (or any) weight and bias of `out` values.
  void linear(const std::string& key, int64_t out, int64_t in) {
    add(key + ".weight", in ? std::vector<int64_t>{out, in} : std::vector<int64_t>{out});
    add(key + ".bias", {out});
  }
  void remove(const std::string& key) {
    std::erase_if(tensors, [&](const auto& t) { return t.first == key; });
  }
  std::vector<int64_t>& shape(const std::string& key) {
    for (auto& t : tensors)
      if (t.first == key) return t.second;
    throw std::runtime_error("no key " + key);
  }

  // Writes the tensors (small deterministic values) as name.safetensors in a fresh temp dir.
  std::filesystem::path write(const std::string& name) const {
    const auto dir = std::filesystem::temp_directory_path() / ("odam_detector_test_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    nlohmann::json header = nlohmann::json::object();
    std::vector<float> data;
    for (const auto& [key, shape] : tensors) {
      int64_t n = 1;
      for (int64_t d : shape) n *= d;
      const size_t begin = data.size() * 4;
      for (int64_t i = 0; i < n; ++i) data.push_back(0.01f * float((i * 7 + int64_t(key.size())) % 13) + 0.5f);
      header[key] = {{"dtype", "F32"}, {"shape", shape}, {"data_offsets", {begin, data.size() * 4}}};
    }
    const std::string h = header.dump();
    const auto path = dir / (name + ".safetensors");
    std::ofstream out(path, std::ios::binary);
    const uint64_t len = h.size();
    out.write(reinterpret_cast<const char*>(&len), 8);
    out.write(h.data(), std::streamsize(h.size()));
    out.write(reinterpret_cast<const char*>(data.data()), std::streamsize(data.size() * 4));
    return path;
  }

  int64_t d_model;
};

}  // namespace odam::test
