#pragma once
// The associator's settings, from an ODAM-style training config: YAML (a subset: mappings by
// indentation, scalars, flow lists [a, 'b'] and block lists "- a") or JSON. The six keys are
// looked up at any depth, so they may sit at the top level or under a section; every other key
// is ignored. Missing keys keep the released defaults.
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace odam::associator {

// Each Sinkhorn iteration is a pass over every frame's score matrix on the device: the released
// 100 converge, and 10^6 ran for minutes per frame.
inline constexpr uint32_t kMaxSinkhornIterations = 1000;

struct AssociatorConfig {
  uint32_t descriptor_dim = 256;
  std::vector<uint32_t> keypoint_encoder{256};  // hidden widths of the observation encoder
  std::vector<std::string> gnn_layers{"self", "cross", "self", "cross", "self", "cross", "self", "cross"};
  std::vector<std::string> self_gnn_layers{"self", "self"};  // the fuser
  uint32_t sinkhorn_iterations = 100;
  float match_threshold = 0.1f;
};

// `origin` names the text in error messages (Error, one line).
AssociatorConfig parse_config(std::string_view text, const std::string& origin);
AssociatorConfig read_config(const std::filesystem::path& path);

}  // namespace odam::associator
