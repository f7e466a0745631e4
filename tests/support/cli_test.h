#pragma once
// End-to-end tests of the odam executable (ODAM_CLI, its path, is defined for the host tests by
// tests/host/CMakeLists.txt): run it in a scratch directory and keep what it printed.
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>

#include <cstdlib>
#include <string>
#include <vector>

#include "tests/support/scratch_dir.h"

extern char** environ;

namespace odam::test {

class CliTest : public ScratchDirTest {
 protected:
  // Runs `odam ARGS`, keeping stdout in `out` and stderr in `err`; returns the exit code.
  int odam(const std::string& args) {
    const std::string cmd =
        std::string(ODAM_CLI) + " " + args + " >" + (dir() / "stdout").string() + " 2>" + (dir() / "stderr").string();
    const int status = std::system(cmd.c_str());
    out = read("stdout");
    err = read("stderr");
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  // Starts `odam ARGS` without waiting for it, stderr into dir()/stderr; returns its pid, or -1.
  pid_t spawn_odam(const std::vector<std::string>& args) {
    std::vector<std::string> all = {ODAM_CLI};
    all.insert(all.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (auto& a : all) argv.push_back(a.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t files;
    posix_spawn_file_actions_init(&files);
    posix_spawn_file_actions_addopen(&files, 2, (dir() / "stderr").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    pid_t pid = -1;
    if (posix_spawn(&pid, ODAM_CLI, &files, nullptr, argv.data(), environ) != 0) pid = -1;
    posix_spawn_file_actions_destroy(&files);
    return pid;
  }
  std::string out, err;
};

}  // namespace odam::test
