// ZipArchive on any bytes (in memory), reading every entry it lists (the CRC-32 check).
#include "host/io/zip_archive.h"
#include "tests/fuzz/harness.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  odam::fuzz::refuse_cleanly([&] {
    const odam::io::ZipArchive zip(std::vector<std::uint8_t>(data, data + size), "archive.zip");
    for (const auto& entry : zip.entries()) zip.read(entry);
  });
  return 0;
}
