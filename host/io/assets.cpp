#include "host/io/assets.h"

#include <cstdlib>
#include <vector>

#include "host/core/error.h"

namespace odam::io {

std::filesystem::path asset_path(const std::string& name) {
  std::vector<std::filesystem::path> dirs;
  if (const char* env = std::getenv("ODAM_ASSETS"); env && *env) {
    dirs.emplace_back(env);
  } else {
    dirs.emplace_back(ODAM_SOURCE_ASSETS);
    std::error_code ec;
    const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
    if (!ec) dirs.push_back(exe.parent_path().parent_path() / "share" / "odam" / "assets");
  }
  std::string searched;
  for (const auto& d : dirs) {
    if (std::filesystem::exists(d / name)) return d / name;
    searched += (searched.empty() ? "" : ", ") + d.string();
  }
  throw Error("asset '" + name + "' not found in " + searched + " (set ODAM_ASSETS to the folder holding it)");
}

}  // namespace odam::io
