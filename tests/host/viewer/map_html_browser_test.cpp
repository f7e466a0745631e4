// map.html in a real browser: odam run on the bundled sample (with exact detections from odam
// oracle, so that the map holds several classes), then Debian's headless Chromium opens its
// map.html and an odam view page written into another folder, and check_map_html.py checks
// what they drew against map.json, the ground truth and the sequence.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "tests/support/cli_test.h"

namespace odam {
namespace {

const std::string kSample = std::string(ODAM_SOURCE_DIR) + "/assets/sample/synth1000_0000";

// Debian's package puts it on the PATH; tools/install-deps.sh installs it.
std::string chromium() {
  for (const char* p : {"/usr/bin/chromium", "/usr/bin/chromium-browser"})
    if (std::filesystem::exists(p)) return p;
  return "";
}

class MapHtmlInBrowser : public test::CliTest {};

TEST_F(MapHtmlInBrowser, SamplePagesDrawTheMapAndLogNoError) {
  const std::string browser = chromium();
  ASSERT_FALSE(browser.empty()) << "no /usr/bin/chromium: tools/install-deps.sh installs Debian's chromium";
  ASSERT_EQ(odam("oracle " + kSample + " --out " + (dir() / "dets.json").string()), 0) << err;
  const auto out = dir() / "run";
  ASSERT_EQ(odam("run " + kSample + " --detections " + (dir() / "dets.json").string() + " --overlays 10 --out " +
                 out.string()),
            0)
      << err;
  const auto view = dir() / "elsewhere" / "deeper" / "view.html";
  ASSERT_EQ(odam("view " + (out / "map.json").string() + " --seq " + kSample + " --out " + view.string()), 0) << err;

  const std::string cmd = "/usr/bin/python3 " + std::string(ODAM_SOURCE_DIR) + "/tests/host/viewer/check_map_html.py " +
                          browser + " " + (out / "map.json").string() + " " + kSample + " " +
                          (out / "map.html").string() + " " + view.string() + " >" + (dir() / "check.txt").string() +
                          " 2>&1";
  const int status = std::system(cmd.c_str());
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << read("check.txt");
}

}  // namespace
}  // namespace odam
