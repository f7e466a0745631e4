// objects.glb, as odam run writes it beside objects.ply, read back by an independent reader
// (check_glb.py: json and struct only) and checked against map.json analytically.
#include <gtest/gtest.h>

#include <cstdlib>

#include "tests/support/cli_test.h"

namespace odam {
namespace {

class GlbExport : public test::CliTest {
 protected:
  int check(const std::filesystem::path& out) {
    const std::string cmd = "/usr/bin/python3 " + std::string(ODAM_SOURCE_DIR) + "/tests/host/backend/check_glb.py " +
                            (out / "objects.glb").string() + " " + (out / "map.json").string() + " " +
                            (out / "objects.ply").string() + " >" + (dir() / "check.txt").string() + " 2>&1";
    const int status = std::system(cmd.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
};

TEST_F(GlbExport, SampleMapAsGltfMatchesMapJson) {
  const std::string sample = std::string(ODAM_SOURCE_DIR) + "/assets/sample/synth1000_0000";
  ASSERT_EQ(odam("oracle " + sample + " --out " + (dir() / "dets.json").string()), 0) << err;
  const auto out = dir() / "run";
  ASSERT_EQ(
      odam("run " + sample + " --detections " + (dir() / "dets.json").string() + " --overlays 0 --out " + out.string()),
      0)
      << err;
  EXPECT_EQ(check(out), 0) << read("check.txt");
  // The super-quadric representation, whose exponents the fit frees, as well as the cuboids.
  const auto free = dir() / "free";
  ASSERT_EQ(odam("run " + sample + " --detections " + (dir() / "dets.json").string() +
                 " --representation superquadric --overlays 0 --out " + free.string()),
            0)
      << err;
  EXPECT_EQ(check(free), 0) << read("check.txt");
  // Three frames keep no object (--min-frames 30): a glTF holding only its root node.
  const auto empty = dir() / "empty";
  ASSERT_EQ(odam("run " + sample + " --detections " + (dir() / "dets.json").string() +
                 " --max-frames 3 --overlays 0 --out " + empty.string()),
            0)
      << err;
  EXPECT_EQ(check(empty), 0) << read("check.txt");
}

}  // namespace
}  // namespace odam
