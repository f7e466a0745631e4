#pragma once
// Writing a JSON document to a file, atomically (host/io/atomic_file.h), with a final newline.
#include <filesystem>

#include <nlohmann/json_fwd.hpp>

namespace odam::io {

// Throws Error naming the file when it cannot be written.
void write_json_file(const std::filesystem::path& path, const nlohmann::json& j);

}  // namespace odam::io
