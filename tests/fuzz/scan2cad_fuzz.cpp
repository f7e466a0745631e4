// io::read_scan2cad: Scan2CAD's full_annotations.json, for the scene the seeds hold
// (tests/fuzz/make_seeds.cpp), with both box centres.
#include "host/io/scan2cad.h"
#include "tests/fuzz/harness.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = odam::fuzz::input_file(data, size, "full_annotations.json");
  for (const bool model_center : {false, true})
    odam::fuzz::refuse_cleanly([&] { odam::io::read_scan2cad(path, "scene0000_00", {.model_center = model_center}); });
  return 0;
}
