#include "host/detector/output_files.h"

#include <unistd.h>

#include <array>
#include <fstream>
#include <nlohmann/json.hpp>

#include "runtime/error.h"

namespace odam::detector {

std::string class_name(uint32_t class_id) {
  static constexpr std::array<const char*, 8> names = {"display", "table", "bathtub", "trashbin",
                                                       "sofa",    "chair", "cabinet", "bookshelf"};
  return class_id < names.size() ? names[class_id] : "class_" + std::to_string(class_id);
}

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

void write_json_file(const std::filesystem::path& path, const nlohmann::json& j) {
  const std::filesystem::path tmp = path.string() + ".tmp" + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << j.dump() << '\n';
    out.close();
    if (!out) {
      std::error_code ec;
      std::filesystem::remove(tmp, ec);
      throw rt::Error(path.string() + ": cannot write the file");
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    const std::string why = ec.message();
    std::filesystem::remove(tmp, ec);
    throw rt::Error(path.string() + ": cannot rename the finished file into place: " + why);
  }
}

}  // namespace odam::detector
