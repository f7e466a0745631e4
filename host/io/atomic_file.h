#pragma once
// Output files appear whole or not at all: written to `<path>.tmp.<pid>`, then renamed over
// `path`, so a crash or a full disk never leaves a half-written map or result.
#include <filesystem>
#include <string_view>

namespace odam::io {

// Throws Error naming `path` when the file cannot be written or moved into place.
void write_file_atomically(const std::filesystem::path& path, std::string_view contents);

}  // namespace odam::io
