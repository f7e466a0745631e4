#pragma once
// SPIR-V compiled from shaders/ at build time and linked into the binary (see
// cmake/EmbedShaders.cmake). Nothing is read from disk at run time.
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>

namespace odam::rt {

struct EmbeddedShader {
  const char* name;
  const uint32_t* words;
  size_t word_count;
};

std::span<const EmbeddedShader> embedded_shaders();

// The variant called `name`; throws Error if the build did not embed it.
const EmbeddedShader& find_shader(std::string_view name);

// A hash of every embedded SPIR-V word, so a cache written by another build is recognisable.
uint64_t embedded_shaders_hash();

}  // namespace odam::rt
