// Chairs and sofas.
#include <algorithm>

#include "host/synth/furniture.h"
#include "host/synth/palette.h"
#include "host/synth/primitives.h"

namespace odam::synth {
namespace {

using V = Eigen::Vector3f;

// Four legs standing at the corners of [x0 - hx, x0 + hx] x [-hy, hy], from z = 0 to `top`.
void add_legs(Mesh& m, float hx, float hy, float top, float thick, bool round, const Surface& s, float x0 = 0) {
  for (int i = 0; i < 4; ++i) {
    const float x = x0 + ((i & 1) ? hx - thick : -hx), y = (i & 2) ? hy - thick : -hy;
    if (round)
      add_cylinder(m, thick / 2, top, s, at(x + thick / 2, y + thick / 2, 0), 10);
    else
      add_box(m, V(x, y, 0), V(x + thick, y + thick, top), s);
  }
}

// A wooden or metal chair with a slatted back, on four legs.
void framed_chair(Mesh& m, const V& size, float seat_h, Rng& rng) {
  const float hx = size.x() / 2, hy = size.y() / 2, top = size.z();
  const bool metal = rng.chance(0.3);
  const Surface frame =
      metal ? make_surface(m, metal_colour(rng)) : make_surface(m, wood_colour(rng), Pattern::Wood, 0.3f);
  const float leg = float(rng.uniform(0.03, 0.045)), seat_t = float(rng.uniform(0.025, 0.05));
  const Surface seat = rng.chance(0.5) ? frame : make_surface(m, fabric_colour(rng), Pattern::Fabric);
  add_box(m, V(-hx, -hy, seat_h - seat_t), V(hx, hy, seat_h), seat);
  add_legs(m, hx, hy, seat_h - seat_t, leg, metal, frame);
  // The back: two posts over the rear legs, a top rail and slats between seat and rail.
  for (float y : {-hy, hy - leg}) add_box(m, V(-hx, y, seat_h), V(-hx + leg, y + leg, top), frame);
  const float rail = float(rng.uniform(0.06, 0.14));
  add_box(m, V(-hx, -hy, top - rail), V(-hx + leg * 0.8f, hy, top), frame);
  const int slats = rng.integer(0, 4);
  for (int i = 0; i < slats; ++i) {
    const float y = -hy + leg + (2 * hy - 2 * leg) * float(i + 1) / float(slats + 1);
    add_box(m, V(-hx + 0.005f, y - 0.012f, seat_h), V(-hx + leg * 0.6f + 0.005f, y + 0.012f, top - rail), frame);
  }
}

// An upholstered chair: a cushioned seat and back on slim legs.
void upholstered_chair(Mesh& m, const V& size, float seat_h, Rng& rng) {
  const float hx = size.x() / 2, hy = size.y() / 2, top = size.z();
  const Surface cloth = make_surface(m, fabric_colour(rng), Pattern::Fabric);
  const Surface legs =
      rng.chance(0.5) ? make_surface(m, metal_colour(rng)) : make_surface(m, wood_colour(rng), Pattern::Wood, 0.3f);
  const float cushion = float(rng.uniform(0.07, 0.12)), back_t = float(rng.uniform(0.06, 0.1));
  add_superquadric(m, V(hx, hy, cushion / 2), 0.3f, 0.3f, cloth, at(0, 0, seat_h - cushion / 2));
  add_legs(m, hx * 0.92f, hy * 0.92f, seat_h - cushion * 0.8f, float(rng.uniform(0.025, 0.04)), true, legs);
  const float back_lo = seat_h - cushion * 0.5f;
  add_superquadric(m, V(back_t / 2, hy * 0.97f, (top - back_lo) / 2), 0.25f, 0.35f, cloth,
                   at(-hx + back_t / 2, 0, (top + back_lo) / 2));
}

// An office chair: five-star base on casters, a column, cushions and optional arm rests.
void office_chair(Mesh& m, const V& size, float seat_h, Rng& rng) {
  const float hx = size.x() / 2, hy = size.y() / 2, top = size.z();
  const Surface base = make_surface(m, metal_colour(rng));
  const Surface cloth = make_surface(m, rng.chance(0.6) ? srgb(35, 35, 38) : fabric_colour(rng), Pattern::Fabric);
  const float reach = std::min(hx, hy), caster = 0.025f;
  for (int i = 0; i < 5; ++i) {
    const float a = 2 * 3.14159265f * float(i) / 5 + 0.3f;
    Eigen::Isometry3f pose = Eigen::Isometry3f(Eigen::AngleAxisf(a, V::UnitZ()));
    add_box(m, V(0, -0.02f, 2 * caster), V(reach - caster, 0.02f, 2 * caster + 0.035f), base, pose);
    add_superquadric(m, V(caster, caster, caster), 1, 1, base, pose * at(reach - caster, 0, caster), 5, 8);
  }
  const float cushion = float(rng.uniform(0.07, 0.11));
  const bool arms = rng.chance(0.6);
  add_cylinder(m, 0.028f, seat_h - cushion, base, at(0, 0, 2 * caster), 12);
  add_superquadric(m, V(hx, hy * (arms ? 0.85f : 1.f), cushion / 2), 0.35f, 0.4f, cloth,
                   at(0, 0, seat_h - cushion / 2));
  const float back_lo = seat_h + 0.08f, back_t = 0.07f;
  add_superquadric(m, V(back_t / 2, hy * 0.85f, (top - back_lo) / 2), 0.3f, 0.45f, cloth,
                   at(-hx + back_t / 2, 0, (top + back_lo) / 2));
  add_box(m, V(-hx + 0.02f, -0.03f, seat_h), V(-hx + 0.05f, 0.03f, back_lo + 0.05f), base);  // back support
  if (arms) {
    for (float y : {-hy, hy - 0.05f}) {
      add_box(m, V(-hx * 0.5f, y, seat_h + 0.19f), V(hx * 0.55f, y + 0.05f, seat_h + 0.22f), base);
      add_box(m, V(-0.02f, y + 0.01f, seat_h - cushion), V(0.02f, y + 0.04f, seat_h + 0.19f), base);
    }
  }
}

}  // namespace

Mesh build_chair(const Eigen::Vector3f& size, Rng& rng) {
  Mesh m;
  const float seat_h = std::min(float(rng.uniform(0.45, 0.53)) * size.z(), size.z() - 0.2f);
  const int variant = rng.integer(0, 2);
  if (variant == 0)
    framed_chair(m, size, seat_h, rng);
  else if (variant == 1)
    upholstered_chair(m, size, seat_h, rng);
  else
    office_chair(m, size, seat_h, rng);
  return m;
}

Mesh build_sofa(const Eigen::Vector3f& size, Rng& rng) {
  Mesh m;
  const float hx = size.x() / 2, hy = size.y() / 2, top = size.z();
  const Surface cloth = make_surface(m, fabric_colour(rng), Pattern::Fabric);
  const Surface feet = make_surface(m, rng.chance(0.5) ? wood_colour(rng) : metal_colour(rng));
  const float foot = float(rng.uniform(0.04, 0.12));
  const float arm_w = float(rng.uniform(0.08, 0.2)), arm_h = top * float(rng.uniform(0.5, 0.72));
  const float back_d = float(rng.uniform(0.14, 0.24)), seat_h = std::min(0.44f, top * 0.55f);
  const float cushion = float(rng.uniform(0.1, 0.16)), back_t = float(rng.uniform(0.1, 0.16));
  const Surface pillows = rng.chance(0.7) ? cloth : make_surface(m, vary(cloth.colour, rng, 0.3f), Pattern::Fabric);
  // A deep sofa is an L: a normal seat `depth` deep and a chaise running to the front on one side.
  const bool chaise = size.x() > 1.25f;
  const float depth = chaise ? float(rng.uniform(0.8, 1.0)) : size.x();
  const float side = rng.chance(0.5) ? 1.f : -1.f, inner = hy - arm_w;
  const float chaise_w = chaise ? std::min(float(rng.uniform(0.6, 0.9)), inner) : 0.f;
  // The seat's y range outside the chaise, and the chaise's.
  const float y_lo = side > 0 ? -inner : -inner + chaise_w, y_hi = side > 0 ? inner - chaise_w : inner;
  const float front = -hx + depth;
  add_legs(m, depth / 2 * 0.95f, hy * 0.95f, foot, 0.05f, false, feet, -hx + depth / 2);
  add_box(m, V(-hx, -inner, foot), V(front, inner, seat_h - cushion), cloth);
  if (chaise) {
    const float c0 = side > 0 ? inner - chaise_w : -inner, c1 = side > 0 ? inner : -inner + chaise_w;
    add_box(m, V(front, c0, foot), V(hx, c1, seat_h - cushion), cloth);
    for (float y : {c0, c1 - 0.05f}) add_box(m, V(hx - 0.06f, y, 0), V(hx - 0.01f, y + 0.05f, foot), feet);
    const float chaise_depth = size.x() - back_d;
    add_superquadric(m, V(chaise_depth / 2, chaise_w / 2 - 0.005f, cushion / 2), 0.25f, 0.25f, cloth,
                     at(hx - chaise_depth / 2, (c0 + c1) / 2, seat_h - cushion / 2));
  }
  const bool rounded_arms = rng.chance(0.5);
  for (float y : {-hy + arm_w / 2, hy - arm_w / 2}) {
    // The arm on the chaise side runs its full length.
    const float x1 = (chaise && (y > 0) == (side > 0)) ? hx : front;
    if (rounded_arms)
      add_superquadric(m, V((x1 + hx) / 2, arm_w / 2, (arm_h - foot) / 2), 0.3f, 0.3f, cloth,
                       at((x1 - hx) / 2, y, (arm_h + foot) / 2));
    else
      add_box(m, V(-hx, y - arm_w / 2, foot), V(x1, y + arm_w / 2, arm_h), cloth);
  }
  add_box(m, V(-hx, -inner, foot), V(-hx + back_d, inner, top * 0.8f), cloth);
  // Seat cushions side by side beside the chaise, back cushions along the whole back.
  const int n = (y_hi - y_lo) > 1.3f ? rng.integer(2, 3) : rng.integer(1, 2);
  const float w = (y_hi - y_lo) / float(n), seat_depth = depth - back_d;
  for (int i = 0; i < n; ++i)
    add_superquadric(m, V(seat_depth / 2, w / 2 - 0.005f, cushion / 2), 0.25f, 0.25f, cloth,
                     at(front - seat_depth / 2, y_lo + w * (float(i) + 0.5f), seat_h - cushion / 2));
  const int nb = chaise ? n + 1 : n;
  const float wb = 2 * inner / float(nb);
  for (int i = 0; i < nb; ++i)
    add_superquadric(m, V(back_t / 2, wb / 2 - 0.005f, (top - seat_h) / 2), 0.3f, 0.3f, pillows,
                     at(-hx + back_d + back_t / 2 - 0.02f, -inner + wb * (float(i) + 0.5f), (top + seat_h) / 2));
  return m;
}

}  // namespace odam::synth
