// Tables, and the displays that stand on them.
#include <algorithm>
#include <cmath>

#include "host/synth/furniture.h"
#include "host/synth/palette.h"
#include "host/synth/primitives.h"

namespace odam::synth {
namespace {

using V = Eigen::Vector3f;

}  // namespace

Mesh build_table(const Eigen::Vector3f& size, Rng& rng) {
  Mesh m;
  const float hx = size.x() / 2, hy = size.y() / 2, top = size.z();
  const Surface wood = wood_or_paint(m, rng, 0.65);
  const Surface frame = rng.chance(0.5) ? wood : make_surface(m, metal_colour(rng));
  const float t = float(rng.uniform(0.025, 0.05));
  const int variant = rng.integer(0, 3);
  const bool roundish = std::abs(hx - hy) < 0.3f * std::max(hx, hy);
  if (variant == 2 && roundish) {
    // A pedestal table: a round (or oval) top on a column and a foot.
    add_superquadric(m, V(hx, hy, t / 2), 0.1f, rng.chance(0.7) ? 1.f : 0.4f, wood, at(0, 0, top - t / 2), 4, 32);
    const float r = 0.45f * std::min(hx, hy);
    add_cylinder(m, 0.05f, top - t, frame, at(0, 0, 0.03f), 12);
    add_superquadric(m, V(r, r, 0.015f), 0.2f, 1.f, frame, at(0, 0, 0.015f), 4, 20);
    return m;
  }
  if (variant == 1)
    add_superquadric(m, V(hx, hy, t / 2), 0.1f, 0.12f, wood, at(0, 0, top - t / 2), 4, 24);
  else
    add_box(m, V(-hx, -hy, top - t), V(hx, hy, top), wood);
  const float inset = float(rng.uniform(0.02, 0.08)), leg = float(rng.uniform(0.04, 0.07));
  const float lx = hx - inset, ly = hy - inset;
  if (variant == 3) {
    // A desk: two side panels and a modesty panel at the back.
    for (float y : {-ly, ly - 0.03f}) add_box(m, V(-lx, y, 0), V(lx, y + 0.03f, top - t), frame);
    add_box(m, V(-lx, -ly, top * 0.45f), V(-lx + 0.02f, ly, top - t), frame);
    return m;
  }
  const bool round = rng.chance(0.5);
  for (int i = 0; i < 4; ++i) {
    const float x = (i & 1) ? lx - leg : -lx, y = (i & 2) ? ly - leg : -ly;
    if (round)
      add_cylinder(m, leg / 2, top - t, frame, at(x + leg / 2, y + leg / 2, 0), 10);
    else
      add_box(m, V(x, y, 0), V(x + leg, y + leg, top - t), frame);
  }
  if (rng.chance(0.6)) {  // aprons under the top
    const float h = float(rng.uniform(0.05, 0.1));
    add_box(m, V(-lx, -ly, top - t - h), V(lx, -ly + 0.02f, top - t), frame);
    add_box(m, V(-lx, ly - 0.02f, top - t - h), V(lx, ly, top - t), frame);
    add_box(m, V(-lx, -ly, top - t - h), V(-lx + 0.02f, ly, top - t), frame);
    add_box(m, V(lx - 0.02f, -ly, top - t - h), V(lx, ly, top - t), frame);
  }
  return m;
}

Mesh build_display(const Eigen::Vector3f& size, Rng& rng) {
  Mesh m;
  const float hx = size.x() / 2, hy = size.y() / 2, top = size.z();
  const Surface bezel = make_surface(m, rng.chance(0.7) ? srgb(25, 25, 28) : metal_colour(rng));
  const bool on = rng.chance(0.3);
  const Eigen::Vector3f glass = on ? vary(bright_colour(rng), rng, 0.2f) * 0.8f : srgb(12, 14, 18);
  const Surface screen = make_surface(m, glass, on ? Pattern::Emissive : Pattern::Screen);
  const float panel = std::min(float(rng.uniform(0.02, 0.05)), size.x() * 0.4f);
  // The panel's front face, leaving room behind it for the neck.
  const float px = std::min(std::max(float(rng.uniform(-0.3, 0.1)) * hx, -hx + panel + 0.03f), hx - 0.002f);
  const float bottom = top * float(rng.uniform(0.12, 0.3)), bezel_w = float(rng.uniform(0.008, 0.025));
  add_box(m, V(px - panel, -hy, bottom), V(px, hy, top), bezel);
  add_box(m, V(px, -hy + bezel_w, bottom + bezel_w), V(px + 0.002f, hy - bezel_w, top - bezel_w), screen);
  if (rng.chance(0.7)) {
    // A monitor: a neck behind the panel onto a flat foot as deep as the object.
    add_box(m, V(px - panel - 0.03f, -0.03f, 0.01f), V(px - panel, 0.03f, bottom + 0.6f * (top - bottom)), bezel);
    const float w = std::min(hy, 0.14f);
    add_superquadric(m, V(hx, w, 0.008f), 0.3f, 0.35f, bezel, at(0, 0, 0.008f), 4, 16);
  } else {
    // A television on two feet.
    for (float y : {-0.7f * hy, 0.7f * hy}) {
      add_box(m, V(-hx, y - 0.03f, 0), V(hx, y + 0.03f, 0.02f), bezel);
      add_box(m, V(px - panel, y - 0.015f, 0.02f), V(px - panel * 0.3f, y + 0.015f, bottom + 0.02f), bezel);
    }
  }
  return m;
}

}  // namespace odam::synth
