// associator::parse_config on any text (in memory): YAML, or JSON when it starts with '{'.
#include "host/associator/config.h"
#include "tests/fuzz/harness.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  odam::fuzz::refuse_cleanly([&] {
    odam::associator::parse_config({reinterpret_cast<const char*>(data), size}, "associator.yaml");
  });
  return 0;
}
