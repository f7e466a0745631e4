// Bundled files are found in the source tree, and $ODAM_ASSETS redirects the search.
#include "host/io/assets.h"

#include <gtest/gtest.h>
#include <stdlib.h>

#include "host/core/error.h"
#include "tests/support/scratch_dir.h"

namespace odam::io {
namespace {

class Assets : public test::ScratchDirTest {
 protected:
  void TearDown() override {
    unsetenv("ODAM_ASSETS");
    ScratchDirTest::TearDown();
  }
};

TEST_F(Assets, FindsTheBundledScalePrior) {
  unsetenv("ODAM_ASSETS");
  const auto p = asset_path("scale_prior.json");
  EXPECT_TRUE(std::filesystem::exists(p));
  EXPECT_EQ(p.parent_path().filename(), "assets");
}

TEST_F(Assets, EnvironmentOverridesAndMissingNamesTheFolders) {
  write("mine.txt", "x");
  setenv("ODAM_ASSETS", dir().c_str(), 1);
  EXPECT_EQ(asset_path("mine.txt"), dir() / "mine.txt");
  try {
    asset_path("scale_prior.json");
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(dir().string()), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("ODAM_ASSETS"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace odam::io
