#pragma once
// Meshes of the background clutter (layout.h), in the item's own frame as for furniture.
#include "host/synth/layout.h"
#include "host/synth/mesh.h"

namespace odam::synth {

Mesh build_clutter(const Clutter& item);

}  // namespace odam::synth
