// read_checkpoint on a .pth (a torch.save zip archive holding a pickle), every tensor materialised.
#include "host/io/checkpoint.h"
#include "tests/fuzz/harness.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = odam::fuzz::input_file(data, size, "model.pth");
  odam::fuzz::refuse_cleanly([&] { odam::io::read_checkpoint(path); });
  return 0;
}
