#pragma once
// Where the bundled files (assets/: default models, the class scale prior, the sample sequence)
// are found: $ODAM_ASSETS when set, else the source tree's assets/ the binary was built from,
// else <exe>/../share/odam/assets for an installed binary.
#include <filesystem>
#include <string>

namespace odam::io {

// Throws Error naming the file and the folders searched when it is in none of them.
std::filesystem::path asset_path(const std::string& name);

}  // namespace odam::io
