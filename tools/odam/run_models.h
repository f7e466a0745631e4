#pragma once
// The models and settings `odam run` and `odam ablate` share: the device, the detector (default
// assets/detector.pth) with its input size, the associator (assets/associator.pth with
// assets/associator.yaml when present), the class scale prior, and the back-end options, all
// from the command line.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "host/associator/associator.h"
#include "host/backend/fit_options.h"
#include "host/backend/floor.h"
#include "host/backend/scale_prior.h"
#include "host/detector/checkpoint_meta.h"
#include "host/detector/detector.h"
#include "host/pipeline/run_sequence.h"
#include "runtime/device.h"
#include "tools/odam/cli.h"

namespace odam::cli {

// The options below, for parse() and --help.
extern const std::vector<std::string> kModelFlags, kModelValued;
extern const char* const kModelOptionsHelp;

struct RunModels {
  std::unique_ptr<rt::Device> device;
  std::unique_ptr<detector::Detector> detector;  // null until load_detector()
  pipeline::DetectorRun detector_run;            // the detector with its input size and yaw meaning
  detector::CheckpointMeta detector_meta;        // its odam_meta (or the released defaults)
  std::unique_ptr<associator::Associator> associator;  // null until load_associator()
  backend::ScalePrior prior;
  backend::FitOptions fit;
  bool gnn = false, optimise = true;  // --association (default iou, docs/pipeline.md), --no-optimization
  size_t min_frames = 30;             // --min-frames (docs/pipeline.md)
  backend::FloorOptions floor{.prior = backend::FloorPrior::Estimate};  // --floor (docs/backend.md)

  // Device, prior and the fit options from the arguments; the networks load on demand.
  explicit RunModels(const Args& a);
  void load_detector(const Args& a);
  void load_associator(const Args& a);
  const backend::ScalePrior* prior_or_null() const;
};

}  // namespace odam::cli
