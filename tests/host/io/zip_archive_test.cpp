#include "host/io/zip_archive.h"

#include <gtest/gtest.h>

#include <functional>

#include "host/core/error.h"
#include "tests/host/io/builders.h"

namespace odam::test {
namespace {

using io::ZipArchive;

std::string text(std::span<const std::uint8_t> s) { return {s.begin(), s.end()}; }

ZipBuilder two_entries() {
  ZipBuilder b;
  b.items.push_back({"top/a.txt", bytes_of("hello")});
  b.items.push_back({"top/empty", {}});
  return b;
}

TEST(ZipArchive, Crc32MatchesTheStandardCheckValue) {
  EXPECT_EQ(io::crc32(bytes_of("123456789")), 0xcbf43926u);
  EXPECT_EQ(io::crc32(bytes_of("")), 0u);
  // Longer than one 8-byte block, with a tail, and in two pieces.
  const Bytes long_input = bytes_of("The quick brown fox jumps over the lazy dog");
  EXPECT_EQ(io::crc32(long_input), 0x414fa339u);
  const auto head = std::span(long_input).first(13);
  EXPECT_EQ(io::crc32(std::span(long_input).subspan(13), io::crc32(head)), 0x414fa339u);
}

TEST(ZipArchive, ReadsStoredEntries) {
  const ZipArchive zip(two_entries().build(), "mem.zip");
  ASSERT_EQ(zip.entries().size(), 2u);
  EXPECT_EQ(zip.entries()[0].name, "top/a.txt");
  EXPECT_EQ(text(zip.read("top/a.txt")), "hello");
  EXPECT_TRUE(zip.read("top/empty").empty());
  EXPECT_EQ(zip.find("nope"), nullptr);
  EXPECT_EQ(error_of([&] { zip.read("nope"); }), "mem.zip: no entry 'nope' in the zip archive");
}

TEST(ZipArchive, ReadsZip64RecordsAndExtraFields) {
  ZipBuilder b = two_entries();
  b.zip64 = true;
  const ZipArchive zip(b.build(), "mem64.zip");
  ASSERT_EQ(zip.entries().size(), 2u);
  EXPECT_EQ(text(zip.read("top/a.txt")), "hello");
  EXPECT_EQ(zip.entries()[1].size, 0u);
}

TEST(ZipArchive, ReadsWhatTorchSaveWrites) {
  ODAM_REQUIRE_IO_FIXTURES();
  const ZipArchive zip = ZipArchive::open(io_fixtures() / "full.pth");
  ASSERT_NE(zip.find("full/data.pkl"), nullptr);
  EXPECT_EQ(text(zip.read("full/version")), "3\n");
  for (const auto& e : zip.entries()) EXPECT_NO_THROW(zip.read(e)) << e.name;
}

TEST(ZipArchive, RejectsCompressedEntriesNamingTheMethod) {
  ZipBuilder b = two_entries();
  b.items[0].method = 8;
  const ZipArchive zip(b.build(), "deflated.zip");
  EXPECT_EQ(error_of([&] { zip.read("top/a.txt"); }),
            "deflated.zip: entry 'top/a.txt' is compressed with method 8 (deflate); only stored (uncompressed) "
            "entries are supported");
  EXPECT_TRUE(zip.read("top/empty").empty());
}

TEST(ZipArchive, FlippedByteFailsTheCrc) {
  Bytes bytes = two_entries().build();
  const std::size_t at = ZipArchive(bytes, "x").find("top/a.txt")->data_offset;
  bytes[at] ^= 0x01;
  const ZipArchive zip(bytes, "flipped.zip");
  const std::string e = error_of([&] { zip.read("top/a.txt"); });
  EXPECT_NE(e.find("flipped.zip: entry 'top/a.txt' is corrupt: its CRC-32 is 0x"), std::string::npos) << e;
}

TEST(ZipArchive, RejectsTruncatedAndForeignFiles) {
  const Bytes whole = two_entries().build();
  const Bytes bytes(whole.begin(), whole.end() - 10);
  EXPECT_EQ(error_of([&] { ZipArchive(bytes, "cut.zip"); }),
            "cut.zip: truncated zip archive (no end-of-central-directory record)");
  EXPECT_EQ(error_of([&] { ZipArchive(bytes_of("just some text, long enough to search"), "a.txt"); }),
            "a.txt: not a zip archive (no end-of-central-directory record)");
  EXPECT_EQ(error_of([&] { ZipArchive(Bytes{}, "empty"); }),
            "empty: not a zip archive (no end-of-central-directory record)");
  EXPECT_EQ(error_of([] { ZipArchive::open("/nonexistent/x.pth"); }), "/nonexistent/x.pth: cannot open file");
}

TEST(ZipArchive, RejectsInconsistentDirectories) {
  ZipBuilder b = two_entries();
  b.items.push_back(b.items[0]);
  EXPECT_EQ(error_of([&] { ZipArchive(b.build(), "dup.zip"); }),
            "dup.zip: corrupt zip archive: entry 'top/a.txt' appears twice");

  // A central directory that points its entry past the end of the data.
  Bytes bytes = two_entries().build();
  const ZipArchive ok(bytes, "x");
  const std::size_t dir = ok.entries()[1].data_offset;  // the empty entry's data ends where the directory starts
  bytes[dir + 42] = 0xff;                               // first entry's local header offset, low byte
  const std::string e = error_of([&] { ZipArchive(bytes, "bad.zip"); });
  EXPECT_NE(e.find("bad.zip: truncated zip archive: local header at offset 255 "), std::string::npos) << e;
}

// Every prefix and every single-byte corruption of a real archive either parses or fails with
// Error: no read strays outside the buffer (run under ASan to see it), nothing else throws.
TEST(ZipArchive, EveryTruncationAndByteFlipFailsCleanly) {
  ODAM_REQUIRE_IO_FIXTURES();
  const Bytes original = io::read_file(io_fixtures() / "plain.pth");
  auto parse_all = [](const Bytes& bytes) {
    try {
      const ZipArchive zip(bytes, "fuzz.zip");
      for (const auto& e : zip.entries()) zip.read(e);
    } catch (const Error&) {
    }
  };
  for (std::size_t n = 0; n < original.size(); ++n) parse_all(Bytes(original.begin(), original.begin() + n));
  for (std::size_t i = 0; i < original.size(); ++i) {
    Bytes bytes = original;
    bytes[i] ^= 0xff;
    parse_all(bytes);
  }
}

}  // namespace
}  // namespace odam::test
