#include "host/pipeline/preset.h"

#include <cmath>
#include <stdexcept>

namespace odam::pipeline {

PipelineSettings preset_settings(Preset p) {
  // src/processor.py and the back-end as released: the GNN, the mean super-quadric projected for
  // the tracks, one fit per object after the sequence (L1 box sides, the released prior, epsilon
  // starting at 0.9, objects of fewer than 10 views not optimised), merging, every object kept.
  PipelineSettings s;
  s.preset = p;
  s.association = Association::Gnn;
  s.track_box = TrackBox::Mean;
  s.gnn_checks = false;
  s.online_refits = false;
  s.fit.representation = backend::Representation::SuperQuadric;
  s.fit.loss = backend::LossKind::L1;
  s.fit.prior = backend::PriorKind::Released;
  s.fit.anchor = backend::Anchor::None;
  s.min_frames = 1;
  s.floor.prior = backend::FloorPrior::None;
  if (p == Preset::Released) return s;
  // Where the paper says otherwise: the Gaussian box term (sigma^2 = 20 px^2), the prior as
  // N(dims | mu0, Sigma0), and refits every 50 observations that the association then projects.
  s.track_box = TrackBox::Fit;
  s.online_refits = true;
  s.fit.loss = backend::LossKind::Gaussian;
  s.fit.prior = backend::PriorKind::Paper;
  if (p == Preset::Paper) return s;
  // odam's: each choice measured with the bundled models (docs/pipeline.md, "Presets").
  s.association = Association::Iou;
  s.gnn_checks = true;
  s.fit.representation = backend::Representation::Cuboid;
  s.fit.loss = backend::LossKind::Robust;
  s.fit.anchor = backend::Anchor::Detections;
  s.min_frames = 30;
  s.floor.prior = backend::FloorPrior::Estimate;
  return s;
}

std::string_view name(Preset p) {
  switch (p) {
    case Preset::Released: return "released";
    case Preset::Paper: return "paper";
    case Preset::Odam: return "odam";
  }
  return "?";
}

std::string_view name(Association a) { return a == Association::Gnn ? "gnn" : "iou"; }
std::string_view name(TrackBox b) { return b == TrackBox::Mean ? "released mean" : "online fit"; }

Preset parse_preset(std::string_view s) {
  for (Preset p : {Preset::Released, Preset::Paper, Preset::Odam})
    if (s == name(p)) return p;
  throw std::invalid_argument("--preset expects released, paper or odam, got '" + std::string(s) + "'");
}

Association parse_association(std::string_view s) {
  for (Association a : {Association::Gnn, Association::Iou})
    if (s == name(a)) return a;
  throw std::invalid_argument("--association expects gnn or iou, got '" + std::string(s) + "'");
}

nlohmann::ordered_json settings_json(const PipelineSettings& s) {
  return {{"preset", name(s.preset)},
          {"association", name(s.association)},
          {"track_box", name(s.track_box)},
          {"gnn_checks", s.gnn_checks},
          {"online_refits", s.online_refits},
          {"optimised", s.optimise},
          {"representation", backend::name(s.fit.representation)},
          {"loss", backend::name(s.fit.loss)},
          {"box_sigma2", s.fit.sigma2},
          {"short_weight", s.fit.short_weight},
          {"prior", backend::name(s.fit.prior)},
          {"anchor", backend::name(s.fit.anchor)},
          {"min_views", s.fit.min_views},
          {"floor", backend::name(s.floor.prior)},
          {"floor_slack", std::isfinite(s.floor.slack) ? nlohmann::ordered_json(s.floor.slack) : "inf"},
          {"min_frames", s.min_frames},
          {"min_seen_share", s.min_seen_share}};
}

std::string describe(const PipelineSettings& s) {
  const nlohmann::ordered_json settings = settings_json(s);
  std::string out;
  for (auto it = settings.begin(); it != settings.end(); ++it)
    out += "  " + it.key() + ": " + (it->is_string() ? it->get<std::string>() : it->dump()) + "\n";
  return out;
}

}  // namespace odam::pipeline
