#pragma once
// A small strict reader for the zip archives torch.save writes: entries are stored
// (uncompressed), so an entry's bytes are a view into the file. Zip64 end-of-central-directory
// records and zip64 extra fields are understood. Every offset and length is checked against
// the file before it is used, and each entry's CRC-32 is verified when it is read.
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace odam::io {

struct ZipEntry {
  std::string name;
  std::uint16_t flags = 0;
  std::uint16_t method = 0;  // 0 = stored; anything else is refused by ZipArchive::read
  std::uint32_t crc32 = 0;
  std::uint64_t size = 0;         // uncompressed
  std::uint64_t stored_size = 0;  // as stored in the archive
  std::uint64_t data_offset = 0;  // of the entry's bytes in the archive
};

class ZipArchive {
 public:
  // Reads the whole file; throws Error naming it if it is not a well-formed zip archive.
  static ZipArchive open(const std::filesystem::path& path);
  // Parses an archive already in memory; `label` names it in error messages.
  ZipArchive(std::vector<std::uint8_t> bytes, std::string label);

  const std::string& label() const { return label_; }
  // In central-directory order.
  const std::vector<ZipEntry>& entries() const { return entries_; }
  // nullptr when there is no entry of that name.
  const ZipEntry* find(std::string_view name) const;
  // The entry's bytes after checking its CRC-32; throws for compressed or encrypted entries.
  std::span<const std::uint8_t> read(const ZipEntry& entry) const;
  // As above; throws naming the entry when it does not exist.
  std::span<const std::uint8_t> read(std::string_view name) const;

 private:
  std::vector<std::uint8_t> bytes_;
  std::string label_;
  std::vector<ZipEntry> entries_;
  std::unordered_map<std::string, std::size_t> index_;
};

// CRC-32 (IEEE 802.3, as zip uses it).
std::uint32_t crc32(std::span<const std::uint8_t> bytes, std::uint32_t crc = 0);

}  // namespace odam::io
