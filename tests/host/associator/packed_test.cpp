// The packed windows (the default) against the released padded ones, frame after frame on one
// pair of associators, as the tracker drives them: tracks start, grow (past the 100-step window),
// merge and are dropped, and every row is re-expressed in each frame's camera. The log assignment
// within 1e-3 and the same matches in every frame; the recording is reused across frames whose
// tracks fit its rows and replaced when they do not, so stale rows of an earlier frame must not
// leak into a later one. The padded path is itself checked against PyTorch by
// AssociatorParity.*.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include "host/associator/problem.h"
#include "host/mapping/decide.h"
#include "tests/host/associator/fixtures.h"
#include "tests/support/vulkan_test.h"

namespace odam::associator {
namespace {

// A track in the world: fixed values per observation; re-expressed per frame by a camera offset.
struct SimTrack {
  std::vector<Observation> world;
};

// The rows of the track as the tracker's reexpress gives them: the last kWindow observations
// with the centre and yaw moved by the frame's camera and the box of the projected estimate.
Track reexpress(const SimTrack& t, float camera_x, float camera_yaw) {
  const size_t first = t.world.size() - std::min<size_t>(t.world.size(), kWindow);
  Track rows;
  for (size_t r = first; r < t.world.size(); ++r) {
    Observation o = t.world[r];
    o[9] -= camera_x;
    for (int i = 2; i < 6; ++i) o[size_t(i)] += 0.1f * camera_x;
    o[12] = std::sin(o[12] - camera_yaw);
    o[13] = std::cos(o[13] - camera_yaw);
    rows.push_back(o);
  }
  return rows;
}

void run_sequence(const std::string& config, rt::Tier tier, int frames, size_t max_tracks) {
  const auto dir = test::associator_fixture(config);
  ASSERT_FALSE(dir.empty()) << "ODAM_ASSOCIATOR_FIXTURES is not set (ctest sets it)";
  rt::Device& dev = test::test_device(tier);
  const uint64_t messages = dev.validation_messages();
  const AssociatorConfig cfg = read_config(dir / "config.yaml");
  const io::Checkpoint ckpt = io::read_checkpoint(dir / "associator.pth");
  Associator padded(dev, ckpt, cfg, {false, rt::ShapeMode::Push, false});
  Associator packed(dev, ckpt, cfg, {false, rt::ShapeMode::Push, true});

  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(0, 1);
  auto observation = [&](uint32_t frame) {
    Observation o;
    for (auto& v : o) v = u(rng);
    o[0] = float(frame);
    o[1] = float(rng() % 8);
    std::fill(o.begin() + 15, o.end(), kPad);
    return o;
  };
  std::vector<SimTrack> tracks(3);
  for (auto& t : tracks)
    for (uint32_t f = 0; f < 120; ++f) t.world.push_back(observation(f));  // one past the window
  for (uint32_t f = 0; f < 4; ++f) tracks.push_back({{observation(f)}});
  int reused = 0, recorded = 0;
  double worst = 0;
  uint32_t n = 5;
  for (int frame = 0; frame < frames; ++frame) {
    const uint32_t id = 120 + uint32_t(frame);
    // This frame's changes to the store before associating: some tracks grow (as after the
    // previous frame's attaches), some start; every few frames two merge or one is dropped. Odd
    // frames are quiet: the same tracks and detections as before, a few observations more, so
    // the recording is kept.
    const bool quiet = frame % 2 == 1;
    for (auto& t : tracks)
      if (rng() % (quiet ? 8 : 3) == 0) t.world.push_back(observation(id - 1));
    if (!quiet) n = 1 + rng() % 12;
    if (!quiet && tracks.size() < max_tracks)
      for (uint32_t k = 1 + rng() % 3; k > 0; --k) tracks.push_back({{observation(id - 1)}});
    if (!quiet && frame % 4 == 2 && tracks.size() > 4) {  // merge: the later track's observations join the earlier
      const size_t a = rng() % (tracks.size() / 2), b = tracks.size() / 2 + rng() % (tracks.size() / 2);
      tracks[a].world.insert(tracks[a].world.end(), tracks[b].world.begin(), tracks[b].world.end());
      std::stable_sort(tracks[a].world.begin(), tracks[a].world.end(),
                       [](const Observation& x, const Observation& y) { return x[0] < y[0]; });
      tracks.erase(tracks.begin() + long(b));
    }
    if (!quiet && frame % 4 == 0 && tracks.size() > 4) tracks.erase(tracks.begin() + long(rng() % tracks.size()));
    // Quiet frames from the middle on shorten a few tracks instead: the recording's rows then
    // hold more than this frame needs, with the last frame's values past them.
    if (quiet && frame >= frames / 2)
      for (auto& t : tracks)
        if (t.world.size() > 1 && t.world.size() < kWindow && rng() % 2 == 0) t.world.pop_back();

    const float cam_x = 0.3f * float(frame), cam_yaw = 0.2f * float(frame);
    std::vector<Track> rows;
    for (const auto& t : tracks) rows.push_back(reexpress(t, cam_x, cam_yaw));
    std::vector<Observation> dets;
    for (uint32_t d = 0; d < n; ++d) dets.push_back(observation(id));

    const LogAssignment want = padded.run(rows, dets);
    const LogAssignment got = packed.run(rows, dets);
    (packed.host_times().recorded ? recorded : reused) += 1;
    ASSERT_EQ(got.m, want.m);
    ASSERT_EQ(got.n, want.n);
    double err = 0;
    for (size_t i = 0; i < want.values.size(); ++i) {
      ASSERT_EQ(std::isfinite(want.values[i]), std::isfinite(got.values[i])) << "frame " << frame << " entry " << i;
      if (std::isfinite(want.values[i])) err = std::max(err, double(std::abs(got.values[i] - want.values[i])));
    }
    EXPECT_LE(err, test::kAssociatorTolerance) << config << " frame " << frame;
    EXPECT_EQ(mapping::decide_matches(got, cfg.match_threshold), mapping::decide_matches(want, cfg.match_threshold))
        << config << " frame " << frame;
    worst = std::max(worst, err);
  }
  std::printf(
      "    %s: %d frames, %zu tracks at the end, packed against padded max abs difference %.2e; the packed "
      "recording reused in %d frames, replaced in %d\n",
      config.c_str(), frames, tracks.size(), worst, reused, recorded);
  EXPECT_GT(reused, 0) << "no frame reused the recording: the stale-row case went untested";
  EXPECT_GT(recorded, 1);
  EXPECT_EQ(dev.validation_messages(), messages) << "Vulkan validation reported problems";
}

TEST(AssociatorPacked, SequenceMatchesPaddedSmallCpuTier) { run_sequence("small", rt::Tier::CpuDriver, 16, 40); }
TEST(AssociatorPacked, SequenceMatchesPaddedSmallPortableTier) { run_sequence("small", rt::Tier::Portable, 8, 20); }
TEST(AssociatorPacked, SequenceMatchesPaddedReleasedSizes) { run_sequence("default", rt::Tier::CpuDriver, 10, 30); }
TEST(AssociatorPacked, SequenceMatchesPaddedBundledWeights) { run_sequence("bundled", rt::Tier::CpuDriver, 6, 20); }

TEST(AssociatorPacked, PackWindowsFoldsThePaddingIntoOneRow) {
  auto obs = [](float frame) {
    Observation o;
    o.fill(0.25f);
    o[0] = frame;
    return o;
  };
  Track longer, shorter, full;
  for (int f = 0; f < 130; ++f) longer.push_back(obs(float(f)));
  for (int f = 0; f < 3; ++f) shorter.push_back(obs(float(f)));
  for (int f = 0; f < int(kWindow); ++f) full.push_back(obs(float(f)));
  const std::vector<Track> tracks{longer, shorter, full};
  const PackedWindows p = pack_windows(tracks);
  ASSERT_EQ(p.row_count(), kWindow + 4 + kWindow);
  ASSERT_EQ(p.rows.size(), size_t(p.row_count()) * kObsDim);
  EXPECT_EQ(p.segments, (std::vector<float>{0, 100, 100, 4, 104, 100}));
  for (uint32_t r = 0; r < kWindow; ++r) EXPECT_EQ(p.rows[r * kObsDim], float(30 + r)) << "row " << r;
  for (uint32_t r = 0; r < 3; ++r) EXPECT_EQ(p.rows[(kWindow + r) * kObsDim], float(r));
  for (uint32_t i = 0; i < kObsDim; ++i) EXPECT_EQ(p.rows[(kWindow + 3) * kObsDim + i], kPad);
  EXPECT_EQ(p.weights[kWindow + 3], float(kWindow - 3));
  EXPECT_EQ(std::count(p.weights.begin(), p.weights.end(), 1.0f), long(kWindow + 3 + kWindow));
}

}  // namespace
}  // namespace odam::associator
