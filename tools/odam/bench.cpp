#include "tools/odam/cli.h"
namespace odam::cli {
int cmd_bench(const std::vector<std::string>&) { return kExitFailure; }
}
