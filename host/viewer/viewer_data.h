#pragma once
// What map.html shows, as the one JSON object its script reads (docs/viewer.md): the map's
// objects with their surface meshes, the ground-truth boxes with which object took each at the
// evaluation thresholds, the camera path with the image of each frame, and the evaluation table.
#include <Eigen/Core>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "host/backend/mapped_object.h"
#include "host/eval/protocol.h"

namespace odam::viewer {

struct ViewerFrame {
  uint32_t id = 0;
  std::string stem;
  Eigen::Matrix4d t_wc = Eigen::Matrix4d::Identity();  // camera-to-world
  std::string image;     // the frame's picture as a URL relative to the page; "" when none
  bool frustum = false;  // drawn as a clickable frustum (the others only make up the path)
};

struct ViewerCamera {
  Eigen::Matrix3d k = Eigen::Matrix3d::Identity();
  uint32_t width = 0, height = 0;
};

struct ViewerInput {
  std::string title;
  nlohmann::ordered_json meta = nlohmann::ordered_json::object();  // map.json's "meta"
  std::span<const backend::MappedObject> objects;
  std::span<const eval::GroundTruth> ground_truth;  // empty: no boxes and no table
  std::vector<ViewerFrame> frames;                  // empty: no camera path
  std::optional<ViewerCamera> camera;               // needed for frustums
};

// Throws Error when the ground truth names several scenes (a map is of one).
nlohmann::ordered_json viewer_data(const ViewerInput& input);

}  // namespace odam::viewer
