#pragma once
// A generated room as a scanner would have captured it (docs/synth.md, "Scan-style rooms"): the
// lit surfaces sampled into vertex colours (the lighting baked in, textures blurred to the vertex
// spacing), decimated by vertex clustering, the vertices jittered, surfaces facing down left out
// (ceilings and the undersides of furniture, which a hand-held scan rarely sees) and holes cut.
// The result is what a user's PLY holds, so it renders through the same unlit --mesh path.
#include <cstdint>

#include "host/io/ply_file.h"
#include "host/synth/scene.h"

namespace odam::synth {

struct ScanStyle {
  float sample_spacing = 0.02f;  // metres between the points the lighting is sampled at
  float cell = 0.035f;           // vertex-clustering grid (metres): the scan's resolution
  float jitter = 0.005f;         // standard deviation of each vertex's displacement (metres)
  float holes_per_m2 = 0.5f;     // holes per square metre of surface
  float hole_radius_min = 0.06f, hole_radius_max = 0.25f;
  float facing_down = -0.7f;  // surfaces whose normal's z is below this are left out
};

// The scan of `scene` (its mesh lit by its lighting): vertex positions, sRGB colours rounded to
// 8 bits as a PLY stores them, and per-vertex instance labels (0 = background). Depends only on
// the scene, the style and the seed.
io::PlyMesh bake_scan(const Scene& scene, const ScanStyle& style, uint64_t seed);

}  // namespace odam::synth
