#pragma once
// End-to-end tests of the odam executable (ODAM_CLI, its path, is defined for the host tests by
// tests/host/CMakeLists.txt): run it in a scratch directory and keep what it printed.
#include <sys/wait.h>

#include <cstdlib>
#include <string>

#include "tests/support/scratch_dir.h"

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
  std::string out, err;
};

}  // namespace odam::test
