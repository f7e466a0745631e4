// eval::read_predictions: the map.json that `odam eval` scores.
#include "host/eval/files.h"
#include "tests/fuzz/harness.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = odam::fuzz::input_file(data, size, "map.json");
  odam::fuzz::refuse_cleanly([&] { odam::eval::read_predictions(path); });
  return 0;
}
