// Cabinets and bookshelves: the pieces that stand against walls.
#include <algorithm>
#include <cmath>

#include "host/synth/furniture.h"
#include "host/synth/palette.h"
#include "host/synth/primitives.h"

namespace odam::synth {
namespace {

using V = Eigen::Vector3f;

// A front panel (door or drawer) in [y0, y1] x [z0, z1] with a handle, its face at x = hx.
void front_panel(Mesh& m, float hx, float y0, float y1, float z0, float z1, bool drawer, float handle_side,
                 const Surface& panel, const Surface& handle) {
  const float gap = 0.003f;
  add_box(m, V(hx - 0.022f, y0 + gap, z0 + gap), V(hx - 0.006f, y1 - gap, z1 - gap), panel);
  const float cy = drawer ? (y0 + y1) / 2 : (handle_side > 0 ? y1 - 0.05f : y0 + 0.05f);
  const float cz = drawer ? (z0 + z1) / 2 : std::min(z1 - 0.12f, z0 + 0.55f * (z1 - z0));
  const float half_w = drawer ? std::min(0.06f, (y1 - y0) / 4) : 0.008f, half_h = drawer ? 0.008f : 0.05f;
  add_box(m, V(hx - 0.006f, cy - half_w, cz - half_h), V(hx, cy + half_w, cz + half_h), handle);
}

}  // namespace

Mesh build_cabinet(const Eigen::Vector3f& size, Rng& rng) {
  Mesh m;
  const float hx = size.x() / 2, hy = size.y() / 2, top = size.z();
  const Surface body = wood_or_paint(m, rng, 0.6);
  const Surface fronts = rng.chance(0.6) ? body : wood_or_paint(m, rng, 0.6);
  const Surface handle = make_surface(m, metal_colour(rng));
  const float plinth = rng.chance(0.6) ? float(rng.uniform(0.04, 0.1)) : 0.f;
  add_box(m, V(-hx, -hy, plinth), V(hx - 0.022f, hy, top), body);
  if (plinth > 0) add_box(m, V(-hx + 0.02f, -hy + 0.02f, 0), V(hx - 0.05f, hy - 0.02f, plinth), handle);
  if (rng.chance(0.4)) add_box(m, V(hx - 0.022f, -hy, top - 0.025f), V(hx, hy, top), body);  // an overhanging top
  const float front_top = top - 0.025f;
  const int columns = std::clamp(int(std::lround(size.y() / float(rng.uniform(0.4, 0.6)))), 1, 4);
  const int layout = rng.integer(0, 2);  // 0 doors, 1 drawers, 2 drawers over doors
  const float cw = 2 * hy / float(columns);
  for (int c = 0; c < columns; ++c) {
    const float y0 = -hy + cw * float(c), y1 = y0 + cw;
    const float split = layout == 0 ? plinth : layout == 1 ? front_top : front_top - std::min(0.2f, 0.3f * top);
    if (layout != 0) {  // drawers: all the way down (1) or one above the doors (2)
      const int drawers = layout == 1 ? std::clamp(int((front_top - plinth) / 0.2f), 2, 6) : 1;
      const float base = layout == 1 ? plinth : split, dh = (front_top - base) / float(drawers);
      for (int d = 0; d < drawers; ++d)
        front_panel(m, hx, y0, y1, base + dh * float(d), base + dh * float(d + 1), true, 0, fronts, handle);
    }
    if (layout != 1)
      front_panel(m, hx, y0, y1, plinth, layout == 0 ? front_top : split, false, (c % 2) ? -1.f : 1.f, fronts, handle);
  }
  return m;
}

Mesh build_bookshelf(const Eigen::Vector3f& size, Rng& rng) {
  Mesh m;
  const float hx = size.x() / 2, hy = size.y() / 2, top = size.z();
  const Surface board = wood_or_paint(m, rng, 0.6);
  const Surface books = make_surface(m, V(1, 1, 1));  // each book has its own vertex colour
  const float t = float(rng.uniform(0.018, 0.03)), plinth = float(rng.uniform(0.03, 0.09));
  add_box(m, V(-hx, -hy, 0), V(hx, -hy + t, top), board);
  add_box(m, V(-hx, hy - t, 0), V(hx, hy, top), board);
  add_box(m, V(-hx, -hy + t, top - t), V(hx, hy - t, top), board);
  add_box(m, V(-hx, -hy + t, 0), V(hx, hy - t, plinth), board);
  add_box(m, V(-hx, -hy + t, plinth), V(-hx + 0.008f, hy - t, top - t), board);
  // Columns of compartments (wide shelves get a divider), shelves evenly spaced.
  const int shelves = std::max(1, int(std::lround((top - plinth) / float(rng.uniform(0.28, 0.4)))));
  const float gap = (top - t - plinth) / float(shelves);
  const bool divider = size.y() > 1.1f && rng.chance(0.6);
  if (divider) add_box(m, V(-hx + 0.008f, -t / 2, plinth), V(hx, t / 2, top - t), board);
  const double fill = rng.uniform(0.4, 0.95);
  for (int s = 0; s < shelves; ++s) {
    const float z = plinth + gap * float(s);
    if (s > 0) add_box(m, V(-hx + 0.008f, -hy + t, z - t), V(hx, hy - t, z), board);
    // Books standing side by side from the left, with a few gaps.
    std::array<std::array<float, 2>, 2> spans{{{-hy + t, divider ? -t / 2 : hy - t}, {t / 2, hy - t}}};
    for (int c = 0; c < (divider ? 2 : 1); ++c) {
      if (!rng.chance(fill)) continue;
      float y = spans[size_t(c)][0] + 0.005f;
      const float end = spans[size_t(c)][1] - 0.005f;
      const Eigen::Vector3f hue = bright_colour(rng);
      while (true) {
        const float w = float(rng.uniform(0.015, 0.05));
        if (y + w > end) break;
        if (rng.chance(0.06)) {
          y += float(rng.uniform(0.03, 0.2));
          continue;
        }
        const float h = std::min(gap - t - 0.01f, gap * float(rng.uniform(0.55, 0.9)));
        const float d = (2 * hx - 0.01f) * float(rng.uniform(0.6, 0.95));
        Surface spine = books;
        spine.colour = rng.chance(0.4) ? vary(hue, rng, 0.3f) : bright_colour(rng);
        add_box(m, V(hx - d, y, z), V(hx - 0.005f, y + w, z + h), spine);
        y += w + 0.001f;
      }
    }
  }
  return m;
}

}  // namespace odam::synth
