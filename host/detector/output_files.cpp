#include "host/detector/output_files.h"

#include <nlohmann/json.hpp>

#include "host/core/classes.h"
#include "host/io/atomic_file.h"

namespace odam::detector {

nlohmann::json detections_to_json(const std::vector<Detection>& detections, uint32_t width, uint32_t height,
                                  const Eigen::Matrix3d& k) {
  nlohmann::json list = nlohmann::json::array();
  for (const Detection& d : detections)
    list.push_back({{"query", d.query},
                    {"class_id", d.class_id},
                    {"class", class_name(d.class_id)},
                    {"score", d.score},
                    {"box", d.box},
                    {"center", d.center},
                    {"size", d.size},
                    {"yaw", d.yaw},
                    {"depth", d.depth}});
  nlohmann::json km = nlohmann::json::array();
  for (int r = 0; r < 3; ++r) km.push_back({k(r, 0), k(r, 1), k(r, 2)});
  return {{"image", {{"width", width}, {"height", height}}}, {"K", km}, {"detections", list}};
}

}  // namespace odam::detector
