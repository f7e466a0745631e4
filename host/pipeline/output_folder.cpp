#include "host/pipeline/output_folder.h"

#include <unistd.h>

#include <algorithm>
#include <ctime>

#include "host/core/error.h"
#include "host/io/interrupt_cleanup.h"

namespace odam::pipeline {
namespace fs = std::filesystem;
namespace {

bool all_digits(std::string_view s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
}

bool is_output(std::string_view name, std::span<const std::string_view> outputs) {
  return std::find(outputs.begin(), outputs.end(), name) != outputs.end();
}

// What an interrupted or killed earlier odam left in DIR of one of `outputs`: "<output>.tmp.<pid>".
bool stale_temporary(std::string_view name, std::span<const std::string_view> outputs) {
  const auto tmp = name.rfind(".tmp.");
  return tmp != std::string_view::npos && all_digits(name.substr(tmp + 5)) && is_output(name.substr(0, tmp), outputs);
}

std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  std::tm utc = {};
  gmtime_r(&t, &utc);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return buf;
}

}  // namespace

OutputFolder::OutputFolder(fs::path dir, std::span<const std::string_view> outputs)
    : outputs_(outputs.begin(), outputs.end()) {
  if (dir.empty()) throw Error("the output folder is an empty path, expected a folder to write into");
  dir_ = fs::absolute(dir).lexically_normal();
  if (!dir_.has_filename()) dir_ = dir_.parent_path();  // "out/"
  std::error_code ec;
  const fs::file_status status = fs::status(dir_, ec);
  if (fs::exists(status) && !fs::is_directory(status))
    throw Error(dir.string() + ": is a file, expected a folder for the outputs");
  // Beside DIR, not in it, so that the relative links map.html makes from it hold in DIR too.
  staging_ = dir_.parent_path() / ("." + dir_.filename().string() + ".odam-run." + std::to_string(::getpid()));
  fs::remove_all(staging_, ec);
  fs::create_directories(staging_, ec);
  if (ec) throw Error(dir.string() + ": cannot make the output folder: " + ec.message());
  cleanup_ = std::make_unique<io::RemoveOnInterrupt>(staging_);
  run_id_ = utc_now() + " pid " + std::to_string(::getpid());
}

OutputFolder::~OutputFolder() {
  if (committed_) return;
  std::error_code ec;
  fs::remove_all(staging_, ec);
}

void OutputFolder::commit() {
  const io::DeferInterrupts defer;
  const auto fail = [](const fs::path& p, const std::error_code& ec) {
    throw Error(p.string() + ": cannot replace it with this run's output: " + ec.message());
  };
  std::error_code ec;
  if (!fs::exists(dir_)) {
    fs::rename(staging_, dir_, ec);  // the whole set in one step
    if (ec) fail(dir_, ec);
  } else {
    // First what an earlier run left that this one does not write anew.
    for (const fs::directory_entry& e : fs::directory_iterator(dir_)) {
      const std::string name = e.path().filename().string();
      if (fs::exists(staging_ / name)) continue;
      if (is_output(name, outputs_) || stale_temporary(name, outputs_))
        if (fs::remove_all(e.path(), ec); ec) fail(e.path(), ec);
    }
    for (const fs::directory_entry& e : fs::directory_iterator(staging_)) {
      const fs::path target = dir_ / e.path().filename();
      if (fs::is_directory(target)) fs::remove_all(target, ec);  // rename cannot replace a full folder
      if (ec) fail(target, ec);
      fs::rename(e.path(), target, ec);
      if (ec) fail(target, ec);
    }
    fs::remove(staging_, ec);
  }
  cleanup_.reset();
  committed_ = true;
}

}  // namespace odam::pipeline
