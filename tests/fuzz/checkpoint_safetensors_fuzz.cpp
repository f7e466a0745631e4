// read_checkpoint on a .safetensors file (the extension picks the format).
#include "host/io/checkpoint.h"
#include "tests/fuzz/harness.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = odam::fuzz::input_file(data, size, "model.safetensors");
  odam::fuzz::refuse_cleanly([&] { odam::io::read_checkpoint(path); });
  return 0;
}
