// SensFile on a .sens that tests/host/io/make_sens.py writes from the bundled sample with struct
// and zlib: the same frames, poses, intrinsics and JPEG bytes as the sample's export layout, and
// broken files refused with one line naming the file.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>

#include "host/core/error.h"
#include "host/io/file.h"
#include "host/io/matrix_text.h"
#include "host/io/sens_file.h"
#include "tests/support/scratch_dir.h"

namespace odam::io {
namespace {

const std::filesystem::path kSample = std::filesystem::path(ODAM_SOURCE_DIR) / "assets" / "sample" / "synth1000_0000";

class SensFileTest : public test::ScratchDirTest {
 protected:
  std::filesystem::path make_sens() {
    const auto out = dir() / "sample.sens";
    const std::string cmd = "/usr/bin/python3 " + std::string(ODAM_SOURCE_DIR) + "/tests/host/io/make_sens.py " +
                            kSample.string() + " " + out.string();
    EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
    return out;
  }
};

TEST_F(SensFileTest, SameFramesPosesAndImagesAsTheExport) {
  const SensFile sens(make_sens());
  EXPECT_EQ(sens.header().color_compression, 2);
  EXPECT_EQ(sens.header().depth_compression, 1);
  EXPECT_EQ(sens.header().color_width, 320u);
  EXPECT_EQ(sens.header().color_height, 240u);
  EXPECT_TRUE(
      sens.header().intrinsic_color.isApprox(read_matrix_rows(kSample / "intrinsic" / "intrinsic_color.txt"), 1e-6));
  ASSERT_EQ(sens.frames().size(), 150u);
  for (size_t k = 0; k < sens.frames().size(); ++k) {
    const std::string stem = std::to_string(k);
    EXPECT_TRUE(sens.frames()[k].camera_to_world.isApprox(read_matrix_rows(kSample / "pose" / (stem + ".txt")), 1e-6))
        << k;
    EXPECT_EQ(sens.frames()[k].timestamp_color, 1000 * k);
    EXPECT_EQ(sens.color_bytes(k), read_file(kSample / "color" / (stem + ".jpg"))) << k;
  }
}

TEST_F(SensFileTest, BrokenFilesNameTheFileAndWhatIsWrong) {
  const auto good = read_file(make_sens());
  const auto variant = [&](const std::string& name, std::vector<uint8_t> bytes) {
    std::ofstream(dir() / name, std::ios::binary)
        .write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
    return dir() / name;
  };
  auto v3 = good;
  v3[0] = 3;
  auto raw = good;
  raw[4 + 8 + 16 + 4 * 64] = 0;  // the colour compression: raw
  const struct {
    std::filesystem::path file;
    std::string message;
  } cases[] = {
      {variant("v3.sens", v3), "v3.sens: .sens version 3, expected 4"},
      {variant("raw.sens", raw), "raw.sens: colour compression 0, expected 1 (PNG) or 2 (JPEG)"},
      {variant("header.sens", {good.begin(), good.begin() + 100}),
       "header.sens: the file ends inside the colour extrinsics"},
      {variant("cut.sens", {good.begin(), good.begin() + ptrdiff_t(good.size() / 2)}),
       "cut.sens: the file ends inside frame "},
      {dir() / "none.sens", "none.sens: cannot open the .sens file"},
  };
  for (const auto& c : cases) {
    try {
      SensFile{c.file};
      ADD_FAILURE() << c.file;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(c.message), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace odam::io
