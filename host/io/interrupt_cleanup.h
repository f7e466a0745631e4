#pragma once
// Temporaries removed when SIGINT or SIGTERM ends the process, so that an interrupted odam
// leaves no `*.tmp.<pid>` file or half-filled staging folder behind; the signal then ends the
// process as it would have. The handler makes only async-signal-safe calls (unlink, rmdir,
// open, getdents64) on paths copied when they were registered.
#include <filesystem>

namespace odam::io {

// Registers `path` (a file, or a folder at most three levels deep) for
// removal on SIGINT/SIGTERM while the guard lives. A path longer than 1023 bytes throws
// Error; beyond 64 paths registered at once (64 writer threads), a path is not registered.
class RemoveOnInterrupt {
 public:
  explicit RemoveOnInterrupt(const std::filesystem::path& path);
  ~RemoveOnInterrupt();
  RemoveOnInterrupt(const RemoveOnInterrupt&) = delete;
  RemoveOnInterrupt& operator=(const RemoveOnInterrupt&) = delete;

 private:
  int slot_;
};

// While one lives, SIGINT and SIGTERM wait, so that a sequence of renames that makes an output
// folder one consistent set is never cut in half; a signal that came meanwhile is raised when
// the last guard goes.
class DeferInterrupts {
 public:
  DeferInterrupts();
  ~DeferInterrupts();
  DeferInterrupts(const DeferInterrupts&) = delete;
  DeferInterrupts& operator=(const DeferInterrupts&) = delete;
};

}  // namespace odam::io
