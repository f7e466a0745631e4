// backend::read_fit_input: OBS.json, the input of `odam fit`.
#include "host/backend/observations_file.h"
#include "tests/fuzz/harness.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = odam::fuzz::input_file(data, size, "obs.json");
  odam::fuzz::refuse_cleanly([&] { odam::backend::read_fit_input(path); });
  return 0;
}
