#pragma once
// Hand-built inputs for the io tests: zip archives (optionally zip64), pickles, and the fixture
// directory that tools/python/make_checkpoint_fixtures.py writes (ODAM_IO_FIXTURES).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "host/core/error.h"
#include "host/io/file.h"
#include "host/io/zip_archive.h"

namespace odam::test {

using Bytes = std::vector<std::uint8_t>;

// The message of the Error that f throws, or "(no error)".
inline std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

inline Bytes bytes_of(std::string_view s) { return Bytes(s.begin(), s.end()); }

inline void put_le(Bytes& b, std::uint64_t v, int n) {
  for (int i = 0; i < n; ++i) b.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
}

// Writes zip archives the way torch.save's writer does (stored entries), or with zip64 extra
// fields and end records when `zip64` is set; `method` fakes a compressed entry.
struct ZipBuilder {
  struct Item {
    std::string name;
    Bytes data;
    std::uint16_t method = 0;
  };
  std::vector<Item> items;
  bool zip64 = false;

  // Every entry of an existing archive, to be edited and written again.
  static ZipBuilder copy_of(const io::ZipArchive& zip) {
    ZipBuilder b;
    for (const auto& e : zip.entries()) {
      const auto data = zip.read(e);
      b.items.push_back({e.name, Bytes(data.begin(), data.end())});
    }
    return b;
  }
  Item* find(std::string_view name) {
    for (auto& i : items)
      if (i.name == name) return &i;
    return nullptr;
  }
  void remove(std::string_view name) {
    std::erase_if(items, [&](const Item& i) { return i.name == name; });
  }

  Bytes build() const {
    Bytes out, dir;
    for (const auto& item : items) {
      const std::uint64_t local = out.size();
      const std::uint32_t crc = io::crc32(item.data);
      put_le(out, 0x04034b50, 4);
      put_le(out, 20, 2);
      put_le(out, 0, 2);
      put_le(out, item.method, 2);
      put_le(out, 0, 4);  // time, date
      put_le(out, crc, 4);
      put_le(out, item.data.size(), 4);
      put_le(out, item.data.size(), 4);
      put_le(out, item.name.size(), 2);
      put_le(out, 0, 2);
      out.insert(out.end(), item.name.begin(), item.name.end());
      out.insert(out.end(), item.data.begin(), item.data.end());

      put_le(dir, 0x02014b50, 4);
      put_le(dir, 45, 2);
      put_le(dir, zip64 ? 45 : 20, 2);
      put_le(dir, 0, 2);
      put_le(dir, item.method, 2);
      put_le(dir, 0, 4);
      put_le(dir, crc, 4);
      put_le(dir, zip64 ? 0xffffffffu : item.data.size(), 4);
      put_le(dir, zip64 ? 0xffffffffu : item.data.size(), 4);
      put_le(dir, item.name.size(), 2);
      put_le(dir, zip64 ? 28 : 0, 2);
      put_le(dir, 0, 2);  // comment
      put_le(dir, 0, 2);  // disk
      put_le(dir, 0, 2);  // internal attributes
      put_le(dir, 0, 4);  // external attributes
      put_le(dir, zip64 ? 0xffffffffu : local, 4);
      dir.insert(dir.end(), item.name.begin(), item.name.end());
      if (zip64) {
        put_le(dir, 0x0001, 2);
        put_le(dir, 24, 2);
        put_le(dir, item.data.size(), 8);
        put_le(dir, item.data.size(), 8);
        put_le(dir, local, 8);
      }
    }
    const std::uint64_t dir_offset = out.size();
    out.insert(out.end(), dir.begin(), dir.end());
    if (zip64) {
      const std::uint64_t record = out.size();
      put_le(out, 0x06064b50, 4);
      put_le(out, 44, 8);
      put_le(out, 45, 2);
      put_le(out, 45, 2);
      put_le(out, 0, 4);
      put_le(out, 0, 4);
      put_le(out, items.size(), 8);
      put_le(out, items.size(), 8);
      put_le(out, dir.size(), 8);
      put_le(out, dir_offset, 8);
      put_le(out, 0x07064b50, 4);
      put_le(out, 0, 4);
      put_le(out, record, 8);
      put_le(out, 1, 4);
    }
    put_le(out, 0x06054b50, 4);
    put_le(out, 0, 2);
    put_le(out, 0, 2);
    put_le(out, zip64 ? 0xffff : items.size(), 2);
    put_le(out, zip64 ? 0xffff : items.size(), 2);
    put_le(out, zip64 ? 0xffffffffu : dir.size(), 4);
    put_le(out, zip64 ? 0xffffffffu : dir_offset, 4);
    put_le(out, 0, 2);
    return out;
  }
};

// Pickle opcodes, appended by hand.
struct PickleBuilder {
  Bytes b;
  PickleBuilder& op(std::uint8_t o) {
    b.push_back(o);
    return *this;
  }
  PickleBuilder& raw(std::initializer_list<std::uint8_t> bytes) {
    b.insert(b.end(), bytes);
    return *this;
  }
  PickleBuilder& le(std::uint64_t v, int n) {
    put_le(b, v, n);
    return *this;
  }
  PickleBuilder& proto() { return op(0x80).op(2); }  // (raw() on an empty vector trips GCC 12 -Wnonnull)
  PickleBuilder& str(std::string_view s) {           // BINUNICODE
    op('X').le(s.size(), 4);
    b.insert(b.end(), s.begin(), s.end());
    return *this;
  }
  PickleBuilder& int1(std::uint8_t v) { return op('K').op(v); }
  PickleBuilder& global(std::string_view module, std::string_view name) {
    op('c');
    b.insert(b.end(), module.begin(), module.end());
    op('\n');
    b.insert(b.end(), name.begin(), name.end());
    return op('\n');
  }
  // ('storage', torch.<type>, key, 'cpu', numel) BINPERSID
  PickleBuilder& storage(std::string_view type, std::string_view key, std::uint8_t numel) {
    op('(').str("storage").global("torch", type).str(key).str("cpu").int1(numel).op('t');
    return op('Q');
  }
  // _rebuild_tensor_v2(storage, offset, (sizes), (strides), False, OrderedDict()) with a
  // one-dimensional view.
  PickleBuilder& tensor1d(std::string_view type, std::string_view key, std::uint8_t numel, std::uint8_t offset,
                          std::uint8_t size, std::uint8_t stride) {
    global("torch._utils", "_rebuild_tensor_v2").op('(');
    storage(type, key, numel).int1(offset).int1(size).op(0x85).int1(stride).op(0x85).op(0x89);
    global("collections", "OrderedDict").op(')').op('R');
    return op('t').op('R');
  }
  Bytes stop() {
    op('.');
    return b;
  }
};

// A copy of the torch.save archive `zip` whose root dict gets one more entry: `entry` (a key and
// a value) and SETITEM, put before the pickle's STOP. `at` is the entry's offset in the pickle.
inline ZipBuilder with_root_entry(const io::ZipArchive& zip, const PickleBuilder& entry, std::size_t* at = nullptr) {
  ZipBuilder b = ZipBuilder::copy_of(zip);
  for (auto& item : b.items) {
    if (!item.name.ends_with("/data.pkl")) continue;
    EXPECT_EQ(item.data.back(), '.');
    item.data.pop_back();
    if (at) *at = item.data.size();
    item.data.insert(item.data.end(), entry.b.begin(), entry.b.end());
    item.data.insert(item.data.end(), {'s', '.'});
  }
  return b;
}

// The fixture directory, or empty when ODAM_IO_FIXTURES is not set (outside ctest).
inline std::filesystem::path io_fixtures() {
  const char* dir = std::getenv("ODAM_IO_FIXTURES");
  return dir ? std::filesystem::path(dir) : std::filesystem::path();
}

#define ODAM_REQUIRE_IO_FIXTURES()         \
  if (::odam::test::io_fixtures().empty()) \
  GTEST_SKIP() << "ODAM_IO_FIXTURES is not set; ctest runs tools/python/make_checkpoint_fixtures.py first"

// A fresh directory per test, removed afterwards, for files the tests write.
class ScratchDir {
 public:
  ScratchDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = std::filesystem::temp_directory_path() /
            ("odam_io_" + std::string(info->test_suite_name()) + "_" + info->name() + "_" + std::to_string(::getpid()));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;

  std::filesystem::path write(const std::string& name, const Bytes& bytes) const {
    const auto p = path_ / name;
    std::ofstream(p, std::ios::binary)
        .write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
    return p;
  }

 private:
  std::filesystem::path path_;
};

}  // namespace odam::test
