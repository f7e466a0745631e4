#pragma once
// Ranges beyond which a number in odam's input is corrupt rather than data (docs/reliability.md).
// Readers refuse such a value, naming its field; a sequence skips such a pose with a warning.

namespace odam {

// Metres from the origin, for poses and object centres: beyond it float32, which the networks'
// inputs are, resolves less than a centimetre, and a pose translated by 1e12 m is a broken file.
inline constexpr double kMaxDistance = 1e5;
// Metres, for an object's extent: a building is smaller.
inline constexpr double kMaxObjectSize = 1e3;
// Radians, for a yaw or an angle-axis: reduced to one turn, 1e308 rad keeps none of its digits.
inline constexpr double kMaxAngle = 1e3;
// Pixels, for a box corner: a million times the widest image odam reads would still be absurd.
inline constexpr double kMaxPixelCoordinate = 1e6;

}  // namespace odam
