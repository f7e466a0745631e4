#include "tools/odam/cli.h"
namespace odam::cli {
int cmd_demo(const std::vector<std::string>&) { return kExitFailure; }
}
