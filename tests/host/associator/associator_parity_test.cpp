// The associator on the device against PyTorch on every fixture problem: the finite entries of
// the log assignment within 1e-3 and the same matches. PyTorch pads the detections to 30
// columns of -1 as the released _collater does (tools/python/check_odam_associator.py checks
// that against the released formulas). The released sizes (default) run all problems in the
// cpu tier and the smaller ones in the portable tier; the small configuration (its sizes and
// layer lists from config.yaml) runs in both tiers and with specialised shapes; the bundled
// weights (assets/associator.pth) run 1, 7, 30 and 31 detections in the cpu tier. Every check
// runs the released padded windows (the reference of tests/host/associator/packed_test.cpp) and
// the packed ones (the default), each against PyTorch.
#include <gtest/gtest.h>

#include <cstdio>
#include <set>

#include "host/associator/problem.h"
#include "host/core/error.h"
#include "host/mapping/decide.h"
#include "tests/host/associator/fixtures.h"
#include "tests/support/vulkan_test.h"

namespace odam::associator {
namespace {

std::vector<std::string> problems(const std::filesystem::path& dir, const std::set<std::string>& skip = {}) {
  std::vector<std::string> names;
  for (const auto& n : test::read_fixture_json(dir / "problems.json"))
    if (!skip.count(n.get<std::string>())) names.push_back(n.get<std::string>());
  return names;
}

void check(const std::string& config, rt::Tier tier, const std::set<std::string>& skip = {},
           AssociatorOptions options = {}) {
  const auto dir = test::associator_fixture(config);
  ASSERT_FALSE(dir.empty()) << "ODAM_ASSOCIATOR_FIXTURES is not set (ctest sets it)";
  rt::Device& dev = test::test_device(tier);
  const uint64_t messages = dev.validation_messages();
  const AssociatorConfig cfg = read_config(dir / "config.yaml");
  const io::Checkpoint ckpt = io::read_checkpoint(dir / "associator.pth");
  for (const bool packed : {false, true}) {
    options.packed = packed;
    Associator net(dev, ckpt, cfg, options);
    for (const auto& name : problems(dir, skip)) {
      const Problem p = read_problem((dir / (name + ".in.json")).string());
      const nlohmann::json want = test::read_fixture_json(dir / (name + ".out.json"));
      const LogAssignment z = net.run(p.tracks, p.detections);
      const double err = test::log_assignment_error(z, want);
      EXPECT_LE(err, test::kAssociatorTolerance) << config << "/" << name;
      const std::vector<int> matches = mapping::decide_matches(z, cfg.match_threshold);
      EXPECT_EQ(matches, want.at("matches").get<std::vector<int>>()) << config << "/" << name;
      size_t matched = 0;
      for (int t : matches) matched += t >= 0;
      std::printf("    %s/%-7s %ux%u  %s windows: max abs error %.2e, %zu matched, %zu dispatches\n", config.c_str(),
                  name.c_str(), z.m, z.n, packed ? "packed" : "padded", err, matched, net.stream()->dispatch_count());
    }
  }
  EXPECT_EQ(dev.validation_messages(), messages) << "Vulkan validation reported problems";
}

TEST(AssociatorParity, DefaultCpuTier) { check("default", rt::Tier::CpuDriver); }
TEST(AssociatorParity, DefaultPortableTier) { check("default", rt::Tier::Portable, {"t60x30", "t300x10"}); }
TEST(AssociatorParity, SmallCpuTier) { check("small", rt::Tier::CpuDriver); }
TEST(AssociatorParity, SmallPortableTier) { check("small", rt::Tier::Portable); }
TEST(AssociatorParity, SmallSpecializedShapes) {
  check("small", rt::Tier::CpuDriver, {}, {false, rt::ShapeMode::Specialize});
}
TEST(AssociatorParity, BundledCpuTier) { check("bundled", rt::Tier::CpuDriver); }

TEST(AssociatorParity, DefaultConfigIsTheReleasedOne) {
  const auto dir = test::associator_fixture("default");
  ASSERT_FALSE(dir.empty()) << "ODAM_ASSOCIATOR_FIXTURES is not set (ctest sets it)";
  const AssociatorConfig from_file = read_config(dir / "config.yaml"), released;
  EXPECT_EQ(from_file.descriptor_dim, released.descriptor_dim);
  EXPECT_EQ(from_file.keypoint_encoder, released.keypoint_encoder);
  EXPECT_EQ(from_file.gnn_layers, released.gnn_layers);
  EXPECT_EQ(from_file.self_gnn_layers, released.self_gnn_layers);
  EXPECT_EQ(from_file.sinkhorn_iterations, released.sinkhorn_iterations);
  EXPECT_EQ(from_file.match_threshold, released.match_threshold);
  const io::Checkpoint ckpt = io::read_checkpoint(dir / "associator.pth");
  EXPECT_EQ(ckpt.size(), 127u) << "tensors of a released-size associator";
  // Without a config file: the released defaults, and the same answer.
  Associator net(test::test_device(rt::Tier::CpuDriver), ckpt);
  const Problem p = read_problem((dir / "n_gt_m.in.json").string());
  const nlohmann::json want = test::read_fixture_json(dir / "n_gt_m.out.json");
  const LogAssignment z = net.run(p.tracks, p.detections);
  EXPECT_LE(test::log_assignment_error(z, want), test::kAssociatorTolerance);
  // The same recording serves the next problem of the same size, with the same result.
  const rt::Stream* stream = net.stream();
  EXPECT_EQ(net.run(p.tracks, p.detections).values, z.values);
  EXPECT_EQ(net.stream(), stream);
}

TEST(Associator, RejectsACheckpointThatDoesNotFitTheConfig) {
  const auto dir = test::associator_fixture("default");
  ASSERT_FALSE(dir.empty()) << "ODAM_ASSOCIATOR_FIXTURES is not set (ctest sets it)";
  const io::Checkpoint ckpt = io::read_checkpoint(dir / "associator.pth");
  rt::Device& dev = test::test_device(rt::Tier::CpuDriver);
  AssociatorConfig fewer;
  fewer.gnn_layers = {"self", "cross"};
  try {
    Associator net(dev, ckpt, fewer);
    ADD_FAILURE() << "a checkpoint with 8 GNN layers loaded with a 2-layer config";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("8 gnn.layers.N layers, the config lists 2"), std::string::npos) << e.what();
  }
  AssociatorConfig narrower;
  narrower.descriptor_dim = 128;
  EXPECT_THROW((Associator{dev, ckpt, narrower}), Error);
  AssociatorConfig deeper;
  deeper.keypoint_encoder = {256, 256};
  EXPECT_THROW((Associator{dev, ckpt, deeper}), Error);
}

TEST(Associator, RejectsEmptyProblems) {
  const auto dir = test::associator_fixture("small");
  ASSERT_FALSE(dir.empty()) << "ODAM_ASSOCIATOR_FIXTURES is not set (ctest sets it)";
  Associator net(test::test_device(rt::Tier::CpuDriver), io::read_checkpoint(dir / "associator.pth"),
                 read_config(dir / "config.yaml"));
  Observation o;
  o.fill(0.5f);
  const std::vector<Track> one{{o}}, with_empty{{o}, {}};
  const std::vector<Observation> dets{o};
  EXPECT_THROW(net.run({}, dets), Error);
  EXPECT_THROW(net.run(one, {}), Error);
  EXPECT_THROW(net.run(with_empty, dets), Error);
}

TEST(AssociatorCollate, KeepsTheFirst30AndPadsWithMinusOne) {
  auto obs = [](float frame, float value) {
    Observation o;
    o.fill(value);
    o[0] = frame;
    return o;
  };
  const std::vector<Observation> seven{obs(7, 0.5f), obs(7, 0.25f), obs(7, 0.5f), obs(7, 0.25f),
                                       obs(7, 0.5f), obs(7, 0.25f), obs(7, 0.75f)};
  const std::vector<float> c = collate_detections(seven);
  ASSERT_EQ(c.size(), 30u * 79u);
  for (uint32_t r = 0; r < 7; ++r)
    for (uint32_t i = 0; i < 79; ++i) ASSERT_EQ(c[r * 79 + i], seven[r][i]) << "row " << r << " value " << i;
  for (uint32_t i = 7 * 79; i < 30 * 79; ++i) ASSERT_EQ(c[i], -1.0f) << "value " << i;
  std::vector<Observation> many;
  for (int d = 0; d < 31; ++d) many.push_back(obs(float(d), 0.1f));
  const std::vector<float> cut = collate_detections(many);
  ASSERT_EQ(cut.size(), 30u * 79u);
  for (uint32_t r = 0; r < 30; ++r) EXPECT_EQ(cut[r * 79], float(r)) << "row " << r;
}

TEST(AssociatorWindow, KeepsTheLast100AndPadsWithMinusOne) {
  auto obs = [](float frame) {
    Observation o;
    o.fill(0.25f);
    o[0] = frame;
    return o;
  };
  Track longer, shorter;
  for (int f = 0; f < 130; ++f) longer.push_back(obs(float(f)));
  for (int f = 0; f < 3; ++f) shorter.push_back(obs(float(f)));
  const std::vector<Track> tracks{longer, shorter};
  const std::vector<float> w = window_tracks(tracks);
  ASSERT_EQ(w.size(), 2u * kWindow * kObsDim);
  for (uint32_t r = 0; r < kWindow; ++r) EXPECT_EQ(w[r * kObsDim], float(30 + r)) << "row " << r;
  const float* s = &w[kWindow * kObsDim];
  for (uint32_t r = 0; r < 3; ++r) EXPECT_EQ(s[r * kObsDim], float(r));
  for (uint32_t i = 3 * kObsDim; i < kWindow * kObsDim; ++i) ASSERT_EQ(s[i], kPad) << "value " << i;
}

}  // namespace
}  // namespace odam::associator
