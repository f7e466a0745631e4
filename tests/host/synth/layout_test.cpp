// Generated rooms: 4 to 12 objects inside the walls, no two colliding (a display only shares the
// footprint of what it stands on), repetitive sets identical, and every class well represented.
// Heavy-occlusion rooms: the same, but chairs pushed under their tables, and cartons in front.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <map>
#include <stdexcept>

#include "host/core/box3d.h"
#include "host/core/classes.h"
#include "host/synth/layout.h"
#include "host/synth/random.h"

namespace odam::synth {
namespace {

Box3D box_of(const PlacedObject& o) {
  return {{o.base.x(), o.base.y(), o.base.z() + o.size.z() / 2.0}, {o.size.x(), o.size.y(), o.size.z()}, o.yaw};
}

bool pushed_under(const PlacedObject& chair, const PlacedObject& table) {
  return chair.class_id == 5 && table.class_id == 1 && chair.base.z() == 0 && table.base.z() == 0;
}

TEST(Layout, RoomsHoldFourToTwelveObjectsThatDoNotCollide) {
  std::array<int, kNumClasses> count{};
  int total = 0, sets = 0;
  const int rooms = 100;
  for (int r = 0; r < rooms; ++r) {
    const RoomLayout room = generate_layout(child_seed(7, uint64_t(r)));
    const auto& objs = room.objects;
    EXPECT_GE(objs.size(), 4u) << "room " << r;
    EXPECT_LE(objs.size(), 12u) << "room " << r;
    std::map<uint64_t, const PlacedObject*> by_style;
    for (size_t i = 0; i < objs.size(); ++i) {
      const PlacedObject& o = objs[i];
      EXPECT_EQ(o.instance, int(i) + 1);
      ++count[size_t(o.class_id)];
      ++total;
      EXPECT_TRUE(inside(o.footprint(), {0, 0}, room.extent.head<2>())) << "room " << r << " object " << i;
      EXPECT_LE(o.base.z() + o.size.z(), room.extent.z());
      // Members of a set share the style and the size.
      auto [it, fresh] = by_style.emplace(o.style, &o);
      if (!fresh) {
        EXPECT_EQ(it->second->class_id, o.class_id);
        EXPECT_EQ(it->second->size, o.size);
        ++sets;
      }
      for (size_t j = 0; j < i; ++j) {
        const PlacedObject& p = objs[j];
        const double overlap = odam::iou(box_of(o), box_of(p));
        const bool stacked = (o.base.z() > 0 && std::abs(o.base.z() - (p.base.z() + p.size.z())) < 1e-6) ||
                             (p.base.z() > 0 && std::abs(p.base.z() - (o.base.z() + o.size.z())) < 1e-6);
        EXPECT_TRUE(overlap == 0 || stacked) << "room " << r << ": objects " << j + 1 << " and " << i + 1 << " collide";
        if (stacked && overlap == 0 && o.base.z() > 0) {
          // It stands on it: its footprint overlaps the support's.
          EXPECT_GT(odam::footprint_overlap(box_of(o), box_of(p)), 0);
        }
      }
    }
  }
  std::string histogram;
  for (int c = 0; c < kNumClasses; ++c)
    histogram += std::string(kClassNames[size_t(c)]) + " " + std::to_string(count[size_t(c)]) + "  ";
  std::printf("%d rooms, %d objects: %s\n", rooms, total, histogram.c_str());
  // Balance: every class between 5% and 30% of all objects.
  for (int c = 0; c < kNumClasses; ++c) {
    EXPECT_GE(count[size_t(c)], total / 20) << kClassNames[size_t(c)] << ": " << histogram;
    EXPECT_LE(count[size_t(c)], total * 3 / 10) << kClassNames[size_t(c)] << ": " << histogram;
  }
  EXPECT_GT(sets, rooms) << "repetitive sets";
}

TEST(Layout, HeavyRoomsPushChairsUnderTablesAndPutCartonsInFront) {
  const int rooms = 100;
  int chairs = 0, chairs_under = 0, cartons = 0, rooms_with_cartons = 0;
  for (int r = 0; r < rooms; ++r) {
    const RoomLayout room = generate_layout(child_seed(7, uint64_t(r)), Occlusion::Heavy);
    const auto& objs = room.objects;
    EXPECT_GE(objs.size(), 4u) << "room " << r;
    EXPECT_LE(objs.size(), 12u) << "room " << r;
    for (size_t i = 0; i < objs.size(); ++i) {
      const PlacedObject& o = objs[i];
      EXPECT_TRUE(inside(o.footprint(), {0, 0}, room.extent.head<2>())) << "room " << r << " object " << i;
      bool under = false;
      for (size_t j = 0; j < objs.size(); ++j) {
        if (j == i) continue;
        const PlacedObject& p = objs[j];
        const double overlap = odam::iou(box_of(o), box_of(p));
        if (overlap == 0) continue;
        const bool stacked = (o.base.z() > 0 && std::abs(o.base.z() - (p.base.z() + p.size.z())) < 1e-6) ||
                             (p.base.z() > 0 && std::abs(p.base.z() - (o.base.z() + o.size.z())) < 1e-6);
        // Only a chair and the table it is pushed under may overlap.
        const bool chair_table = pushed_under(o, p) || pushed_under(p, o);
        EXPECT_TRUE(stacked || chair_table) << "room " << r << ": objects " << j + 1 << " and " << i + 1 << " collide";
        under = under || pushed_under(o, p);
      }
      chairs += o.class_id == 5;
      chairs_under += under;
    }
    int here = 0;
    for (const Clutter& c : room.clutter) {
      if (c.kind != ClutterKind::Carton) continue;
      ++here;
      EXPECT_EQ(c.base.z(), 0) << "room " << r;
      for (const PlacedObject& o : objs)
        EXPECT_FALSE(overlaps(c.footprint(), o.footprint(), 0))
            << "room " << r << ": a carton inside object " << o.instance;
    }
    cartons += here;
    rooms_with_cartons += here > 0;
  }
  std::printf("%d heavy rooms: %d of %d chairs pushed under a table, %d cartons in %d rooms\n", rooms, chairs_under,
              chairs, cartons, rooms_with_cartons);
  EXPECT_GT(chairs_under, chairs * 2 / 3) << "most chairs belong to tables, and those are pushed under";
  EXPECT_GT(rooms_with_cartons, rooms * 9 / 10);
}

TEST(Layout, OcclusionNamesParse) {
  EXPECT_EQ(parse_occlusion("normal"), Occlusion::Normal);
  EXPECT_EQ(parse_occlusion("heavy"), Occlusion::Heavy);
  EXPECT_THROW(parse_occlusion("some"), std::invalid_argument);
}

}  // namespace
}  // namespace odam::synth
