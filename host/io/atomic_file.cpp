#include "host/io/atomic_file.h"

#include <unistd.h>

#include <fstream>
#include <string>
#include <system_error>

#include "host/core/error.h"
#include "host/io/interrupt_cleanup.h"

namespace odam::io {

void write_file_atomically(const std::filesystem::path& path, std::string_view contents) {
  // The process id keeps two writers of the same file from sharing a temporary.
  std::filesystem::path tmp = path;
  tmp += ".tmp." + std::to_string(::getpid());
  const RemoveOnInterrupt cleanup(tmp);
  {
    std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
    if (!f) throw Error(path.string() + ": cannot create " + tmp.string());
    f.write(contents.data(), std::streamsize(contents.size()));
    f.close();
    if (!f) {
      std::error_code ignored;
      std::filesystem::remove(tmp, ignored);
      throw Error(path.string() + ": write failed");
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    const std::string why = ec.message();
    std::filesystem::remove(tmp, ec);
    throw Error(path.string() + ": cannot rename " + tmp.string() + " to it: " + why);
  }
}

}  // namespace odam::io
