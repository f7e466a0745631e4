#pragma once
// IEEE binary16 <-> binary32 conversion on the host (round to nearest even), for fp16 storage.
#include <cstdint>

namespace odam::rt {
uint16_t float_to_half(float f);
float half_to_float(uint16_t h);
}  // namespace odam::rt
