#include "host/io/interrupt_cleanup.h"

#include <dirent.h>
#include <fcntl.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <mutex>

#include "host/core/error.h"

namespace odam::io {
namespace {

constexpr int kSlots = 64;
constexpr std::size_t kPathMax = 1024;

struct Slot {
  std::atomic<bool> taken{false};
  std::atomic<bool> ready{false};  // path holds a registered path
  char path[kPathMax] = {};
};
Slot slots[kSlots];
std::atomic<int> deferred{0};  // live DeferInterrupts guards
std::atomic<int> pending{0};   // a signal that came while deferred

// Removes `path`: a file, or a folder holding files and folders of files (depth levels below).
// Entries are unlinked while the folder is read, so it is read again until rmdir succeeds.
void remove_tree(const char* path, int depth) {
  if (::unlink(path) == 0 || errno == ENOENT) return;
  const int fd = ::open(path, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  alignas(8) char buf[2048];
  for (int pass = 0; pass < 4 && ::rmdir(path) != 0; ++pass) {
    ::lseek(fd, 0, SEEK_SET);
    for (long n; (n = ::syscall(SYS_getdents64, fd, buf, sizeof buf)) > 0;) {
      for (long at = 0; at < n;) {
        const auto* d = reinterpret_cast<const struct dirent64*>(buf + at);
        at += d->d_reclen;
        const char* name = d->d_name;
        if (name[0] == '.' && (name[1] == 0 || (name[1] == '.' && name[2] == 0))) continue;
        if (::unlinkat(fd, name, 0) == 0 || depth == 0) continue;
        char child[kPathMax];
        const std::size_t a = std::strlen(path), b = std::strlen(name);
        if (a + 1 + b >= kPathMax) continue;
        std::memcpy(child, path, a);
        child[a] = '/';
        std::memcpy(child + a + 1, name, b + 1);
        remove_tree(child, depth - 1);
      }
    }
  }
  ::close(fd);
}

void on_signal(int sig) {
  if (deferred.load() > 0) {
    pending.store(sig);
    return;
  }
  for (Slot& s : slots)
    if (s.ready.load()) remove_tree(s.path, 3);
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}

void install_handler() {
  static std::once_flag once;
  std::call_once(once, [] {
    for (const int sig : {SIGINT, SIGTERM}) {
      struct sigaction old = {};
      sigaction(sig, nullptr, &old);
      if (old.sa_handler == SIG_IGN) continue;  // e.g. started with nohup: stay ignored
      struct sigaction act = {};
      act.sa_handler = on_signal;
      sigemptyset(&act.sa_mask);
      sigaction(sig, &act, nullptr);
    }
  });
}

}  // namespace

RemoveOnInterrupt::RemoveOnInterrupt(const std::filesystem::path& path) : slot_(-1) {
  const std::string p = std::filesystem::absolute(path).string();
  if (p.size() >= kPathMax) throw Error(p + ": path too long to remove on interrupt");
  install_handler();
  for (int i = 0; i < kSlots && slot_ < 0; ++i) {
    bool expected = false;
    if (slots[i].taken.compare_exchange_strong(expected, true)) slot_ = i;
  }
  if (slot_ < 0) return;  // 64 writers at once: this one's temporary is not cleaned up
  std::memcpy(slots[slot_].path, p.c_str(), p.size() + 1);
  slots[slot_].ready.store(true);
}

RemoveOnInterrupt::~RemoveOnInterrupt() {
  if (slot_ < 0) return;
  slots[slot_].ready.store(false);
  slots[slot_].taken.store(false);
}

DeferInterrupts::DeferInterrupts() { deferred.fetch_add(1); }

DeferInterrupts::~DeferInterrupts() {
  if (deferred.fetch_sub(1) == 1)
    if (const int sig = pending.exchange(0)) std::raise(sig);
}

}  // namespace odam::io
