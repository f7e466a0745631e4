#include "host/pipeline/run_outputs.h"

#include "host/backend/gltf_file.h"
#include "host/backend/map_file.h"
#include "host/backend/ply_file.h"
#include "host/io/file.h"
#include "host/io/image.h"
#include "host/pipeline/drawing.h"
#include "host/viewer/map_page.h"

namespace odam::pipeline {

namespace {

std::vector<ObjectView> views(std::span<const backend::MappedObject> objects) {
  std::vector<ObjectView> out;
  for (const auto& o : objects) out.push_back({o.fit.box, int(o.class_id), o.id});
  return out;
}

}  // namespace

void write_map_files(const std::filesystem::path& dir, std::span<const backend::MappedObject> objects,
                     const nlohmann::ordered_json& meta) {
  io::create_folder(dir);
  // The objects whose last fit the guard rails refused (host/backend/fit.h), by reason, and the
  // floor prior's refits (host/backend/floor.h), kept or refused by its slack.
  nlohmann::ordered_json full = meta, rejected = nlohmann::ordered_json::object();
  int floor_kept = 0, floor_refused = 0;
  for (const auto& o : objects) {
    if (o.fit.rejected != backend::Rejection::None) {
      auto& n = rejected[std::string(backend::name(o.fit.rejected))];
      n = n.is_null() ? 1 : n.get<int>() + 1;
    }
    floor_kept += o.floor == backend::FloorRefit::Kept;
    floor_refused += o.floor == backend::FloorRefit::Refused;
  }
  full["fits_rejected"] = rejected;
  full["floor_refits"] = {{"kept", floor_kept}, {"refused", floor_refused}};
  backend::write_map(dir / "map.json", objects, full);
  backend::write_ply(dir / "objects.ply", objects);
  backend::write_glb(dir / "objects.glb", objects);
}

void write_pictures(const std::filesystem::path& dir, const io::Sequence& sequence,
                    std::span<const backend::MappedObject> objects, std::span<const eval::GroundTruth> ground_truth,
                    const OutputOptions& options) {
  const std::vector<ObjectView> map = views(objects);
  std::vector<ObjectView> gt;
  for (const auto& g : ground_truth) gt.push_back({g.box, g.class_id, 0});
  std::vector<Eigen::Vector3d> path;
  for (const auto& f : sequence.frames()) path.push_back(f.t_wc.block<3, 1>(0, 3));
  io::create_folder(dir);
  io::write_image(dir / "topdown.png", draw_topdown({map, gt, path}));
  if (options.overlay_every > 0) {
    io::create_folder(dir / "overlays");
    for (size_t k = 0; k < sequence.size(); k += options.overlay_every) {
      io::RgbImage frame = sequence.load_rgb(k);
      draw_boxes(frame, map, sequence.k(), sequence.frames()[k].t_wc);
      io::write_image(dir / "overlays" / (sequence.frames()[k].stem + ".jpg"), frame);
    }
  }
  // After the overlays, which its frames show.
  viewer::write_map_page(dir / "map.html", {.title = sequence.name(), .objects = objects, .ground_truth = ground_truth},
                         &sequence, dir / "overlays");
}

}  // namespace odam::pipeline
