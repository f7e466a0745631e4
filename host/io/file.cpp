#include "host/io/file.h"

#include <fstream>

#include "host/core/error.h"

namespace odam::io {

std::vector<std::uint8_t> read_file(const std::filesystem::path& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw Error(path.string() + ": is a directory, expected a file");
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) throw Error(path.string() + ": cannot open file");
  const std::streamoff size = in.tellg();
  if (size < 0) throw Error(path.string() + ": cannot determine the file size");
  std::vector<std::uint8_t> bytes(static_cast<std::size_t>(size));
  in.seekg(0);
  if (!in.read(reinterpret_cast<char*>(bytes.data()), size)) throw Error(path.string() + ": read failed");
  return bytes;
}

void check_output_file(const std::filesystem::path& path) {
  if (path.empty()) throw Error("an output file is an empty path, expected a file name");
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw Error(path.string() + ": is a folder, expected a file name");
  const std::filesystem::path folder = path.has_parent_path() ? path.parent_path() : ".";
  if (!std::filesystem::is_directory(folder, ec))
    throw Error(path.string() + ": its folder " + folder.string() + " does not exist");
}

void create_folder(const std::filesystem::path& path) {
  std::error_code ec;
  std::filesystem::create_directories(path, ec);
  if (ec || !std::filesystem::is_directory(path))
    throw Error(path.string() + ": cannot create the folder" + (ec ? ": " + ec.message() : ""));
}

}  // namespace odam::io
