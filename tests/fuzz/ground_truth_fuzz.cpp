// eval::read_ground_truth: GT.json of `odam eval`.
#include "host/eval/files.h"
#include "tests/fuzz/harness.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = odam::fuzz::input_file(data, size, "GT.json");
  odam::fuzz::refuse_cleanly([&] { odam::eval::read_ground_truth(path); });
  return 0;
}
