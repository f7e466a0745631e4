// Scene lists (ScanNet's scannetv2_val.txt layout) and their shards.
#include "host/io/scene_list.h"

#include <gtest/gtest.h>

#include <set>
#include <stdexcept>

#include "host/core/error.h"
#include "tests/support/scratch_dir.h"

namespace odam::io {
namespace {

using SceneList = test::ScratchDirTest;

TEST_F(SceneList, ReadsOneIdPerLineSkippingBlanksCommentsAndLineEnds) {
  const auto list = write("val.txt", "# ScanNet v2 validation\nscene0011_00\r\n\n  scene0011_01  \nscene0015_00");
  EXPECT_EQ(read_scene_list(list), (std::vector<std::string>{"scene0011_00", "scene0011_01", "scene0015_00"}));
}

TEST_F(SceneList, RefusesIdsThatCouldLeaveTheFoldersAndNamesTheLine) {
  for (const std::string& bad : std::vector<std::string>{"../etc", "a/b", "scene 1", "x.sens", std::string(201, 'a')}) {
    const auto list = write("bad.txt", "scene0011_00\n" + bad + "\n");
    try {
      read_scene_list(list);
      ADD_FAILURE() << bad;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(list.string() + ":2: expected a scene id"), std::string::npos) << e.what();
    }
  }
}

TEST_F(SceneList, RefusesTwiceListedAndEmptyLists) {
  const auto twice = write("twice.txt", "a\nb\na\n");
  EXPECT_THROW(
      {
        try {
          read_scene_list(twice);
        } catch (const Error& e) {
          EXPECT_EQ(std::string(e.what()), twice.string() + ":3: scene 'a' is listed twice");
          throw;
        }
      },
      Error);
  EXPECT_THROW(read_scene_list(write("empty.txt", "\n# nothing\n")), Error);
  EXPECT_THROW(read_scene_list(dir() / "missing.txt"), Error);
}

TEST(Shard, ParsesKOfNAndRefusesTheRest) {
  const Shard s = parse_shard("2/5");
  EXPECT_EQ(s.k, 2u);
  EXPECT_EQ(s.n, 5u);
  for (const char* bad : {"0/2", "3/2", "1/0", "2", "a/b", "1/2/3", "-1/2", "1.5/2", ""})
    EXPECT_THROW(parse_shard(bad), std::invalid_argument) << bad;
}

TEST(Shard, NShardsCoverTheListOnceEachInListOrder) {
  std::vector<std::string> list;
  for (int i = 0; i < 11; ++i) list.push_back("s" + std::to_string(i));
  EXPECT_EQ(shard_of(list, {2, 4}), (std::vector<std::string>{"s1", "s5", "s9"}));
  for (size_t n = 1; n <= 13; ++n) {
    std::multiset<std::string> covered;
    for (size_t k = 1; k <= n; ++k)
      for (const auto& s : shard_of(list, {k, n})) covered.insert(s);
    EXPECT_EQ(covered, std::multiset<std::string>(list.begin(), list.end())) << n;
  }
}

}  // namespace
}  // namespace odam::io
