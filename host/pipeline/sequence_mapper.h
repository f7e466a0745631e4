#pragma once
// ODAM's mapping over one sequence, frame by frame: the frame's detections are associated with
// the map's tracks (the GNN, or the 3D-IoU baseline), the back-end refits tracks while the
// sequence runs and the association projects those fits; at the end every track gets a full
// solve, split tracks are merged and the merged objects are fitted again (host/backend/).
#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <nlohmann/json.hpp>
#include <span>
#include <vector>

#include "host/associator/associator.h"
#include "host/backend/mapped_object.h"
#include "host/backend/online.h"
#include "host/backend/scale_prior.h"
#include "host/backend/sequence_end.h"
#include "host/core/camera.h"
#include "host/detector/postprocess.h"
#include "host/mapping/tracker.h"
#include "host/pipeline/preset.h"
#include "host/pipeline/run_profile.h"

namespace odam::pipeline {

struct MapperOptions {
  // The association GNN, used when settings.association is Gnn (required then). Must outlive
  // the mapper.
  associator::Associator* gnn = nullptr;
  // Instead of either association: detections join the track of their ground-truth instance (the
  // ablation that separates association errors from detection errors; add_frame then needs
  // instances).
  bool by_instance = false;
  // Association, track box, back-end and output filter (host/pipeline/preset.h); odam's preset
  // unless told.
  PipelineSettings settings = preset_settings(Preset::Odam);
};

// For the association accuracy: the track each detection of a frame joined or started (-1:
// dropped), beside its ground-truth instance (kNoInstance when unknown).
struct FrameAssignment {
  uint32_t frame = 0;
  std::vector<int> tracks;
  std::vector<int> instances;
};

struct MapResult {
  std::vector<backend::MappedObject> objects;
  std::vector<FrameAssignment> assignments;
  size_t tracks = 0;       // before merging
  mapping::GnnCounts gnn;  // zero unless the GNN associated
};

// What map.json's meta says of a run: every setting, the tracks before merging and, where the
// GNN associated, its counts ("gnn": attached, gate_refused, iou_attached).
nlohmann::ordered_json map_meta(const PipelineSettings& s, const MapResult& r);

class SequenceMapper {
 public:
  // `prior` may be null (no prior term); `profile` may be null.
  SequenceMapper(const CameraModel& camera, const backend::ScalePrior* prior, MapperOptions options,
                 RunProfile* profile = nullptr);
  ~SequenceMapper();

  // One frame, in sequence order. `instances` is empty or one id per detection.
  void add_frame(uint32_t frame, const Eigen::Matrix4d& t_wc, std::span<const Detection> detections,
                 std::span<const int> instances = {});
  size_t tracks() const;

  // The final solve, merging and re-fit. Call once, after the last frame.
  MapResult finish();

 private:
  CameraModel camera_;
  const backend::ScalePrior* prior_;
  MapperOptions options_;
  RunProfile* profile_;
  std::unique_ptr<mapping::Tracker> tracker_;
  std::unique_ptr<backend::OnlineFitter> online_;
  backend::FramePoses poses_;  // used when there is no online fitter
  std::vector<FrameAssignment> assignments_;
};

}  // namespace odam::pipeline
