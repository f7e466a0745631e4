#include "host/synth/layout.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>

#include "host/synth/furniture.h"
#include "host/synth/random.h"

namespace odam::synth {
namespace {

constexpr float kPi = std::numbers::pi_v<float>;
constexpr int kDisplay = 0, kTable = 1, kBathtub = 2, kTrashbin = 3, kSofa = 4, kChair = 5, kCabinet = 6,
              kBookshelf = 7;
constexpr int kMaxObjects = 12;
constexpr float kClearance = 0.04f;        // between footprints of neighbouring objects
constexpr float kHeavyClearance = 0.005f;  // the same in heavy rooms: pieces packed together
constexpr float kWallSlack = 0.002f;       // how close to a wall a footprint may come

// Places objects one by one, each only where it fits in the room and clears everything else.
class Placer {
 public:
  Placer(RoomLayout& room, Rng& rng, Occlusion occlusion)
      : room_(room),
        rng_(rng),
        heavy_(occlusion == Occlusion::Heavy),
        clearance_(heavy_ ? kHeavyClearance : kClearance) {}

  bool heavy() const { return heavy_; }

  bool full() const { return room_.objects.size() >= kMaxObjects; }

  // Adds the object if its footprint is in the room and clear of every other floor item.
  // `support` is an object it stands on (its footprint may overlap that one only).
  std::optional<PlacedObject> add(PlacedObject o, int support = -1) {
    if (full()) return std::nullopt;
    const Footprint f = o.footprint();
    if (!inside(f, {kWallSlack, kWallSlack}, room_.extent.head<2>() - Eigen::Vector2f(kWallSlack, kWallSlack)))
      return std::nullopt;
    for (const auto& other : room_.objects) {
      if (other.instance == support) continue;
      // Displays on tables share their footprint with the table, not with others at other heights.
      const bool stacked = o.base.z() > 0 || other.base.z() > 0;
      if (stacked && (o.base.z() >= other.base.z() + other.size.z() || other.base.z() >= o.base.z() + o.size.z()))
        continue;
      if (overlaps(f, other.footprint(), clearance_ / 2)) return std::nullopt;
    }
    if (o.base.z() == 0)
      for (const auto& c : room_.clutter)
        if (c.kind != ClutterKind::Rug && c.base.z() == 0 && overlaps(f, c.footprint(), clearance_ / 2))
          return std::nullopt;
    o.instance = int(room_.objects.size()) + 1;
    room_.objects.push_back(o);
    return o;
  }

  bool add_clutter(const Clutter& c) {
    const Footprint f = c.footprint();
    if (!inside(f, {kWallSlack, kWallSlack}, room_.extent.head<2>() - Eigen::Vector2f(kWallSlack, kWallSlack)))
      return false;
    for (const auto& o : room_.objects)
      if (overlaps(f, o.footprint(), clearance_ / 2)) return false;
    for (const auto& other : room_.clutter)
      if (other.kind != ClutterKind::Rug && overlaps(f, other.footprint(), clearance_ / 2)) return false;
    room_.clutter.push_back(c);
    return true;
  }

  float wall_length(int w) const { return w % 2 == 0 ? room_.extent.x() : room_.extent.y(); }
  // The length of wall `w` along which an object `width` wide can slide, off the side walls.
  float free_length(int w, float width) const { return std::max(wall_length(w) - width - 4 * kWallSlack, 0.f); }

  // A size of the class that fits under the ceiling (a set shares one).
  Eigen::Vector3f size_of(int class_id) {
    Eigen::Vector3f s = sample_size(class_id, rng_);
    s.z() = std::min(s.z(), room_.extent.z() - 0.2f);
    return s;
  }

  // A pose with the object's back against wall `w` (0: y = 0, 1: x = X, 2: y = Y, 3: x = 0), its
  // width along the wall at fraction `along` of the free length (kept off the side walls), `gap`
  // metres off the wall.
  PlacedObject against_wall(int class_id, const Eigen::Vector3f& size, int w, float along, float gap) const {
    const float lx = room_.extent.x(), ly = room_.extent.y();
    const float s = size.y() / 2 + 2 * kWallSlack + along * free_length(w, size.y());
    const float d = size.x() / 2 + gap;
    Eigen::Vector2f c;
    float yaw = 0;
    switch (w) {
      case 0: c = {s, d}, yaw = kPi / 2; break;
      case 1: c = {lx - d, s}, yaw = kPi; break;
      case 2: c = {lx - s, ly - d}, yaw = -kPi / 2; break;
      default: c = {d, ly - s}, yaw = 0; break;
    }
    PlacedObject o;
    o.class_id = class_id;
    o.size = size;
    o.base = {c.x(), c.y(), 0};
    o.yaw = yaw;
    return o;
  }

  // A free-standing pose: mostly square to the walls (with a little jitter), sometimes at any angle.
  PlacedObject free_standing(int class_id, const Eigen::Vector3f& size, float margin) {
    PlacedObject o;
    o.class_id = class_id;
    o.size = size;
    const float r = std::hypot(size.x(), size.y()) / 2 + margin;
    const float lx = room_.extent.x(), ly = room_.extent.y();
    o.base = {float(rng_.uniform(std::min(r, lx / 2), std::max(lx - r, lx / 2))),
              float(rng_.uniform(std::min(r, ly / 2), std::max(ly - r, ly / 2))), 0};
    o.yaw = rng_.chance(0.6) ? kPi / 2 * float(rng_.integer(0, 3)) + float(rng_.normal(0, 0.05))
                             : float(rng_.uniform(-kPi, kPi));
    return o;
  }

  // A pose given in the frame of `parent` (x forward, y left), yaw relative to its yaw.
  static PlacedObject relative(const PlacedObject& parent, int class_id, const Eigen::Vector3f& size,
                               const Eigen::Vector2f& offset, float yaw) {
    PlacedObject o;
    o.class_id = class_id;
    o.size = size;
    const Eigen::Vector2f c = parent.footprint().world(offset);
    o.base = {c.x(), c.y(), 0};
    o.yaw = parent.yaw + yaw;
    return o;
  }

  Rng& rng() { return rng_; }
  RoomLayout& room() { return room_; }

 private:
  RoomLayout& room_;
  Rng& rng_;
  bool heavy_;
  float clearance_;
};

// Tries a few poses from `make` until one fits.
template <typename Make>
std::optional<PlacedObject> try_place(Placer& p, Make make, int tries = 25) {
  for (int i = 0; i < tries; ++i)
    if (auto o = p.add(make())) return o;
  return std::nullopt;
}

PlacedObject wall_pose(Placer& p, int class_id, const Eigen::Vector3f& size) {
  return p.against_wall(class_id, size, p.rng().integer(0, 3), float(p.rng().uniform()),
                        float(p.rng().uniform(0.01, 0.06)));
}

// How far a chair's front stands off its table's edge: a gap, or in heavy rooms, pushed under the
// top by a quarter to a half of its depth (its back, at the far end, stays clear of the top). The
// table is then the chair's support: their footprints may overlap.
float chair_setback(Placer& p, const Eigen::Vector3f& chair, double gap_lo, double gap_hi) {
  return p.heavy() ? -float(p.rng().uniform(0.25, 0.55)) * chair.x() : float(p.rng().uniform(gap_lo, gap_hi));
}

// Chairs around a table, identical, facing it.
void dining_set(Placer& p) {
  Rng& rng = p.rng();
  const Eigen::Vector3f table_size = p.size_of(kTable);
  const auto table = try_place(p, [&] {
    auto o = p.free_standing(kTable, table_size, 0.75f);
    o.style = rng.next();
    return o;
  });
  if (!table) return;
  const Eigen::Vector3f chair = p.size_of(kChair);
  const uint64_t style = rng.next();
  // Slots: along both long sides (the table's +-x sides), then at the ends.
  std::vector<std::pair<Eigen::Vector2f, float>> slots;
  const float hx = table_size.x() / 2, hy = table_size.y() / 2;
  const int per_side = std::clamp(int((2 * hy) / (chair.y() + 0.12f)), 1, 3);
  for (int i = 0; i < per_side; ++i)
    for (int side = 0; side < 2; ++side) {
      const float y = -hy + 2 * hy * (float(i) + 0.5f) / float(per_side);
      const float x = hx + chair_setback(p, chair, 0.02, 0.15) + chair.x() / 2;
      slots.push_back(side ? std::pair{Eigen::Vector2f(-x, y), 0.f} : std::pair{Eigen::Vector2f(x, y), kPi});
    }
  for (int end = 0; end < 2; ++end) {
    const float y = hy + chair_setback(p, chair, 0.02, 0.15) + chair.x() / 2;
    slots.push_back({Eigen::Vector2f(0, end ? y : -y), end ? -kPi / 2 : kPi / 2});
  }
  const int want = rng.integer(2, std::min(6, int(slots.size())));
  for (int i = 0; i < want; ++i) {
    const auto& [offset, yaw] = slots[size_t(i)];
    auto o = Placer::relative(*table, kChair, chair, offset + Eigen::Vector2f(0, float(rng.normal(0, 0.03))),
                              yaw + float(rng.normal(0, 0.12)));
    o.style = style;
    p.add(o, p.heavy() ? table->instance : -1);
  }
}

// A desk against a wall with one or two identical displays on it and a chair in front.
void desk_set(Placer& p) {
  Rng& rng = p.rng();
  Eigen::Vector3f desk_size = p.size_of(kTable);
  desk_size.x() = std::min(desk_size.x(), 0.9f);
  const auto desk = try_place(p, [&] {
    auto o = wall_pose(p, kTable, desk_size);
    o.style = rng.next();
    return o;
  });
  if (!desk) return;
  const Eigen::Vector3f screen = p.size_of(kDisplay);
  const uint64_t style = rng.next();
  const int n = (rng.chance(0.4) && 2 * screen.y() + 0.1f < desk_size.y()) ? 2 : 1;
  for (int i = 0; i < n; ++i) {
    if (screen.x() > desk_size.x() - 0.05f || screen.y() > desk_size.y()) break;
    const float y = n == 1 ? float(rng.uniform(-0.2, 0.2)) * (desk_size.y() - screen.y())
                           : (i ? 1.f : -1.f) * (screen.y() / 2 + 0.03f);
    auto o = Placer::relative(*desk, kDisplay, screen, {-desk_size.x() / 2 + screen.x() / 2 + 0.06f, y},
                              float(rng.normal(0, 0.1)) + (n == 2 ? (i ? -0.15f : 0.15f) : 0.f));
    o.base.z() = desk_size.z();
    o.style = style;
    p.add(o, desk->instance);
  }
  if (rng.chance(0.7)) {
    const Eigen::Vector3f chair = p.size_of(kChair);
    auto o = Placer::relative(*desk, kChair, chair,
                              {desk_size.x() / 2 + chair.x() / 2 + chair_setback(p, chair, 0.05, 0.3), 0},
                              kPi + float(rng.normal(0, p.heavy() ? 0.1 : 0.3)));
    o.style = rng.next();
    p.add(o, p.heavy() ? desk->instance : -1);
  }
}

// A sofa (against a wall or free), maybe a coffee table in front and a second identical sofa.
void lounge(Placer& p) {
  Rng& rng = p.rng();
  const Eigen::Vector3f sofa = p.size_of(kSofa);
  const uint64_t style = rng.next();
  const bool wall = rng.chance(0.7);
  const auto first = try_place(p, [&] {
    auto o = wall ? wall_pose(p, kSofa, sofa) : p.free_standing(kSofa, sofa, 0.3f);
    o.style = style;
    return o;
  });
  if (!first) return;
  float reach = sofa.x() / 2 + float(rng.uniform(0.3, 0.5));
  if (rng.chance(0.6)) {
    Eigen::Vector3f table = p.size_of(kTable);
    table.z() = std::min(table.z(), float(rng.uniform(0.4, 0.55)));  // a coffee table
    auto o = Placer::relative(*first, kTable, table, {reach + table.x() / 2, 0}, float(rng.normal(0, 0.05)));
    o.style = rng.next();
    if (p.add(o)) reach += table.x() + float(rng.uniform(0.3, 0.5));
  }
  if (rng.chance(0.4)) {
    // Facing the first across the table, or at a right angle to it at one end (an L).
    const float side = rng.chance(0.5) ? 1.f : -1.f;
    auto o = rng.chance(0.5) ? Placer::relative(*first, kSofa, sofa, {reach + sofa.x() / 2, 0}, kPi)
                             : Placer::relative(*first, kSofa, sofa,
                                                {sofa.x() / 2 + 0.2f + sofa.y() / 2, side * (sofa.y() - sofa.x()) / 2},
                                                -side * kPi / 2);
    o.style = style;
    p.add(o);
  }
}

// One to three identical pieces side by side against a wall.
void wall_row(Placer& p, int class_id) {
  Rng& rng = p.rng();
  const Eigen::Vector3f size = p.size_of(class_id);
  const uint64_t style = rng.next();
  const int n = rng.integer(1, 3);
  for (int attempt = 0; attempt < 20; ++attempt) {
    const int w = rng.integer(0, 3);
    const float free = p.free_length(w, size.y());
    const float gap = float(rng.uniform(0.0, p.heavy() ? 0.005 : 0.03));
    const float span = float(n - 1) * (size.y() + gap);  // from the first piece's place to the last's
    if (span > free) continue;
    const float start = float(rng.uniform()) * (free - span);
    const float off_wall = float(p.heavy() ? rng.uniform(0.005, 0.015) : rng.uniform(0.01, 0.04));
    std::vector<PlacedObject> row;
    bool ok = true;
    for (int i = 0; i < n && ok; ++i) {
      const float s = start + float(i) * (size.y() + gap);
      auto o = p.against_wall(class_id, size, w, free > 0 ? s / free : 0.f, off_wall);
      o.style = style;
      auto placed = p.add(o);
      ok = placed.has_value();
      if (placed) row.push_back(*placed);
    }
    if (row.empty()) continue;
    // A television on a low cabinet now and then.
    if (class_id == kCabinet && size.z() < 1.1f && rng.chance(0.4)) {
      Eigen::Vector3f screen = p.size_of(kDisplay);
      screen.x() = std::min(screen.x(), size.x() - 0.05f);
      if (screen.y() < size.y()) {
        auto o = Placer::relative(row.front(), kDisplay, screen, {0, 0}, float(rng.normal(0, 0.05)));
        o.base.z() = size.z();
        o.style = rng.next();
        p.add(o, row.front().instance);
      }
    }
    return;
  }
}

void bins(Placer& p) {
  Rng& rng = p.rng();
  const int n = rng.integer(1, 2);
  const Eigen::Vector3f size = p.size_of(kTrashbin);
  const uint64_t style = rng.next();
  for (int i = 0; i < n; ++i)
    try_place(p, [&] {
      auto o = rng.chance(0.7) ? wall_pose(p, kTrashbin, size) : p.free_standing(kTrashbin, size, 0.1f);
      o.style = style;
      o.yaw += float(rng.normal(0, 0.3));
      return o;
    });
}

// One bathtub at most: a room with three is no room.
void bath(Placer& p) {
  for (const auto& o : p.room().objects)
    if (o.class_id == kBathtub) return;
  Rng& rng = p.rng();
  const Eigen::Vector3f size = p.size_of(kBathtub);
  const uint64_t style = rng.next();
  try_place(p, [&] {
    // Often in a corner: the end of the wall.
    const float along = rng.chance(0.5) ? float(rng.integer(0, 1)) : float(rng.uniform());
    auto o = p.against_wall(kBathtub, size, rng.integer(0, 3), along, 0.005f);
    o.style = style;
    return o;
  });
}

void lone_chairs(Placer& p) {
  Rng& rng = p.rng();
  const Eigen::Vector3f size = p.size_of(kChair);
  const uint64_t style = rng.next();
  const int n = rng.integer(1, 2);
  for (int i = 0; i < n; ++i)
    try_place(p, [&] {
      auto o = p.free_standing(kChair, size, 0.2f);
      o.style = style;
      return o;
    });
}

// Plants, a lamp, a rug, pictures, a door and a window: background that looks like a room.
void dress(Placer& p) {
  Rng& rng = p.rng();
  RoomLayout& room = p.room();
  auto wall_item = [&](ClutterKind kind, const Eigen::Vector3f& size, float z, float gap) {
    PlacedObject pose = p.against_wall(0, size, rng.integer(0, 3), float(rng.uniform(0.05, 0.95)), gap);
    Clutter c{kind, size, {pose.base.x(), pose.base.y(), z}, pose.yaw, rng.next()};
    return c;
  };
  // The door goes in first, so nothing is placed against the wall in front of it.
  for (int i = 0; i < 10; ++i)
    if (p.add_clutter(wall_item(ClutterKind::Door, {0.04f, float(rng.uniform(0.8, 0.95)), 2.05f}, 0, 0))) break;
  room.clutter.push_back(wall_item(ClutterKind::Window,
                                   {0.03f, float(rng.uniform(0.8, 1.8)), float(rng.uniform(1.0, 1.4))},
                                   float(rng.uniform(0.8, 1.0)), 0));
  if (rng.chance(0.5)) {
    Clutter rug{ClutterKind::Rug,
                {float(rng.uniform(1.2, 2.4)), float(rng.uniform(1.6, 3.0)), 0.006f},
                {float(rng.uniform(1.2, room.extent.x() - 1.2)), float(rng.uniform(1.2, room.extent.y() - 1.2)), 0},
                float(rng.uniform(-0.2, 0.2)),
                rng.next()};
    rug.size.head<2>() = rug.size.head<2>().cwiseMin(room.extent.head<2>() - Eigen::Vector2f(0.6f, 0.6f));
    room.clutter.push_back(rug);
  }
  const int pictures = rng.integer(0, 3);
  for (int i = 0; i < pictures; ++i)
    room.clutter.push_back(wall_item(ClutterKind::Picture,
                                     {0.025f, float(rng.uniform(0.3, 1.0)), float(rng.uniform(0.3, 0.8))},
                                     float(rng.uniform(1.2, 1.6)), 0));
}

void dress_floor(Placer& p) {
  Rng& rng = p.rng();
  const int plants = rng.integer(0, 2);
  for (int i = 0; i < plants + 1; ++i) {
    const bool lamp = i == plants;
    if (lamp && !rng.chance(0.5)) break;
    for (int t = 0; t < 15; ++t) {
      const float r = lamp ? 0.35f : float(rng.uniform(0.25, 0.5));
      const Eigen::Vector3f size(r, r, lamp ? float(rng.uniform(1.4, 1.8)) : float(rng.uniform(0.5, 1.4)));
      const PlacedObject pose =
          p.against_wall(0, size, rng.integer(0, 3), float(rng.uniform()), float(rng.uniform(0.05, 0.3)));
      if (p.add_clutter({lamp ? ClutterKind::FloorLamp : ClutterKind::Plant, size, pose.base, pose.yaw, rng.next()}))
        break;
    }
  }
}

// Heavy rooms: cartons on the floor just in front of objects, hiding their lower parts.
void dress_floor_heavy(Placer& p) {
  Rng& rng = p.rng();
  std::vector<PlacedObject> standing;
  for (const PlacedObject& o : p.room().objects)
    if (o.base.z() == 0) standing.push_back(o);
  if (standing.empty()) return;
  const int n = rng.integer(3, 7);
  for (int k = 0; k < n; ++k)
    for (int t = 0; t < 10; ++t) {
      const PlacedObject& o = standing[size_t(rng.integer(0, int(standing.size()) - 1))];
      const Eigen::Vector3f size(float(rng.uniform(0.25, 0.6)), float(rng.uniform(0.25, 0.6)),
                                 float(rng.uniform(0.25, 0.7)));
      const Eigen::Vector2f offset(o.size.x() / 2 + size.x() / 2 + float(rng.uniform(0.01, 0.25)),
                                   float(rng.uniform(-0.4, 0.4)) * o.size.y());
      const Eigen::Vector2f at = o.footprint().world(offset);
      if (p.add_clutter(
              {ClutterKind::Carton, size, {at.x(), at.y(), 0}, o.yaw + float(rng.normal(0, 0.3)), rng.next()}))
        break;
    }
}

// Books, cups, boxes and laptops on the tables, clear of the displays and of each other.
void dress_tables(Placer& p) {
  Rng& rng = p.rng();
  RoomLayout& room = p.room();
  const std::vector<PlacedObject> objects = room.objects;
  for (const PlacedObject& table : objects) {
    if (table.class_id != kTable) continue;
    const int n = p.heavy() ? rng.integer(3, 7) : rng.integer(0, 4);
    std::vector<Footprint> taken;
    for (const auto& o : objects)
      if (o.base.z() > 0 && std::abs(o.base.z() - table.size.z()) < 1e-4f &&
          overlaps(o.footprint(), table.footprint(), 0))
        taken.push_back(o.footprint());
    for (int k = 0; k < n; ++k)
      for (int t = 0; t < 10; ++t) {
        const Eigen::Vector3f size(float(rng.uniform(0.08, 0.35)), float(rng.uniform(0.08, 0.35)),
                                   float(rng.uniform(0.03, 0.25)));
        const Eigen::Vector2f half = table.size.head<2>() / 2 - size.head<2>() / 2 - Eigen::Vector2f(0.03f, 0.03f);
        if (half.minCoeff() <= 0) break;
        const Eigen::Vector2f at =
            table.footprint().world({float(rng.uniform(-half.x(), half.x())), float(rng.uniform(-half.y(), half.y()))});
        const Clutter item{ClutterKind::TableItem,
                           size,
                           {at.x(), at.y(), table.size.z()},
                           table.yaw + float(rng.uniform(-0.5, 0.5)),
                           rng.next()};
        // All of it on the table top (it may be turned against the table).
        bool on_top = true;
        for (int c = 0; c < 4; ++c) {
          const Eigen::Vector2f corner =
              item.footprint().world({(c & 1 ? 0.5f : -0.5f) * size.x(), (c & 2 ? 0.5f : -0.5f) * size.y()});
          const Eigen::Vector2f q = table.footprint().local(corner);
          on_top =
              on_top && std::abs(q.x()) < table.size.x() / 2 - 0.01f && std::abs(q.y()) < table.size.y() / 2 - 0.01f;
        }
        if (!on_top) continue;
        bool clear = true;
        for (const auto& f : taken) clear = clear && !overlaps(item.footprint(), f, 0.01f);
        if (!clear) continue;
        taken.push_back(item.footprint());
        room.clutter.push_back(item);
        break;
      }
  }
}

// One draw of a room (generate_layout keeps the first that leaves room to walk).
RoomLayout draw_layout(uint64_t seed, Occlusion occlusion) {
  Rng rng(seed);
  RoomLayout room;
  room.extent = {float(rng.uniform(3.6, 7.0)), float(rng.uniform(3.2, 6.0)), float(rng.uniform(2.5, 3.0))};
  room.finish = rng.next();
  Placer p(room, rng, occlusion);
  dress(p);
  // Groups by weight until the room holds its share of objects (4 to 12).
  const int target = rng.integer(4, kMaxObjects);
  // Weights chosen for class balance (tests/host/synth/layout_test.cpp prints the histogram).
  constexpr std::array<double, 8> weights{1.0, 1.0, 1.0, 1.5, 1.5, 0.8, 2.0, 0.4};
  const double total = [&] {
    double s = 0;
    for (double w : weights) s += w;
    return s;
  }();
  for (int attempt = 0; attempt < 60 && int(room.objects.size()) < target; ++attempt) {
    double u = rng.uniform(0, total);
    size_t g = 0;
    while (g + 1 < weights.size() && u >= weights[g]) u -= weights[g++];
    switch (g) {
      case 0: dining_set(p); break;
      case 1: desk_set(p); break;
      case 2: lounge(p); break;
      case 3: wall_row(p, kBookshelf); break;
      case 4: wall_row(p, kCabinet); break;
      case 5: bins(p); break;
      case 6: bath(p); break;
      default: lone_chairs(p); break;
    }
  }
  dress_floor(p);
  if (p.heavy()) dress_floor_heavy(p);
  dress_tables(p);
  return room;
}

// At least 1 m^2 of floor (25 points of a 20 cm grid) where the camera keeps 0.5 m from everything,
// the clearance its waypoints need (trajectory.cpp).
bool leaves_room_to_walk(const RoomLayout& room) {
  const auto obstacles = floor_obstacles(room);
  int free = 0;
  for (float x = 0.1f; x < room.extent.x(); x += 0.2f)
    for (float y = 0.1f; y < room.extent.y(); y += 0.2f) free += camera_can_stand(room, obstacles, {x, y}, 0.5f);
  return free >= 25;
}

}  // namespace

RoomLayout generate_layout(uint64_t seed, Occlusion occlusion) {
  RoomLayout room;
  for (uint64_t attempt = 0; attempt < 100; ++attempt) {
    room = draw_layout(child_seed(seed, attempt), occlusion);
    if (room.objects.size() >= 4 && leaves_room_to_walk(room)) return room;
  }
  return room;
}

bool camera_can_stand(const RoomLayout& room, const std::vector<Footprint>& obstacles, const Eigen::Vector2f& p,
                      float margin) {
  if (p.x() < margin || p.y() < margin || p.x() > room.extent.x() - margin || p.y() > room.extent.y() - margin)
    return false;
  for (const auto& f : obstacles)
    if (f.near(p, margin)) return false;
  return true;
}

std::vector<Footprint> floor_obstacles(const RoomLayout& room) {
  std::vector<Footprint> out;
  for (const auto& o : room.objects)
    if (o.base.z() == 0) out.push_back(o.footprint());
  for (const auto& c : room.clutter)
    if (solid_on_floor(c.kind)) out.push_back(c.footprint());
  return out;
}

bool solid_on_floor(ClutterKind k) {
  return k == ClutterKind::Plant || k == ClutterKind::FloorLamp || k == ClutterKind::Carton;
}

Occlusion parse_occlusion(std::string_view s) {
  if (s == "normal") return Occlusion::Normal;
  if (s == "heavy") return Occlusion::Heavy;
  throw std::invalid_argument("--occlusion: '" + std::string(s) + "', expected normal or heavy");
}

}  // namespace odam::synth
