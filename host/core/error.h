#pragma once
// odam's one exception type: everything odam reports (bad input, a failed Vulkan call) is an
// Error whose what() is one line naming the thing and what was expected; the CLI prints it and
// exits 2. It is the runtime's type, which knows nothing of ODAM, under the project's name.
#include "runtime/error.h"

namespace odam {

using Error = rt::Error;

}  // namespace odam
