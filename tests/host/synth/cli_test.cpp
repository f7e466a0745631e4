// `odam synth` end to end: the sequence layout it writes, the same bytes for the same seed
// whatever the thread count, --mesh with --gt, one-line errors (exit 2) on bad input, and no staging
// folder left by an interrupted synth.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>
#include <string>
#include <thread>

#include <nlohmann/json.hpp>

#include "host/synth/scan_mesh.h"
#include "tests/host/synth/tiny_mesh.h"
#include "tests/support/cli_test.h"

namespace odam {
namespace {

namespace fs = std::filesystem;

// Every file under `root`, by relative path, with its bytes.
std::map<std::string, std::string> tree(const fs::path& root) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(root))
    if (e.is_regular_file()) {
      std::ifstream in(e.path(), std::ios::binary);
      files[fs::relative(e.path(), root).string()] = {std::istreambuf_iterator<char>(in),
                                                      std::istreambuf_iterator<char>()};
    }
  return files;
}

class SynthCli : public test::CliTest {
 protected:
  // Room 0 of seed 3 in the procedural style (in lit/) and in `style` (in <style>/), `frames` frames:
  // the same bytes with 1 and 3 threads, and the same room along the same poses, drawn otherwise.
  // The style's files, by path below its scene folder.
  std::map<std::string, std::string> expect_twin_of_the_procedural_room(const std::string& style, int frames) {
    const std::string common = " --frames " + std::to_string(frames) + " --resolution 96x72 --seed 3 --threads 1";
    const fs::path lit_dir = dir() / "lit", styled_dir = dir() / style, again_dir = dir() / (style + "_again");
    EXPECT_EQ(odam("synth --out " + lit_dir.string() + common), 0) << err;
    EXPECT_EQ(odam("synth --out " + styled_dir.string() + common + " --style " + style), 0) << err;
    EXPECT_EQ(odam("synth --out " + again_dir.string() + common + " --style " + style + " --threads 3"), 0) << err;
    const auto lit = tree(lit_dir / "synth3_0000"), styled = tree(styled_dir / "synth3_0000");
    EXPECT_TRUE(styled == tree(again_dir / "synth3_0000")) << style << ": the same bytes for the same seed";
    const std::string last = std::to_string(frames - 1);
    const std::string same[] = {"gt/objects.json", "pose/0.txt", "pose/" + last + ".txt",
                                "intrinsic/intrinsic_color.txt"};
    for (const std::string& f : same) EXPECT_EQ(lit.at(f), styled.at(f)) << style << ": " << f;
    EXPECT_NE(lit.at("color/" + last + ".jpg"), styled.at("color/" + last + ".jpg")) << style;
    return styled;
  }
};

TEST_F(SynthCli, WritesTheSequenceLayoutAndTheSameBytesForTheSameSeed) {
  const std::string common = " --scenes 2 --frames 4 --resolution 96x72 --seed 3";
  ASSERT_EQ(odam("synth --out " + (dir() / "a").string() + common + " --threads 1"), 0) << err;
  ASSERT_EQ(odam("synth --out " + (dir() / "b").string() + common + " --threads 3"), 0) << err;
  ASSERT_EQ(odam("synth --out " + (dir() / "c").string() + " --scenes 1 --frames 4 --resolution 96x72 --seed 4"), 0)
      << err;
  const auto a = tree(dir() / "a"), b = tree(dir() / "b"), c = tree(dir() / "c");
  for (const char* scene : {"synth3_0000", "synth3_0001"}) {
    const std::string s = scene;
    for (int i = 0; i < 4; ++i)
      for (const std::string& f : {"/color/" + std::to_string(i) + ".jpg", "/pose/" + std::to_string(i) + ".txt",
                                   "/gt/instances/" + std::to_string(i) + ".png"})
        EXPECT_TRUE(a.count(s + f)) << s + f;
    EXPECT_TRUE(a.count(s + "/intrinsic/intrinsic_color.txt"));
    const auto gt = nlohmann::json::parse(a.at(s + "/gt/objects.json"));
    EXPECT_EQ(gt["scene"], s);
    EXPECT_GE(gt["objects"].size(), 4u);
    for (size_t k = 0; k < gt["objects"].size(); ++k) EXPECT_EQ(gt["objects"][k]["instance"], k + 1);
  }
  EXPECT_EQ(a.size(), 2u * (3 * 4 + 2));
  EXPECT_TRUE(a == b) << "the bytes depend on --threads";
  // Scene 0 of seed 4 is another room.
  EXPECT_NE(a.at("synth3_0000/gt/objects.json"), c.at("synth4_0000/gt/objects.json"));
  // ScanNet's colour intrinsics (1170.19 at 1296 wide) scaled to 96 x 72.
  std::istringstream k(a.at("synth3_0000/intrinsic/intrinsic_color.txt"));
  double fx = 0, zero = 0, cx = 0;
  k >> fx >> zero >> cx;
  EXPECT_NEAR(fx, 1170.187988 * 96 / 1296, 1e-6);
  EXPECT_NEAR(cx, 647.75 * 96 / 1296, 1e-6);
}

// A heavy room is another room than the normal one of the same seed, and the same every time.
TEST_F(SynthCli, HeavyOcclusionIsAnotherRoomOfTheSameSeed) {
  const std::string common = " --frames 2 --resolution 96x72 --seed 3 --threads 1";
  ASSERT_EQ(odam("synth --out " + (dir() / "normal").string() + common), 0) << err;
  ASSERT_EQ(odam("synth --out " + (dir() / "heavy").string() + common + " --occlusion heavy"), 0) << err;
  ASSERT_EQ(odam("synth --out " + (dir() / "again").string() + common + " --occlusion heavy"), 0) << err;
  const auto normal = tree(dir() / "normal"), heavy = tree(dir() / "heavy"), again = tree(dir() / "again");
  EXPECT_NE(normal.at("synth3_0000/gt/objects.json"), heavy.at("synth3_0000/gt/objects.json"));
  EXPECT_TRUE(heavy == again);
}

TEST_F(SynthCli, ScanStyleIsTheSameRoomAsAScanRenderedAsMeshRendersOne) {
  const auto scan = expect_twin_of_the_procedural_room("scan", 2);
  // The scan is a PLY a user could have brought: --mesh reads it, with colours and instances.
  const fs::path ply = dir() / "scan" / "synth3_0000" / "mesh.ply";
  const synth::ScanMesh mesh = synth::read_scan(ply);
  EXPECT_TRUE(mesh.has_colour);
  EXPECT_TRUE(mesh.has_instance);
  const auto objects = nlohmann::json::parse(scan.at("gt/objects.json"))["objects"];
  for (const auto& o : objects) {
    const int instance = o["instance"];
    EXPECT_TRUE(std::any_of(mesh.mesh.triangles.begin(), mesh.mesh.triangles.end(),
                            [&](const synth::Triangle& t) { return t.instance == instance; }))
        << "instance " << instance << " has no triangles in the scan";
  }
  ASSERT_EQ(
      odam("synth --out " + (dir() / "rescan").string() + " --mesh " + ply.string() + " --frames 2 --resolution 96x72"),
      0)
      << err;
  EXPECT_TRUE(fs::exists(dir() / "rescan" / "mesh" / "gt" / "instances" / "1.png"));
}

TEST_F(SynthCli, PhotoStyleIsTheSameRoomThroughAnotherCamera) {
  // With blur, frame 2 also depends on frame 1's pose.
  expect_twin_of_the_procedural_room("photo", 3);
}

TEST_F(SynthCli, RendersAMeshAndCopiesItsGroundTruth) {
  const auto ascii = write("scan.ply", synth::test::tiny_ply(false)),
             binary = write("scan_b.ply", synth::test::tiny_ply(true));
  const std::string gt_text =
      R"({"scene": "tiny", "objects": [{"class": "cabinet", "center": [2, 2, 0.3], "size": [0.6, 0.6, 0.6], "yaw": 0}]})";
  const auto gt = write("GT.json", gt_text);
  ASSERT_EQ(odam("synth --out " + (dir() / "a").string() + " --mesh " + ascii.string() + " --gt " + gt.string() +
                 " --frames 3 --resolution 64x48"),
            0)
      << err;
  ASSERT_EQ(
      odam("synth --out " + (dir() / "b").string() + " --mesh " + binary.string() + " --frames 3 --resolution 64x48"),
      0)
      << err;
  const auto a = tree(dir() / "a"), b = tree(dir() / "b");
  EXPECT_EQ(a.at("tiny/gt/objects.json"), gt_text);
  for (const char* f : {"color/2.jpg", "pose/2.txt", "gt/instances/2.png", "intrinsic/intrinsic_color.txt"})
    EXPECT_EQ(a.at(std::string("tiny/") + f), b.at(std::string("scan_b/") + f))
        << f << ": ascii and binary PLY render alike";
}

TEST_F(SynthCli, BadInputIsOneLineAndExitCodeTwo) {
  write("bad.json", "{\"objects\": [}");
  write("bad.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nend_header\n0\n");
  const std::string to = " --out " + (dir() / "out").string();
  const std::pair<std::string, std::string> cases[] = {
      {"synth --frames 3", "--out DIR is required"},
      {"synth" + to + " --frames 0", "--frames expects an integer from 1 to 100000, got 0"},
      {"synth" + to + " --resolution 320by240", "--resolution expects WIDTHxHEIGHT"},
      {"synth" + to + " --seed -3", "--seed expects a non-negative integer, got '-3'"},
      {"synth" + to + " --color gif", "--color expects jpg or png, got 'gif'"},
      {"synth" + to + " --threads many", "--threads expects an integer, got 'many'"},
      {"synth" + to + " --gt " + (dir() / "bad.json").string(), "--gt is only for --mesh"},
      {"synth" + to + " --mesh " + (dir() / "missing.ply").string(), "missing.ply: cannot open file"},
      {"synth" + to + " --mesh " + (dir() / "bad.ply").string(), "bad.ply: the vertex element needs x, y and z"},
      {"synth" + to + " --mesh " + (dir() / "bad.ply").string() + " --gt " + (dir() / "bad.json").string(),
       "bad.json: not valid JSON"},
      {"synth" + to + " --mesh " + (dir() / "bad.ply").string() + " --scenes 2", "--scenes must be 1 with --mesh"},
      {"synth" + to + " --occlusion some", "--occlusion: 'some', expected normal or heavy"},
      {"synth" + to + " --mesh " + (dir() / "bad.ply").string() + " --occlusion heavy",
       "--occlusion is only for generated rooms"},
      {"synth" + to + " --style oil", "--style expects procedural, scan or photo, got 'oil'"},
      {"synth" + to + " --style photo --jpeg-quality 50", "--jpeg-quality is drawn per scene with --style photo"},
      {"synth" + to + " --mesh " + (dir() / "bad.ply").string() + " --style scan",
       "--style is only for generated rooms"},
      {"synth" + to + " --bogus 1", "unknown option --bogus"},
  };
  for (const auto& [args, message] : cases) {
    EXPECT_EQ(odam(args), 2) << args;
    EXPECT_NE(err.find(message), std::string::npos) << args << "\n" << err;
    EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << args << "\n" << err;
    EXPECT_EQ(out, "") << args;
  }
  // Nothing half-written was left behind.
  EXPECT_TRUE(!fs::exists(dir() / "out") || fs::is_empty(dir() / "out"));
}

// A SIGTERM or SIGINT while a scene renders removes its <scene>.tmp.<pid>/ staging folder; the
// process still ends by the signal.
TEST_F(SynthCli, InterruptRemovesTheStagingFolder) {
  for (const int sig : {SIGTERM, SIGINT}) {
    const fs::path out = dir() / ("out" + std::to_string(sig));
    // Hundreds of frames take minutes: the signal comes while the scene renders.
    const pid_t pid = spawn_odam({"synth", "--out", out.string(), "--frames", "500", "--resolution", "320x240",
                                  "--seed", "5", "--threads", "1"});
    ASSERT_GT(pid, 0);
    const fs::path staging = out / ("synth5_0000.tmp." + std::to_string(pid));
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (!fs::exists(staging / "color" / "0.jpg") && std::chrono::steady_clock::now() < deadline)
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    EXPECT_TRUE(fs::exists(staging / "color" / "0.jpg"));
    kill(pid, sig);
    int status = 0;
    ASSERT_EQ(waitpid(pid, &status, 0), pid);
    EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == sig) << status << " " << read("stderr");
    EXPECT_FALSE(fs::exists(staging));
    EXPECT_FALSE(fs::exists(out / "synth5_0000"));
  }
}

}  // namespace
}  // namespace odam
