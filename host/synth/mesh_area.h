#pragma once
// Where the camera may go inside a scanned mesh: over its floor, clear of everything standing on
// it, found on a 10 cm grid of the floor plan.
#include "host/synth/mesh.h"
#include "host/synth/trajectory.h"

namespace odam::synth {

ScanArea mesh_scan_area(const Mesh& mesh, uint64_t seed);

}  // namespace odam::synth
