#pragma once
// Where the camera may go in a generated room, and what it looks at.
#include "host/synth/layout.h"
#include "host/synth/trajectory.h"

namespace odam::synth {

ScanArea room_scan_area(const RoomLayout& room, uint64_t seed);

}  // namespace odam::synth
