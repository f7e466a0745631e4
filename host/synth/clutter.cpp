#include "host/synth/clutter.h"

#include <algorithm>

#include "host/synth/palette.h"
#include "host/synth/primitives.h"

namespace odam::synth {
namespace {

using V = Eigen::Vector3f;

Mesh plant(const V& s, Rng& rng) {
  Mesh m;
  const Surface pot = make_surface(m, rng.chance(0.5) ? srgb(170, 90, 60) : paint_colour(rng));
  const Surface soil = make_surface(m, srgb(50, 35, 25));
  const Surface leaves = make_surface(m, vary(srgb(60, 110, 50), rng, 0.3f), Pattern::Fabric);
  const float r = std::min(s.x(), s.y()) / 2, pot_h = std::min(0.35f, s.z() * 0.35f);
  add_cylinder(m, r * 0.7f, pot_h, pot, Eigen::Isometry3f::Identity(), 14);
  add_cylinder(m, r * 0.65f, 0.005f, soil, at(0, 0, pot_h), 14);
  const int blobs = rng.integer(3, 6);
  for (int i = 0; i < blobs; ++i) {
    const float z = pot_h + (s.z() - pot_h) * float(rng.uniform(0.3, 0.75));
    const float b = r * float(rng.uniform(0.45, 0.8));
    add_superquadric(m, V(b, b, std::min(b * 1.3f, s.z() - z)), 0.8f, 0.8f, leaves,
                     at(float(rng.uniform(-0.3, 0.3)) * r, float(rng.uniform(-0.3, 0.3)) * r, z), 6, 10);
  }
  return m;
}

Mesh floor_lamp(const V& s, Rng& rng) {
  Mesh m;
  const Surface metal = make_surface(m, metal_colour(rng));
  const Surface shade = make_surface(m, vary(srgb(235, 225, 200), rng, 0.1f), Pattern::Emissive);
  const float r = std::min(s.x(), s.y()) / 2;
  add_cylinder(m, r * 0.6f, 0.02f, metal, Eigen::Isometry3f::Identity(), 16);
  add_cylinder(m, 0.012f, s.z() - 0.3f, metal, at(0, 0, 0.02f), 8);
  add_superquadric(m, V(r, r, 0.15f), 0.1f, 1.f, shade, at(0, 0, s.z() - 0.15f), 4, 16);
  return m;
}

Mesh rug(const V& s, Rng& rng) {
  Mesh m;
  const Surface cloth = make_surface(m, bright_colour(rng) * 0.8f, Pattern::Carpet);
  const Surface border = make_surface(m, vary(cloth.colour, rng, 0.5f), Pattern::Carpet);
  const float b = 0.08f;
  add_box(m, V(-s.x() / 2, -s.y() / 2, 0), V(s.x() / 2, s.y() / 2, s.z() * 0.5f), border);
  add_box(m, V(-s.x() / 2 + b, -s.y() / 2 + b, 0), V(s.x() / 2 - b, s.y() / 2 - b, s.z()), cloth);
  return m;
}

Mesh picture(const V& s, Rng& rng) {
  Mesh m;
  const Surface frame = make_surface(m, rng.chance(0.5) ? wood_colour(rng) : metal_colour(rng));
  const Surface art = make_surface(m, bright_colour(rng), Pattern::Plaster);
  add_box(m, V(-s.x() / 2, -s.y() / 2, 0), V(s.x() / 2 - 0.003f, s.y() / 2, s.z()), frame);
  add_box(m, V(s.x() / 2 - 0.003f, -s.y() / 2 + 0.03f, 0.03f), V(s.x() / 2, s.y() / 2 - 0.03f, s.z() - 0.03f), art);
  return m;
}

Mesh door(const V& s, Rng& rng) {
  Mesh m;
  const Surface leaf = rng.chance(0.6) ? make_surface(m, wood_colour(rng), Pattern::Wood, 0.4f)
                                       : make_surface(m, paint_colour(rng));
  const Surface trim = make_surface(m, paint_colour(rng));
  const Surface handle = make_surface(m, metal_colour(rng));
  const float t = 0.05f;
  add_box(m, V(-s.x() / 2, -s.y() / 2 - t, 0), V(s.x() / 2, s.y() / 2 + t, s.z() + t), trim);
  add_box(m, V(s.x() / 2, -s.y() / 2, 0), V(s.x() / 2 + 0.005f, s.y() / 2, s.z()), leaf);
  add_box(m, V(s.x() / 2 + 0.005f, s.y() / 2 - 0.1f, 0.98f), V(s.x() / 2 + 0.06f, s.y() / 2 - 0.06f, 1.02f), handle);
  return m;
}

Mesh window(const V& s, Rng& rng) {
  Mesh m;
  const Surface frame = make_surface(m, rng.chance(0.7) ? srgb(240, 240, 240) : wood_colour(rng));
  const Surface sky = make_surface(m, vary(srgb(215, 230, 245), rng, 0.1f), Pattern::Emissive);
  const float f = 0.05f;
  add_box(m, V(-s.x() / 2, -s.y() / 2, 0), V(s.x() / 2, s.y() / 2, s.z()), frame);
  add_box(m, V(s.x() / 2, -s.y() / 2 + f, f), V(s.x() / 2 + 0.003f, s.y() / 2 - f, s.z() - f), sky);
  add_box(m, V(s.x() / 2, -f / 3, f), V(s.x() / 2 + 0.01f, f / 3, s.z() - f), frame);  // the mullion
  return m;
}

}  // namespace

Mesh build_clutter(const Clutter& item) {
  Rng rng(item.style);
  switch (item.kind) {
    case ClutterKind::Plant: return plant(item.size, rng);
    case ClutterKind::FloorLamp: return floor_lamp(item.size, rng);
    case ClutterKind::Rug: return rug(item.size, rng);
    case ClutterKind::Picture: return picture(item.size, rng);
    case ClutterKind::Door: return door(item.size, rng);
    case ClutterKind::Window: return window(item.size, rng);
  }
  return {};
}

}  // namespace odam::synth
