#include "host/pipeline/sequence_mapper.h"

#include <limits>
#include <optional>
#include <stdexcept>

#include "host/core/camera.h"
#include "host/eval/association.h"

namespace odam::pipeline {

namespace {

// Keeps the detector average: no track has enough views to be optimised.
backend::FitOptions without_optimisation(backend::FitOptions o) {
  o.min_views = std::numeric_limits<int>::max();
  return o;
}

}  // namespace

nlohmann::ordered_json map_meta(const PipelineSettings& s, const MapResult& r) {
  nlohmann::ordered_json meta = settings_json(s);
  meta["tracks"] = r.tracks;
  if (r.gnn.attached + r.gnn.gate_refused + r.gnn.iou_attached > 0)
    meta["gnn"] = {
        {"attached", r.gnn.attached}, {"gate_refused", r.gnn.gate_refused}, {"iou_attached", r.gnn.iou_attached}};
  return meta;
}

SequenceMapper::SequenceMapper(const CameraModel& camera, const backend::ScalePrior* prior, MapperOptions options,
                               RunProfile* profile)
    : camera_(camera), prior_(prior), options_(options), profile_(profile) {
  const PipelineSettings& s = options_.settings;
  if (options_.by_instance) {
    tracker_ = std::make_unique<mapping::Tracker>(mapping::ByInstance{});
  } else if (s.association == Association::Gnn) {
    associator::Associator* gnn = options_.gnn;
    if (!gnn) throw std::invalid_argument("SequenceMapper: GNN association without an associator");
    tracker_ =
        std::make_unique<mapping::Tracker>([gnn](std::span<const associator::Track> t,
                                                 std::span<const associator::Observation> d) { return gnn->run(t, d); },
                                           mapping::GnnOptions{.checks = s.gnn_checks});
  } else {
    tracker_ = std::make_unique<mapping::Tracker>();
  }
  if (s.optimise && s.online_refits) {
    backend::OnlineOptions online;
    online.fit = s.fit;  // the final fit's objective, with the online refits' few iterations
    online.fit.iterations = backend::OnlineOptions::few_iterations().iterations;
    online_ = std::make_unique<backend::OnlineFitter>(tracker_->store(), camera_, prior_, online);
  }
  const mapping::TrackStore& store = tracker_->store();
  if (s.track_box == TrackBox::Mean) {
    tracker_->set_estimates([&store](size_t track) { return mapping::released_estimate(store.tracks()[track]); });
  } else if (online_) {
    const backend::OnlineFitter* fitter = online_.get();
    tracker_->set_estimates([fitter](size_t track) { return fitter->estimate(track); });
  }
}

SequenceMapper::~SequenceMapper() = default;

size_t SequenceMapper::tracks() const { return tracker_->store().size(); }

void SequenceMapper::add_frame(uint32_t frame, const Eigen::Matrix4d& t_wc, std::span<const Detection> detections,
                               std::span<const int> instances) {
  FrameAssignment a{frame, {}, {}};
  {
    std::optional<RunProfile::Scope> scope;
    if (profile_)
      scope.emplace(*profile_, options_.by_instance                                ? "association: ground truth"
                               : options_.settings.association == Association::Gnn ? "association: GNN"
                                                                                   : "association: 3D IoU");
    a.tracks = tracker_->step({frame, detections, t_wc, camera_, instances});
  }
  a.instances.assign(instances.begin(), instances.end());
  a.instances.resize(a.tracks.size(), kNoInstance);
  assignments_.push_back(std::move(a));
  if (!online_) {
    poses_.set(frame, t_wc);  // the online fitter records the poses itself
    return;
  }
  std::optional<RunProfile::Scope> scope;
  if (profile_) scope.emplace(*profile_, "back-end: online refits");
  online_->after_frame(frame, t_wc);
}

MapResult SequenceMapper::finish() {
  std::optional<RunProfile::Scope> scope;
  if (profile_) scope.emplace(*profile_, "back-end: final, merge, refit");
  backend::SequenceOptions end;
  const PipelineSettings& s = options_.settings;
  end.fit = s.optimise ? s.fit : without_optimisation(s.fit);
  end.min_frames = s.min_frames;
  end.min_seen_share = s.min_seen_share;
  end.floor = s.floor;
  MapResult r;
  r.tracks = tracker_->store().size();
  r.gnn = tracker_->gnn_counts();
  r.objects = backend::finish_sequence(tracker_->store(), online_ ? online_->poses() : poses_, camera_, prior_, end,
                                       online_.get());
  r.assignments = std::move(assignments_);
  return r;
}

}  // namespace odam::pipeline
