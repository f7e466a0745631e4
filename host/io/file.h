#pragma once
// Whole-file reads for the readers under io/.
#include <cstdint>
#include <filesystem>
#include <vector>

namespace odam::io {

// The bytes of `path`; throws Error naming the file if it cannot be read.
std::vector<std::uint8_t> read_file(const std::filesystem::path& path);

}  // namespace odam::io
