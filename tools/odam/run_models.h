#pragma once
// The models and settings `odam run` and `odam ablate` share: the device, the detector (default
// assets/detector.pth) with its input size, the associator (assets/associator.pth with
// assets/associator.yaml when present), the class scale prior, and the pipeline's settings (a
// preset and the flags that override it), all from the command line.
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
#include "host/pipeline/preset.h"
#include "host/pipeline/run_sequence.h"
#include "host/pipeline/sequence_mapper.h"
#include "runtime/device.h"
#include "tools/odam/cli.h"

namespace odam::cli {

// The options below, for parse() and --help.
extern const std::vector<std::string> kModelFlags, kModelValued;
extern const char* const kModelOptionsHelp;

// --preset (default odam) overridden by --association, the fit options, --no-optimization,
// --floor and --min-frames.
pipeline::PipelineSettings pipeline_settings(const Args& a);

// --detector, else the bundled assets/detector.pth.
std::filesystem::path detector_path(const Args& a);

struct RunModels {
  std::unique_ptr<rt::Device> device;
  std::unique_ptr<detector::Detector> detector;        // null until load_detector()
  pipeline::DetectorRun detector_run;                  // the detector with its input size and yaw meaning
  detector::CheckpointMeta detector_meta;              // its odam_meta (or the released defaults)
  std::unique_ptr<associator::Associator> associator;  // null until load_associator()
  backend::ScalePrior prior;
  // --preset (default odam, host/pipeline/preset.h) with the flags' overrides.
  pipeline::PipelineSettings settings;

  // Device, prior and the settings from the arguments; the networks load on demand.
  explicit RunModels(const Args& a);
  void load_detector(const Args& a);
  // The associator, when the settings associate with the GNN or `always`.
  void load_associator(const Args& a, bool always = false);
  const backend::ScalePrior* prior_or_null() const;
  // The mapper's options: these settings, the loaded associator.
  pipeline::MapperOptions mapper_options() const;
};

}  // namespace odam::cli
