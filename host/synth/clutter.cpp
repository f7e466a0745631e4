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
  const Surface leaf =
      rng.chance(0.6) ? make_surface(m, wood_colour(rng), Pattern::Wood, 0.4f) : make_surface(m, paint_colour(rng));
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

// Something on a table: a stack of books, a cup, a box, a bowl or an open laptop.
Mesh table_item(const V& s, Rng& rng) {
  Mesh m;
  switch (rng.integer(0, 4)) {
    case 0: {
      const Surface books = make_surface(m, V(1, 1, 1));
      float z = 0;
      for (int i = 0, n = rng.integer(1, 4); i < n && z < s.z(); ++i) {
        Surface cover = books;
        cover.colour = bright_colour(rng);
        const float h = float(rng.uniform(0.015, 0.05));
        const float shrink = float(rng.uniform(0.75, 1.0));
        add_box(m, V(-s.x() / 2 * shrink, -s.y() / 2 * shrink, z), V(s.x() / 2 * shrink, s.y() / 2 * shrink, z + h),
                cover);
        z += h;
      }
      break;
    }
    case 1:
      add_cylinder(m, std::min({s.x(), s.y(), 0.12f}) / 2, std::min(s.z(), 0.2f) + 0.05f,
                   make_surface(m, rng.chance(0.5) ? paint_colour(rng) : bright_colour(rng)),
                   Eigen::Isometry3f::Identity(), 12);
      break;
    case 2:
      add_box(m, -V(s.x(), s.y(), 0) / 2, V(s.x(), s.y(), 2 * s.z()) / 2,
              make_surface(m, rng.chance(0.5) ? srgb(180, 140, 95) : bright_colour(rng)));
      break;
    case 3:
      add_superquadric(m, V(s.x(), s.y(), std::min(s.z(), 0.08f)) / 2, 0.6f, 1.f, make_surface(m, paint_colour(rng)),
                       at(0, 0, std::min(s.z(), 0.08f) / 2), 6, 14);
      break;
    default: {
      // A laptop: a thin base and its lid tilted back by about 110 degrees.
      const Surface shell = make_surface(m, metal_colour(rng));
      const float w = std::max(s.y(), 0.28f), d = std::max(s.x(), 0.2f);
      add_box(m, V(-d / 2, -w / 2, 0), V(d / 2, w / 2, 0.015f), shell);
      const Eigen::Isometry3f hinge = at(-d / 2, 0, 0.015f) * Eigen::AngleAxisf(-0.35f, V::UnitY());
      add_box(m, V(-0.008f, -w / 2, 0), V(0, w / 2, d), shell, hinge);
      add_box(m, V(0, -w / 2 + 0.01f, 0.01f), V(0.001f, w / 2 - 0.01f, d - 0.01f),
              make_surface(m, rng.chance(0.5) ? srgb(15, 18, 25) : bright_colour(rng), Pattern::Emissive), hinge);
    }
  }
  return m;
}

// Cardboard boxes on the floor: one, or a smaller one stacked on a larger, slightly turned.
Mesh carton(const V& s, Rng& rng) {
  Mesh m;
  const Surface card = make_surface(m, rng.chance(0.7) ? srgb(175, 135, 90) : paint_colour(rng));
  const bool stacked = rng.chance(0.4);
  const float h = stacked ? s.z() * float(rng.uniform(0.5, 0.65)) : s.z();
  add_box(m, -V(s.x(), s.y(), 0) / 2, V(s.x() / 2, s.y() / 2, h), card);
  if (stacked) {
    const float k = float(rng.uniform(0.6, 0.85));
    const Eigen::Isometry3f turn = at(0, 0, h) * Eigen::AngleAxisf(float(rng.uniform(-0.4, 0.4)), V::UnitZ());
    add_box(m, -V(k * s.x(), k * s.y(), 0) / 2, V(k * s.x() / 2, k * s.y() / 2, s.z() - h), card, turn);
  }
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
    case ClutterKind::TableItem: return table_item(item.size, rng);
    case ClutterKind::Carton: return carton(item.size, rng);
  }
  return {};
}

}  // namespace odam::synth
