#include "host/synth/scene.h"

#include <cmath>
#include <numbers>

#include <nlohmann/json.hpp>

#include "host/core/classes.h"
#include "host/synth/clutter.h"
#include "host/synth/furniture.h"
#include "host/synth/palette.h"
#include "host/synth/primitives.h"

namespace odam::synth {
namespace {

using V = Eigen::Vector3f;

Eigen::Isometry3f placement(const Eigen::Vector3f& base, float yaw) {
  return Eigen::Translation3f(base) * Eigen::AngleAxisf(yaw, V::UnitZ());
}

// Floor, walls, ceiling and skirting boards.
void add_shell(Mesh& m, const RoomLayout& room, Rng& rng) {
  const V e = room.extent;
  const double floor_kind = rng.uniform();
  Surface floor;
  if (floor_kind < 0.5) {
    const V wood = wood_colour(rng);
    floor = {wood, m.add_material({Pattern::Planks, float(rng.uniform(0.1, 0.22)), wood * 0.35f})};
  } else if (floor_kind < 0.75) {
    const V tile = vary(rng.chance(0.5) ? srgb(205, 200, 190) : srgb(150, 150, 150), rng, 0.2f);
    floor = {tile, m.add_material({Pattern::Tiles, float(rng.uniform(0.3, 0.6)), tile * 0.6f})};
  } else {
    floor = make_surface(m, fabric_colour(rng), Pattern::Carpet);
  }
  // Single quads facing into the room: the shell covers every frame, so no hidden faces.
  add_quad(m, {V(0, 0, 0), V(e.x(), 0, 0), V(e.x(), e.y(), 0), V(0, e.y(), 0)}, V::UnitZ(), floor);
  const V paint = wall_colour(rng);
  const int accent = rng.chance(0.25) ? rng.integer(0, 3) : -1;
  const V accent_paint = vary(fabric_colour(rng), rng, 0.1f) * 1.5f;
  const std::array<V, 4> corner{V(0, 0, 0), V(e.x(), 0, 0), V(e.x(), e.y(), 0), V(0, e.y(), 0)};
  for (int w = 0; w < 4; ++w) {
    const Surface s = make_surface(m, w == accent ? accent_paint.cwiseMin(1.f) : paint, Pattern::Plaster);
    const V a = corner[size_t(w)], b = corner[size_t((w + 1) % 4)], up(0, 0, e.z());
    const V inward = V::UnitZ().cross(b - a).normalized();
    add_quad(m, {a, b, b + up, a + up}, inward, s);
  }
  add_quad(m, {V(0, 0, e.z()), V(e.x(), 0, e.z()), V(e.x(), e.y(), e.z()), V(0, e.y(), e.z())}, -V::UnitZ(),
           make_surface(m, vary(srgb(240, 240, 238), rng, 0.04f), Pattern::Plaster));
  const Surface skirting = rng.chance(0.6) ? make_surface(m, srgb(235, 235, 230)) : make_surface(m, wood_colour(rng));
  const float h = float(rng.uniform(0.06, 0.11)), t = 0.012f;
  add_box(m, V(0, 0, 0), V(e.x(), t, h), skirting);
  add_box(m, V(0, e.y() - t, 0), V(e.x(), e.y(), h), skirting);
  add_box(m, V(0, t, 0), V(t, e.y() - t, h), skirting);
  add_box(m, V(e.x() - t, t, 0), V(e.x(), e.y() - t, h), skirting);
}

// Ceiling lamps with their point lights, and the light through the window.
void add_lights(Mesh& m, Lighting& lighting, const RoomLayout& room, Rng& rng) {
  const V e = room.extent;
  const int n = e.x() * e.y() > 20 ? rng.integer(2, 3) : rng.integer(1, 2);
  const V tint = rng.chance(0.6) ? V(1.f, 0.9f, 0.75f) : V(0.95f, 0.97f, 1.f);
  const Surface lamp = make_surface(m, V(1, 0.97f, 0.9f), Pattern::Emissive);
  const float strength = float(rng.uniform(0.45, 0.8));
  for (int i = 0; i < n; ++i) {
    const float fx = n == 1 ? 0.5f : float(i + 0.5f) / float(n);
    const V p(e.x() * (e.x() >= e.y() ? fx : 0.5f) + float(rng.normal(0, 0.2)),
              e.y() * (e.x() >= e.y() ? 0.5f : fx) + float(rng.normal(0, 0.2)), e.z());
    const float r = float(rng.uniform(0.12, 0.3));
    add_superquadric(m, V(r, r, 0.03f), 0.3f, rng.chance(0.7) ? 1.f : 0.2f, lamp, at(p.x(), p.y(), e.z() - 0.03f), 4,
                     20);
    lighting.lights.push_back({p - V(0, 0, 0.4f), tint * strength, float(rng.uniform(2.2, 3.2))});
  }
  for (const auto& c : room.clutter)
    if (c.kind == ClutterKind::Window) {
      const V inward(std::cos(c.yaw), std::sin(c.yaw), 0);
      const V centre = c.base + V(0, 0, c.size.z() / 2) + inward * 0.8f;
      lighting.lights.push_back({centre, V(0.9f, 0.95f, 1.05f) * float(rng.uniform(0.15, 0.4)), 2.0f});
    }
  lighting.ambient = V(1, 1, 1) * float(rng.uniform(0.25, 0.4));
}

Sensor random_sensor(Rng& rng) {
  Sensor s;
  s.exposure = float(rng.uniform(0.85, 1.15));
  s.drift = float(rng.uniform(0.0, 0.12));
  s.drift_period = float(rng.uniform(80, 300));
  s.drift_phase = float(rng.uniform(0, 6.2831853));
  s.white_balance = Eigen::Vector3f(float(rng.uniform(0.92, 1.08)), 1.f, float(rng.uniform(0.9, 1.1)));
  s.vignetting = float(rng.uniform(0.0, 0.3));
  s.noise = float(rng.uniform(1.0, 4.0));
  return s;
}

double rounded(double v) { return std::round(v * 1e6) / 1e6; }

}  // namespace

Scene build_room_scene(const RoomLayout& room) {
  Scene scene;
  // Objects first and the room's shell last: the rasterizer draws in mesh order, and near things
  // drawn first spare it writing pixels that would be covered again.
  for (const auto& c : room.clutter) {
    scene.mesh.append(build_clutter(c), placement(c.base, c.yaw), 0);
    if (solid_on_floor(c.kind)) scene.lighting.contact.push_back(c.footprint());
  }
  for (const auto& o : room.objects) {
    scene.mesh.append(build_furniture(o.class_id, o.size, o.style), placement(o.base, o.yaw), o.instance);
    if (o.base.z() == 0) scene.lighting.contact.push_back(o.footprint());
    GtObject g;
    g.class_id = o.class_id;
    g.instance = o.instance;
    g.box.center = {o.base.x(), o.base.y(), o.base.z() + o.size.z() / 2.0};
    g.box.size = {o.size.x(), o.size.y(), o.size.z()};
    g.box.yaw = std::remainder(double(o.yaw), 2 * std::numbers::pi);
    scene.objects.push_back(g);
  }
  Rng rng(room.finish);
  add_shell(scene.mesh, room, rng);
  add_lights(scene.mesh, scene.lighting, room, rng);
  scene.sensor = random_sensor(rng);
  for (const auto& l : scene.lighting.lights)
    scene.lighting.shadows.push_back(render_shadow_cube(scene.mesh, l.position));
  return scene;
}

std::string ground_truth_json(const std::string& scene_name, const std::vector<GtObject>& objects) {
  nlohmann::json list = nlohmann::json::array();
  for (const auto& o : objects) {
    auto vec = [](const std::array<double, 3>& v) {
      return nlohmann::json{rounded(v[0]), rounded(v[1]), rounded(v[2])};
    };
    list.push_back({{"class", std::string(kClassNames[size_t(o.class_id)])},
                    {"class_id", o.class_id},
                    {"instance", o.instance},
                    {"center", vec(o.box.center)},
                    {"size", vec(o.box.size)},
                    {"yaw", rounded(o.box.yaw)}});
  }
  return nlohmann::json{{"scene", scene_name}, {"objects", list}}.dump(1) + "\n";
}

}  // namespace odam::synth
