#include "host/io/zip_archive.h"

#include <algorithm>
#include <array>
#include <cstdio>

#include "host/core/error.h"
#include "host/io/file.h"

namespace odam::io {
namespace {

constexpr std::uint32_t kLocalHeader = 0x04034b50;
constexpr std::uint32_t kCentralHeader = 0x02014b50;
constexpr std::uint32_t kEndOfDirectory = 0x06054b50;
constexpr std::uint32_t kZip64EndOfDirectory = 0x06064b50;
constexpr std::uint32_t kZip64Locator = 0x07064b50;
constexpr std::uint16_t kZip64ExtraId = 0x0001;
constexpr std::size_t kEndOfDirectorySize = 22;
constexpr std::size_t kZip64LocatorSize = 20;
constexpr std::size_t kZip64EndOfDirectorySize = 56;
constexpr std::size_t kCentralHeaderSize = 46;
constexpr std::size_t kLocalHeaderSize = 30;

std::string hex32(std::uint32_t v) {
  char buf[11];
  std::snprintf(buf, sizeof buf, "0x%08x", v);
  return buf;
}

const char* method_name(std::uint16_t method) {
  switch (method) {
    case 8: return "deflate";
    case 9: return "deflate64";
    case 12: return "bzip2";
    case 14: return "lzma";
    case 93: return "zstd";
    case 95: return "xz";
    case 99: return "AES encryption";
    default: return "unknown";
  }
}

// Little-endian reads that check every access against the end of the buffer.
class Reader {
 public:
  Reader(std::span<const std::uint8_t> bytes, const std::string& label) : bytes_(bytes), label_(label) {}

  void need(std::uint64_t offset, std::uint64_t length, const char* what) const {
    if (offset > bytes_.size() || length > bytes_.size() - offset)
      throw Error(label_ + ": truncated zip archive: " + what + " at offset " + std::to_string(offset) + " (" +
                  std::to_string(length) + " bytes) runs past the end of the file (" + std::to_string(bytes_.size()) +
                  " bytes)");
  }
  std::uint64_t le(std::uint64_t offset, int n, const char* what) const {
    need(offset, static_cast<std::uint64_t>(n), what);
    std::uint64_t v = 0;
    for (int i = n - 1; i >= 0; --i)
      v = (v << 8) | bytes_[static_cast<std::size_t>(offset) + static_cast<std::size_t>(i)];
    return v;
  }
  std::uint16_t u16(std::uint64_t offset, const char* what) const {
    return static_cast<std::uint16_t>(le(offset, 2, what));
  }
  std::uint32_t u32(std::uint64_t offset, const char* what) const {
    return static_cast<std::uint32_t>(le(offset, 4, what));
  }
  std::uint64_t u64(std::uint64_t offset, const char* what) const { return le(offset, 8, what); }
  std::string text(std::uint64_t offset, std::uint64_t length, const char* what) const {
    need(offset, length, what);
    return {reinterpret_cast<const char*>(bytes_.data()) + offset, static_cast<std::size_t>(length)};
  }

 private:
  std::span<const std::uint8_t> bytes_;
  const std::string& label_;
};

struct Directory {
  std::uint64_t entries = 0;
  std::uint64_t offset = 0;
  std::uint64_t size = 0;
  std::uint64_t end_limit = 0;  // where the end-of-directory records start
};

// The end-of-central-directory record is the last 22 bytes plus a comment of up to 64 KiB, so
// it is searched for backwards; its comment length must reach exactly the end of the file.
Directory find_directory(const Reader& r, std::size_t size, const std::string& label) {
  const bool local_first = size >= 4 && r.u32(0, "signature") == kLocalHeader;
  std::size_t eocd = SIZE_MAX;
  if (size >= kEndOfDirectorySize) {
    const std::size_t lowest = size - kEndOfDirectorySize > 0xffff ? size - kEndOfDirectorySize - 0xffff : 0;
    for (std::size_t pos = size - kEndOfDirectorySize + 1; pos-- > lowest;) {
      if (r.u32(pos, "end of central directory") == kEndOfDirectory &&
          r.u16(pos + 20, "end of central directory") == size - pos - kEndOfDirectorySize) {
        eocd = pos;
        break;
      }
    }
  }
  if (eocd == SIZE_MAX)
    throw Error(label + (local_first ? ": truncated zip archive (no end-of-central-directory record)"
                                     : ": not a zip archive (no end-of-central-directory record)"));
  Directory d;
  std::uint32_t disk = r.u16(eocd + 4, "end of central directory");
  std::uint32_t directory_disk = r.u16(eocd + 6, "end of central directory");
  std::uint64_t entries_here = r.u16(eocd + 8, "end of central directory");
  d.entries = r.u16(eocd + 10, "end of central directory");
  d.size = r.u32(eocd + 12, "end of central directory");
  d.offset = r.u32(eocd + 16, "end of central directory");
  d.end_limit = eocd;
  if (eocd >= kZip64LocatorSize && r.u32(eocd - kZip64LocatorSize, "zip64 locator") == kZip64Locator) {
    const std::size_t loc = eocd - kZip64LocatorSize;
    const std::uint64_t record = r.u64(loc + 8, "zip64 locator");
    if (r.u32(loc + 4, "zip64 locator") != 0 || r.u32(loc + 16, "zip64 locator") != 1)
      throw Error(label + ": multi-disk zip archives are not supported");
    if (record > loc || loc - record < kZip64EndOfDirectorySize)
      throw Error(label + ": corrupt zip archive: zip64 end of central directory at offset " + std::to_string(record) +
                  " does not precede its locator at " + std::to_string(loc));
    if (r.u32(record, "zip64 end of central directory") != kZip64EndOfDirectory)
      throw Error(label + ": corrupt zip archive: no zip64 end-of-central-directory record at offset " +
                  std::to_string(record));
    disk = r.u32(record + 16, "zip64 end of central directory");
    directory_disk = r.u32(record + 20, "zip64 end of central directory");
    entries_here = r.u64(record + 24, "zip64 end of central directory");
    d.entries = r.u64(record + 32, "zip64 end of central directory");
    d.size = r.u64(record + 40, "zip64 end of central directory");
    d.offset = r.u64(record + 48, "zip64 end of central directory");
    d.end_limit = record;
  }
  if (disk != 0 || directory_disk != 0 || entries_here != d.entries)
    throw Error(label + ": multi-disk zip archives are not supported");
  if (d.offset > d.end_limit || d.size > d.end_limit - d.offset)
    throw Error(label + ": corrupt zip archive: central directory (offset " + std::to_string(d.offset) + ", " +
                std::to_string(d.size) + " bytes) overlaps the end-of-directory record at " +
                std::to_string(d.end_limit));
  return d;
}

// A central value of all ones is a placeholder: the real one is in the zip64 extra field
// (id 1), which lists only the placeholders, in the order size, stored size, local offset.
void apply_zip64_extra(const Reader& r, std::uint64_t extra, std::uint64_t extra_len, ZipEntry& e,
                       std::uint64_t& local_offset, bool need_size, bool need_stored, bool need_offset,
                       const std::string& label) {
  std::uint64_t pos = extra;
  const std::uint64_t end = extra + extra_len;
  bool found = false;
  while (pos < end) {
    if (end - pos < 4) throw Error(label + ": corrupt zip archive: entry '" + e.name + "' has a malformed extra field");
    const std::uint16_t id = r.u16(pos, "extra field");
    const std::uint16_t len = r.u16(pos + 2, "extra field");
    if (len > end - pos - 4)
      throw Error(label + ": corrupt zip archive: entry '" + e.name +
                  "' has an extra field longer than its extra area");
    if (id == kZip64ExtraId) {
      std::uint64_t at = pos + 4;
      const std::uint64_t stop = at + len;
      auto next = [&](std::uint64_t& out) {
        if (stop - at < 8)
          throw Error(label + ": corrupt zip archive: entry '" + e.name + "' has a short zip64 extra field");
        out = r.u64(at, "zip64 extra field");
        at += 8;
      };
      if (need_size) next(e.size);
      if (need_stored) next(e.stored_size);
      if (need_offset) next(local_offset);
      found = true;
    }
    pos += 4 + len;
  }
  if (!found && (need_size || need_stored || need_offset))
    throw Error(label + ": corrupt zip archive: entry '" + e.name + "' needs a zip64 extra field and has none");
}

}  // namespace

std::uint32_t crc32(std::span<const std::uint8_t> bytes, std::uint32_t crc) {
  // Slicing-by-8: checkpoints are hundreds of MB and every byte goes through here.
  static const auto tables = [] {
    std::array<std::array<std::uint32_t, 256>, 8> t{};
    for (std::uint32_t i = 0; i < 256; ++i) {
      std::uint32_t c = i;
      for (int k = 0; k < 8; ++k) c = (c & 1u) ? 0xedb88320u ^ (c >> 1) : c >> 1;
      t[0][i] = c;
    }
    for (std::size_t s = 1; s < 8; ++s)
      for (std::size_t i = 0; i < 256; ++i) t[s][i] = (t[s - 1][i] >> 8) ^ t[0][t[s - 1][i] & 0xffu];
    return t;
  }();
  crc = ~crc;
  std::size_t i = 0;
  for (; i + 8 <= bytes.size(); i += 8) {
    const std::uint32_t lo = crc ^ (std::uint32_t{bytes[i]} | std::uint32_t{bytes[i + 1]} << 8 |
                                    std::uint32_t{bytes[i + 2]} << 16 | std::uint32_t{bytes[i + 3]} << 24);
    crc = tables[7][lo & 0xffu] ^ tables[6][(lo >> 8) & 0xffu] ^ tables[5][(lo >> 16) & 0xffu] ^ tables[4][lo >> 24] ^
          tables[3][bytes[i + 4]] ^ tables[2][bytes[i + 5]] ^ tables[1][bytes[i + 6]] ^ tables[0][bytes[i + 7]];
  }
  for (; i < bytes.size(); ++i) crc = tables[0][(crc ^ bytes[i]) & 0xffu] ^ (crc >> 8);
  return ~crc;
}

ZipArchive ZipArchive::open(const std::filesystem::path& path) { return ZipArchive(read_file(path), path.string()); }

ZipArchive::ZipArchive(std::vector<std::uint8_t> bytes, std::string label)
    : bytes_(std::move(bytes)), label_(std::move(label)) {
  const Reader r(bytes_, label_);
  const Directory dir = find_directory(r, bytes_.size(), label_);
  const std::uint64_t dir_end = dir.offset + dir.size;
  // Each header takes at least 46 bytes, which bounds what a corrupt count can reserve.
  entries_.reserve(static_cast<std::size_t>(std::min<std::uint64_t>(dir.entries, dir.size / kCentralHeaderSize)));
  std::uint64_t pos = dir.offset;
  for (std::uint64_t n = 0; n < dir.entries; ++n) {
    if (dir_end - pos < kCentralHeaderSize || r.u32(pos, "central directory") != kCentralHeader)
      throw Error(label_ + ": corrupt zip archive: central directory entry " + std::to_string(n) + " of " +
                  std::to_string(dir.entries) + " at offset " + std::to_string(pos) + " is missing");
    ZipEntry e;
    e.flags = r.u16(pos + 8, "central directory");
    e.method = r.u16(pos + 10, "central directory");
    e.crc32 = r.u32(pos + 16, "central directory");
    e.stored_size = r.u32(pos + 20, "central directory");
    e.size = r.u32(pos + 24, "central directory");
    const std::uint64_t name_len = r.u16(pos + 28, "central directory");
    const std::uint64_t extra_len = r.u16(pos + 30, "central directory");
    const std::uint64_t comment_len = r.u16(pos + 32, "central directory");
    const std::uint16_t disk = r.u16(pos + 34, "central directory");
    std::uint64_t local = r.u32(pos + 42, "central directory");
    const std::uint64_t header_len = kCentralHeaderSize + name_len + extra_len + comment_len;
    if (dir_end - pos < header_len)
      throw Error(label_ + ": corrupt zip archive: central directory entry " + std::to_string(n) +
                  " runs past the end of the central directory");
    e.name = r.text(pos + kCentralHeaderSize, name_len, "entry name");
    if (disk != 0) throw Error(label_ + ": multi-disk zip archives are not supported");
    apply_zip64_extra(r, pos + kCentralHeaderSize + name_len, extra_len, e, local, e.size == 0xffffffffu,
                      e.stored_size == 0xffffffffu, local == 0xffffffffu, label_);
    pos += header_len;

    // The local header repeats the name; its own extra field decides where the data starts.
    if (r.u32(local, "local header") != kLocalHeader)
      throw Error(label_ + ": corrupt zip archive: entry '" + e.name + "' has no local header at offset " +
                  std::to_string(local));
    const std::uint64_t local_name_len = r.u16(local + 26, "local header");
    const std::uint64_t local_extra_len = r.u16(local + 28, "local header");
    if (r.text(local + kLocalHeaderSize, local_name_len, "local header name") != e.name)
      throw Error(label_ + ": corrupt zip archive: entry '" + e.name + "' has a different name in its local header");
    e.data_offset = local + kLocalHeaderSize + local_name_len + local_extra_len;
    if (e.data_offset > dir.offset || e.stored_size > dir.offset - e.data_offset)
      throw Error(label_ + ": corrupt zip archive: entry '" + e.name + "' (" + std::to_string(e.stored_size) +
                  " bytes at offset " + std::to_string(e.data_offset) + ") runs into the central directory at " +
                  std::to_string(dir.offset));
    if (e.method == 0 && e.stored_size != e.size)
      throw Error(label_ + ": corrupt zip archive: stored entry '" + e.name + "' has size " + std::to_string(e.size) +
                  " but occupies " + std::to_string(e.stored_size) + " bytes");
    if (!index_.emplace(e.name, entries_.size()).second)
      throw Error(label_ + ": corrupt zip archive: entry '" + e.name + "' appears twice");
    entries_.push_back(std::move(e));
  }
  if (pos != dir_end)
    throw Error(label_ + ": corrupt zip archive: the central directory is " + std::to_string(dir.size) +
                " bytes but its " + std::to_string(dir.entries) + " entries take " + std::to_string(pos - dir.offset));
}

const ZipEntry* ZipArchive::find(std::string_view name) const {
  const auto it = index_.find(std::string(name));
  return it == index_.end() ? nullptr : &entries_[it->second];
}

std::span<const std::uint8_t> ZipArchive::read(const ZipEntry& e) const {
  if (e.flags & 1u) throw Error(label_ + ": entry '" + e.name + "' is encrypted, which is not supported");
  if (e.method != 0)
    throw Error(label_ + ": entry '" + e.name + "' is compressed with method " + std::to_string(e.method) + " (" +
                method_name(e.method) + "); only stored (uncompressed) entries are supported");
  if (e.data_offset > bytes_.size() || e.size > bytes_.size() - e.data_offset)
    throw Error(label_ + ": entry '" + e.name + "' lies outside the archive");
  const auto data = std::span<const std::uint8_t>(bytes_).subspan(static_cast<std::size_t>(e.data_offset),
                                                                  static_cast<std::size_t>(e.size));
  const std::uint32_t crc = crc32(data);
  if (crc != e.crc32)
    throw Error(label_ + ": entry '" + e.name + "' is corrupt: its CRC-32 is " + hex32(crc) + ", the archive records " +
                hex32(e.crc32));
  return data;
}

std::span<const std::uint8_t> ZipArchive::read(std::string_view name) const {
  const ZipEntry* e = find(name);
  if (!e) throw Error(label_ + ": no entry '" + std::string(name) + "' in the zip archive");
  return read(*e);
}

}  // namespace odam::io
