#include "host/io/json_file.h"

#include <nlohmann/json.hpp>

#include "host/io/atomic_file.h"

namespace odam::io {

void write_json_file(const std::filesystem::path& path, const nlohmann::json& j) {
  write_file_atomically(path, j.dump() + "\n");
}

}  // namespace odam::io
