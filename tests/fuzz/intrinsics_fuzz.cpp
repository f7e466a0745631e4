// io::read_intrinsics: intrinsic_color.txt, 4x4 or 3x3.
#include "host/io/intrinsics.h"
#include "tests/fuzz/harness.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = odam::fuzz::input_file(data, size, "intrinsic_color.txt");
  odam::fuzz::refuse_cleanly([&] { odam::io::read_intrinsics(path); });
  return 0;
}
