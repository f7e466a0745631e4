#pragma once
// The six per-query outputs of the last decoder layer before post-processing, as `odam detect
// --raw` writes them and the PyTorch reference dumps them.
#include <array>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json_fwd.hpp>

namespace odam::detector {

struct Matrix {
  uint32_t rows = 0, cols = 0;
  std::vector<float> values;  // row-major
  float at(uint32_t r, uint32_t c) const { return values[size_t(r) * cols + c]; }
};

struct RawOutputs {
  Matrix logits;  // [Q, classes + 1], before softmax
  Matrix boxes;   // [Q, 4]: cx, cy, w, h normalised to the image, after sigmoid
  Matrix angle;   // [Q, bins]: yaw-bin logits
  Matrix offset;  // [Q, 2]: projected 3D center minus 2D box center, normalised by W, H
  Matrix size;    // [Q, 3]: metres
  Matrix depth;   // [Q, 1]: camera-frame depth of the 3D center, metres

  // The JSON keys with their matrices, in the order written.
  std::array<std::pair<const char*, const Matrix*>, 6> named() const;
  std::array<std::pair<const char*, Matrix*>, 6> named();
};

// The double nearest the shortest decimal that reads back as v, so that JSON prints "0.1" for
// 0.1f rather than 0.10000000149011612.
double json_number(float v);

// {"pred_logits": [[...], ...], "pred_boxes": ..., ...} as nested lists.
nlohmann::json raw_to_json(const RawOutputs& raw);
// The six keys of a JSON object (other keys are ignored); throws Error naming `file` and
// the key on a missing key or a ragged or non-numeric list.
RawOutputs raw_from_json(const nlohmann::json& j, const std::string& file);

}  // namespace odam::detector
