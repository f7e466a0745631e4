#pragma once
// The floor prior (docs/backend.md, "The floor"): indoors, most objects stand on one floor. The
// floor's height is taken from the map itself, the median of the bottoms of the objects whose
// class stands on floors, and those of them that end near it are refitted with their lowest
// point pulled onto it. The world frame's +z is up, as everywhere in the back-end.
#include <cstdint>
#include <limits>
#include <optional>
#include <span>

#include "host/backend/mapped_object.h"

namespace odam::backend {

enum class FloorPrior {
  None,      // the paper's fit
  Estimate,  // the floor height estimated from the map, and a floor term for the objects near it
};

struct FloorOptions {
  FloorPrior prior = FloorPrior::None;
  size_t min_objects = 3;  // fewer floor-standing objects: no floor estimate, no floor term
  double gate = 0.4;       // m: objects whose bottom is farther from the floor are left free
  // The refit standing on the floor is kept only if it raises the box term's cost by at most this
  // much per usable view (docs/backend.md, "The floor"): boxes that disagree with the floor, such
  // as boxes cut short by an occluder, or a floor estimated wrong, keep the object where they put
  // it. Infinity: always kept. 1, a guard against gross disagreement only, was chosen on the
  // tuning rooms; 0.3 suits detectors of modal boxes (docs/backend.md, "The slack").
  double slack = 1;
};  // the refit's sigma is the fit's own, FitOptions::floor_sigma

// Whether the floored refit `floored` of an object (warm started from its fit without the floor)
// is kept: its box cost rose from its start by at most slack per usable view.
bool keep_floor_refit(const FitResult& floored, double slack);

// The evaluation classes that stand on the floor: all but display (id 0). Other ids: no.
bool stands_on_floor(uint32_t class_id);

// The lowest point of the object's fitted box.
double bottom_of(const MappedObject& o);

// The median bottom of the objects that stand on floors; none with fewer than min_objects.
std::optional<double> estimate_floor(std::span<const MappedObject> map, size_t min_objects);

// Whether the floor term applies to o: a floor-standing class, its bottom within gate.
bool near_floor(const MappedObject& o, double floor, double gate);

std::string_view name(FloorPrior f);
FloorPrior parse_floor_prior(std::string_view s);  // throws std::invalid_argument listing the choices

}  // namespace odam::backend
