#pragma once
// Every setting of the mapping pipeline in one place, and the three presets (docs/pipeline.md,
// "Presets"):
//   released  the released code's pipeline, setting for setting;
//   paper     the paper where it differs from the released code;
//   odam      odam's default, each deviation from released measured (docs/pipeline.md).
// `odam run` and `odam ablate` start from a preset and let their flags override single settings;
// the library's SequenceMapper reads the result.
#include <cstddef>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

#include "host/backend/fit_options.h"
#include "host/backend/floor.h"

namespace odam::pipeline {

enum class Preset { Released, Paper, Odam };

enum class Association {
  Gnn,  // the association GNN with the released decision rule
  Iou,  // the 3D-IoU baseline (host/mapping/iou_association.h)
};

// What the GNN's track rows project into the current frame.
enum class TrackBox {
  Mean,  // the released _prepare_tracks: the plain mean as a super-quadric, epsilon 0.9
  Fit,   // the back-end's latest online fit, before it the quarter-turn-aware mean
};

struct PipelineSettings {
  Preset preset = Preset::Odam;
  Association association = Association::Iou;
  TrackBox track_box = TrackBox::Fit;
  // The GNN's decisions checked by 3D IoU, with it as the fallback (host/mapping/tracker.h,
  // GnnOptions::checks); odam's only.
  bool gnn_checks = true;
  bool online_refits = true;  // refit every 50 new observations while the sequence runs (the paper)
  backend::FitOptions fit;  // representation, prior, loss, anchor, minimum views, ...; `iterations`: the final solve's
  bool optimise = true;     // false: no back-end fit at all, every object keeps its detector average
  size_t min_frames = 1;    // objects seen in fewer frames are left out of the map
  // ... unless seen in this share of the frames they were in view (backend::SequenceOptions)
  double min_seen_share = 0;
  backend::FloorOptions floor;
};

// The preset's settings, none overridden.
PipelineSettings preset_settings(Preset p);

std::string_view name(Preset p);
std::string_view name(Association a);
std::string_view name(TrackBox b);
Preset parse_preset(std::string_view s);  // throws std::invalid_argument listing the choices
Association parse_association(std::string_view s);

// The settings as map.json's meta writes them (the preset first, then every setting).
nlohmann::ordered_json settings_json(const PipelineSettings& s);
// The same, one "  name: value" line each, for --help.
std::string describe(const PipelineSettings& s);

}  // namespace odam::pipeline
