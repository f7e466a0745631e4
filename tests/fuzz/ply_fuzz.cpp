// io::read_ply: meshes, ascii or binary.
#include "host/io/ply_file.h"
#include "tests/fuzz/harness.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = odam::fuzz::input_file(data, size, "mesh.ply");
  odam::fuzz::refuse_cleanly([&] { odam::io::read_ply(path); });
  return 0;
}
