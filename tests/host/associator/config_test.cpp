// The associator config reader: ODAM-style YAML (nested, comments, flow and block lists) and
// JSON, the released defaults, and one-line errors.
#include <gtest/gtest.h>

#include "host/associator/config.h"
#include "host/core/error.h"

namespace odam::associator {
namespace {

TEST(AssociatorConfig, ReadsNestedYaml) {
  const AssociatorConfig c = parse_config(
      "# training config\n"
      "seed: 1\n"
      "model:\n"
      "  associator:\n"
      "    descriptor_dim: 64   # four heads of 16\n"
      "    keypoint_encoder: [32, 64]\n"
      "    GNN_layers: ['self', \"cross\", cross]\n"
      "    self_GNN_layers:\n"
      "      - self\n"
      "\n"
      "      - 'self'\n"
      "    sinkhorn_iterations: 20\n"
      "    match_threshold: 0.2\n"
      "optimizer:\n"
      "  lr: 1e-4\n",
      "test.yaml");
  EXPECT_EQ(c.descriptor_dim, 64u);
  EXPECT_EQ(c.keypoint_encoder, (std::vector<uint32_t>{32, 64}));
  EXPECT_EQ(c.gnn_layers, (std::vector<std::string>{"self", "cross", "cross"}));
  EXPECT_EQ(c.self_gnn_layers, (std::vector<std::string>{"self", "self"}));
  EXPECT_EQ(c.sinkhorn_iterations, 20u);
  EXPECT_FLOAT_EQ(c.match_threshold, 0.2f);
}

TEST(AssociatorConfig, MissingKeysKeepTheReleasedDefaults) {
  const AssociatorConfig c = parse_config("sinkhorn_iterations: 7\n", "t.yaml"), released;
  EXPECT_EQ(c.sinkhorn_iterations, 7u);
  EXPECT_EQ(c.descriptor_dim, 256u);
  EXPECT_EQ(c.keypoint_encoder, std::vector<uint32_t>{256});
  EXPECT_EQ(c.gnn_layers.size(), 8u);
  EXPECT_EQ(c.gnn_layers[0], "self");
  EXPECT_EQ(c.gnn_layers[7], "cross");
  EXPECT_EQ(c.self_gnn_layers, released.self_gnn_layers);
  EXPECT_FLOAT_EQ(c.match_threshold, 0.1f);
}

TEST(AssociatorConfig, ReadsJson) {
  const AssociatorConfig c =
      parse_config(R"({"net": {"descriptor_dim": 32, "GNN_layers": ["cross"], "match_threshold": 0.3}})", "c.json");
  EXPECT_EQ(c.descriptor_dim, 32u);
  EXPECT_EQ(c.gnn_layers, std::vector<std::string>{"cross"});
  EXPECT_FLOAT_EQ(c.match_threshold, 0.3f);
}

TEST(AssociatorConfig, RejectsBadValues) {
  for (const char* text : {"descriptor_dim: 250\n", "descriptor_dim: -4\n", "descriptor_dim: [256]\n",
                           "keypoint_encoder: 256\n", "GNN_layers: [self, mixed]\n", "self_GNN_layers: [cross]\n",
                           "sinkhorn_iterations: ten\n", "GNN_layers: [self,\n", "GNN_layers:\n", "{\"a\": }"}) {
    try {
      parse_config(text, "bad.yaml");
      ADD_FAILURE() << "accepted: " << text;
    } catch (const Error& e) {
      const std::string what = e.what();
      EXPECT_EQ(what.find('\n'), std::string::npos) << what;
      EXPECT_NE(what.find("bad.yaml"), std::string::npos) << what;
    }
  }
}

}  // namespace
}  // namespace odam::associator
