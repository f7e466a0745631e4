// io::read_matrix_rows: a pose (pose/<i>.txt) or axis alignment, a 4x4 matrix as text.
#include "host/io/matrix_text.h"
#include "tests/fuzz/harness.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = odam::fuzz::input_file(data, size, "pose.txt");
  odam::fuzz::refuse_cleanly([&] { odam::io::read_matrix_rows(path); });
  return 0;
}
