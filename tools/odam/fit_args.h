#pragma once
// The back-end options that `odam fit`, `odam run` and `odam ablate` share: --representation,
// --prior, --loss, --box-sigma, --anchor and --anchor-size-rel (docs/backend.md).
#include "host/backend/fit_options.h"
#include "tools/odam/cli.h"

namespace odam::cli {

// `defaults`, overridden by whichever of those options are given.
backend::FitOptions fit_options(const Args& a, backend::FitOptions defaults = {});

}  // namespace odam::cli
