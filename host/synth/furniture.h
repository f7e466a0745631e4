#pragma once
// The 8 object classes as meshes of several primitives, in the object's own frame: x is the
// direction it faces (its depth), y its width, z up; the footprint is centred on the origin and
// the object stands on z = 0. Every part lies inside the box [-sx/2, sx/2] x [-sy/2, sy/2] x
// [0, sz] and touches each of its faces, so that box is the object's tight amodal box.
#include <Eigen/Core>
#include <array>
#include <cstdint>

#include "host/synth/mesh.h"
#include "host/synth/primitives.h"
#include "host/synth/random.h"

namespace odam::synth {

// Plausible mean full sizes per class id (host/core/classes.h), x/y/z as above (docs/synth.md).
extern const std::array<Eigen::Vector3f, 8> kClassMeanSize;
// The per-class spreads of assets/scale_prior.json ("stddev"), x/y/z.
extern const std::array<Eigen::Vector3f, 8> kClassSizeStddev;

// A size around the class mean with the class spread, each axis truncated to +-2 stddev and to at
// least 40% of the mean.
Eigen::Vector3f sample_size(int class_id, Rng& rng);

// The object's mesh; the same (class, size, style_seed) gives the same mesh, which is how the
// members of a repetitive set are made identical.
Mesh build_furniture(int class_id, const Eigen::Vector3f& size, uint64_t style_seed);

// A board material for the builders: grained wood with probability `wood_chance`, else paint.
Surface wood_or_paint(Mesh& m, Rng& rng, double wood_chance);

// The builders, one per class (furniture_*.cpp).
Mesh build_display(const Eigen::Vector3f& size, Rng& rng);
Mesh build_table(const Eigen::Vector3f& size, Rng& rng);
Mesh build_bathtub(const Eigen::Vector3f& size, Rng& rng);
Mesh build_trashbin(const Eigen::Vector3f& size, Rng& rng);
Mesh build_sofa(const Eigen::Vector3f& size, Rng& rng);
Mesh build_chair(const Eigen::Vector3f& size, Rng& rng);
Mesh build_cabinet(const Eigen::Vector3f& size, Rng& rng);
Mesh build_bookshelf(const Eigen::Vector3f& size, Rng& rng);

}  // namespace odam::synth
