// Bathtubs and trash bins.
#include <algorithm>

#include "host/synth/furniture.h"
#include "host/synth/palette.h"
#include "host/synth/primitives.h"

namespace odam::synth {

using V = Eigen::Vector3f;

Mesh build_bathtub(const Eigen::Vector3f& size, Rng& rng) {
  Mesh m;
  const float hx = size.x() / 2, hy = size.y() / 2, top = size.z();
  const Eigen::Vector3f enamel = rng.chance(0.8) ? srgb(240, 240, 236) : paint_colour(rng);
  const Surface shell = make_surface(m, enamel);
  const Surface basin = make_surface(m, enamel * 0.55f);
  const float rim = float(rng.uniform(0.05, 0.1));
  // The rim stays 3 mm below the top, under the opening, so the two never share a depth.
  const float rim_top = top - 0.003f;
  if (rng.chance(0.6)) {
    // Built in: a boxy tub down to the floor.
    add_superquadric(m, V(hx, hy, rim_top / 2), 0.1f, 0.12f, shell, at(0, 0, rim_top / 2), 6, 24);
  } else {
    // Free standing: a rounded tub on four feet.
    const float foot = 0.08f;
    add_superquadric(m, V(hx, hy, (rim_top - foot) / 2), 0.15f, 0.45f, shell, at(0, 0, (rim_top + foot) / 2), 8, 28);
    const Surface feet = make_surface(m, rng.chance(0.5) ? metal_colour(rng) : enamel);
    for (int i = 0; i < 4; ++i) {
      const float x = (i & 1 ? 0.55f : -0.55f) * hx, y = (i & 2 ? 0.7f : -0.7f) * hy;
      add_superquadric(m, V(0.04f, 0.04f, foot / 2 + 0.01f), 0.6f, 1.f, feet, at(x, y, foot / 2 + 0.01f), 5, 8);
    }
  }
  // The inside, seen from above as a darker, rounded opening inset by the rim.
  add_superquadric(m, V(hx - rim, hy - rim, 0.003f), 0.2f, 0.4f, basin, at(0, 0, top - 0.003f), 4, 28);
  return m;
}

Mesh build_trashbin(const Eigen::Vector3f& size, Rng& rng) {
  Mesh m;
  const float hx = size.x() / 2, hy = size.y() / 2, top = size.z();
  const Eigen::Vector3f colour = rng.chance(0.5) ? metal_colour(rng) : bright_colour(rng);
  const Surface body = make_surface(m, colour);
  const float e2 = rng.chance(0.5) ? 1.f : float(rng.uniform(0.15, 0.4));  // round or square-ish
  const bool lid = rng.chance(0.4);
  const float wall = lid ? 0.96f : 1.f, body_top = lid ? top : top - 0.003f;
  add_superquadric(m, V(hx * wall, hy * wall, body_top / 2), 0.08f, e2, body, at(0, 0, body_top / 2), 6, 24);
  if (lid) {
    const Surface cap = make_surface(m, rng.chance(0.5) ? colour * 0.7f : metal_colour(rng));
    add_superquadric(m, V(hx, hy, 0.015f), 0.3f, e2, cap, at(0, 0, top - 0.015f), 4, 24);
  } else {
    const Surface inside = make_surface(m, colour * 0.25f);
    add_superquadric(m, V(hx * 0.92f, hy * 0.92f, 0.003f), 0.2f, e2, inside, at(0, 0, top - 0.003f), 4, 24);
  }
  return m;
}

}  // namespace odam::synth
