#pragma once
// The pictures `odam run` writes: frames with the map's boxes projected into them, and a
// top-down plot of the map (with the ground truth and the camera path when given). Images are
// encoded by file extension (.jpg, .png) and written atomically.
#include <Eigen/Geometry>
#include <cstdint>
#include <filesystem>
#include <span>
#include <vector>

#include "host/core/box3d.h"
#include "host/detector/preprocess.h"
#include "host/io/image.h"

namespace odam::pipeline {

// What the drawings need of a map object: its box, class and id.
struct ObjectView {
  Box3D box;
  int class_id = -1;
  uint32_t id = 0;
};

// Each object's 12 box edges (clipped at 0.05 m in front of the camera) in its class colour,
// labelled "id class" at the top of the box. K: 3x3 of this image; T_wc camera-to-world.
void draw_boxes(io::RgbImage& frame, std::span<const ObjectView> objects, const Eigen::Matrix3d& k,
                const Eigen::Matrix4d& t_wc);

struct TopdownInput {
  std::span<const ObjectView> objects;           // filled footprints in class colours, with ids
  std::span<const ObjectView> ground_truth;      // outlines in grey (class_id ignored)
  std::span<const Eigen::Vector3d> camera_path;  // world positions, drawn as a polyline
};
// North-up plot of the xy plane, a class legend; `size` px on the longer side. The grid is 1 m,
// or 10 m, 100 m, ... when a plot that large would put its lines closer than 8 px.
io::RgbImage draw_topdown(const TopdownInput& in, int size = 800);

}  // namespace odam::pipeline
