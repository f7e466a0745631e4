#include "runtime/shaders.h"

#include <string>

#include "runtime/error.h"

namespace odam::rt {

const EmbeddedShader& find_shader(std::string_view name) {
  for (const auto& s : embedded_shaders())
    if (name == s.name) return s;
  throw Error("shader variant '" + std::string(name) + "' is not embedded in this build");
}

uint64_t embedded_shaders_hash() {
  static const uint64_t h = [] {
    uint64_t v = 1469598103934665603ull;
    for (const auto& s : embedded_shaders())
      for (size_t i = 0; i < s.word_count; ++i) v = (v ^ s.words[i]) * 1099511628211ull;
    return v;
  }();
  return h;
}

}  // namespace odam::rt
