#pragma once
// The odam processes odam batch runs, one per scene: this executable again with another verb,
// its stdout and stderr into a log file. A child gets SIGTERM when the batch ends for any reason
// (Linux's parent-death signal), so that a batch killed by SIGINT, SIGTERM or even SIGKILL leaves
// no scene running; odam run then removes its staging folder as on any interrupt.
#include <sys/types.h>

#include <filesystem>
#include <string>
#include <vector>

namespace odam::cli {

// Starts `odam ARGS` (argv[0] is this executable). Throws Error naming `log` when it cannot be
// opened, or the fork fails.
pid_t start_odam(const std::vector<std::string>& args, const std::filesystem::path& log);

struct Finished {
  pid_t pid = -1;
  int exit_code = 0;  // its exit status, or 128 + the signal that ended it
};
// Waits for any child to end.
Finished wait_for_child();

// The last non-empty line of a log, at most 300 characters: why a scene failed.
std::string last_line(const std::filesystem::path& log);

}  // namespace odam::cli
