// The persisted pipeline cache: written atomically, reloaded, and rejected when stale.
#include <filesystem>
#include <fstream>
#include <iterator>

#include <gtest/gtest.h>

#include "runtime/device.h"
#include "runtime/ops/eltwise.h"
#include "runtime/pipeline_cache.h"
#include "runtime/stream.h"

namespace odam::test {
namespace {

namespace fs = std::filesystem;

class PipelineCacheTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("odam-cache-test-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    setenv("XDG_CACHE_HOME", dir_.c_str(), 1);
    unsetenv("ODAM_PIPELINE_CACHE");
  }
  void TearDown() override { fs::remove_all(dir_); }

  // Creates a device with the persistent cache, builds one pipeline, returns the load status.
  std::string open_and_build() {
    rt::Device d;
    rt::Tensor a(d, {8}), b(d, {8});
    a.upload(std::vector<float>(8, 1));
    rt::Stream s(d);
    rt::ops::eltwise(s, rt::ops::EltOp::Relu, a, nullptr, b);
    s.run();
    EXPECT_EQ(b.download()[0], 1.0f);
    path_ = rt::PipelineCache::default_path(d.caps());
    return d.pipelines().cache().load_status();
  }
  std::vector<char> read() {
    std::ifstream in(path_, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
  }
  void write(const std::vector<char>& bytes) {
    std::ofstream out(path_, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), std::streamsize(bytes.size()));
  }

  fs::path dir_, path_;
};

TEST_F(PipelineCacheTest, SavedUnderXdgCacheHomeAndReloaded) {
  EXPECT_EQ(open_and_build(), "empty");
  ASSERT_TRUE(fs::exists(path_));
  EXPECT_EQ(path_.parent_path(), dir_ / "odam");
  EXPECT_EQ(open_and_build(), "loaded");
  for (const auto& e : fs::directory_iterator(dir_ / "odam"))
    EXPECT_EQ(e.path().extension(), ".bin") << "no temporary file left behind: " << e.path();
}

TEST_F(PipelineCacheTest, CorruptTruncatedOrForeignFilesAreStale) {
  open_and_build();
  const auto good = read();
  ASSERT_GT(good.size(), 64u);

  auto flipped = good;
  flipped.back() ^= 0x5a;
  write(flipped);
  EXPECT_EQ(open_and_build(), "stale: checksum mismatch");

  write(std::vector<char>(good.begin(), good.end() - 7));
  EXPECT_EQ(open_and_build(), "stale: truncated payload");

  write(std::vector<char>(good.begin(), good.begin() + 10));
  EXPECT_EQ(open_and_build(), "stale: file shorter than its header");

  auto foreign = good;
  foreign[12] ^= 0x01;  // vendor id field of the header
  write(foreign);
  EXPECT_EQ(open_and_build(), "stale: written for another device");

  auto other_build = good;
  other_build[12 + 12 + VK_UUID_SIZE] ^= 0x01;  // shaders hash field
  write(other_build);
  EXPECT_EQ(open_and_build(), "stale: written by a build with other shaders");

  // A stale file is replaced by a valid one on the next save.
  EXPECT_EQ(open_and_build(), "loaded");
}

TEST_F(PipelineCacheTest, DisabledByEnvironment) {
  setenv("ODAM_PIPELINE_CACHE", "0", 1);
  rt::Device d;
  EXPECT_TRUE(rt::PipelineCache::default_path(d.caps()).empty());
}

}  // namespace
}  // namespace odam::test
