// pickle::load on any bytes (in memory), as the checkpoint reader calls it on <archive>/data.pkl.
#include "host/io/pickle.h"
#include "tests/fuzz/harness.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  odam::fuzz::refuse_cleanly([&] { odam::io::pickle::load({data, size}, "data.pkl"); });
  return 0;
}
