#pragma once
// What every fuzz target shares (tests/fuzz, docs/reliability.md "Fuzzing"): the input as a file
// for the readers that take a path, and the one outcome besides success that is not a finding.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <system_error>

#include "host/core/error.h"

namespace odam::fuzz {

// A directory of this process's own (in /dev/shm when there is one: an input is written per
// execution), removed when the fuzzer exits.
class ScratchDir {
 public:
  ScratchDir() {
    const char* tmp = std::getenv("TMPDIR");
    const std::filesystem::path base = std::filesystem::is_directory("/dev/shm") ? "/dev/shm" : tmp ? tmp : "/tmp";
    path_ = base / ("odam_fuzz_" + std::to_string(::getpid()));
    std::filesystem::create_directories(path_);
  }
  ~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

// The input written to `name` in the scratch directory; the name's extension is what some readers
// go by (.safetensors).
inline std::filesystem::path input_file(const std::uint8_t* data, std::size_t size, const char* name) {
  static const ScratchDir dir;
  const std::filesystem::path path = dir.path() / name;
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f || std::fwrite(data, 1, size, f) != size || std::fclose(f) != 0) {
    std::perror(path.c_str());
    std::abort();  // not the reader's fault, but the run must not go on without its input
  }
  return path;
}

// Runs `read`. An odam::Error is the reader refusing the input with the one-line message the CLI
// prints, which is what it must do with a malformed file; anything else escaping (another
// exception, a crash, a sanitizer report) is a finding that libFuzzer reports.
template <class Read>
void refuse_cleanly(Read&& read) {
  try {
    read();
  } catch (const Error&) {
  }
}

}  // namespace odam::fuzz
