// backend::read_map: map.json read back in full for `odam view`.
#include "host/backend/map_reader.h"
#include "tests/fuzz/harness.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = odam::fuzz::input_file(data, size, "map.json");
  odam::fuzz::refuse_cleanly([&] { odam::backend::read_map(path); });
  return 0;
}
