#pragma once
// Whole-file reads for the readers under io/, and the folders the writers need.
#include <cstdint>
#include <filesystem>
#include <vector>

namespace odam::io {

// The bytes of `path`; throws Error naming the file if it cannot be read.
std::vector<std::uint8_t> read_file(const std::filesystem::path& path);

// Throws Error naming `path` unless a file can be written there: not empty, not a folder, in a
// folder that exists. Checked before the work whose result the file holds.
void check_output_file(const std::filesystem::path& path);

// Creates `path` and its parents unless they exist; throws Error naming it when that fails (a
// file on the way, no permission).
void create_folder(const std::filesystem::path& path);

}  // namespace odam::io
