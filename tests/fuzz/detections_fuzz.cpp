// read_detections: the detections file of `odam run --detections`.
#include "host/io/detections_file.h"
#include "tests/fuzz/harness.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = odam::fuzz::input_file(data, size, "dets.json");
  odam::fuzz::refuse_cleanly([&] { odam::io::read_detections(path); });
  return 0;
}
