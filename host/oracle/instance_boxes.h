#pragma once
// Modal 2D boxes from an instance-id image: per id, the rectangle of the pixels holding it.
// Pixel (u, v) covers [u, u+1) x [v, v+1), so a box is [min u, min v, max u + 1, max v + 1] and
// a mask spanning the whole image has the box [0, 0, W, H] (the detector's convention).
#include <array>
#include <cstdint>
#include <vector>

#include "host/io/sequence.h"

namespace odam::oracle {

struct InstanceBox {
  int instance = 0;  // >= 1
  std::array<double, 4> box{};
  uint64_t pixels = 0;
};

// Every id other than 0 (background) present in the image, ascending.
std::vector<InstanceBox> instance_boxes(const io::InstanceImage& image);

}  // namespace odam::oracle
