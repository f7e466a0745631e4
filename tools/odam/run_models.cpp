#include "tools/odam/run_models.h"

#include <cstdio>
#include <filesystem>
#include <limits>
#include <stdexcept>

#include "host/associator/config.h"
#include "host/detector/checkpoint_meta.h"
#include "host/io/assets.h"
#include "host/io/checkpoint.h"
#include "tools/odam/fit_args.h"

namespace odam::cli {

const std::vector<std::string> kModelFlags = {"no-optimization", "fp16-weights", "gnn-padded-windows"};
const std::vector<std::string> kModelValued = {
    "preset", "detector",        "associator", "config",       "association", "representation", "prior",
    "loss",   "short-side",      "max-size",   "device",       "scale-prior", "min-frames",     "box-sigma",
    "anchor", "anchor-size-rel", "floor",      "short-weight", "floor-slack", "gnn-checks",     "min-seen-share"};
const char* const kModelOptionsHelp =
    "  --preset P            released, paper or odam (default): every setting of the pipeline at once\n"
    "                        (docs/pipeline.md, \"Presets\"); the options below override single settings\n"
    "  --detector W          detector checkpoint (.pth/.safetensors); default assets/detector.pth\n"
    "  --associator W        associator checkpoint; default assets/associator.pth\n"
    "  --config YAML         associator config (layer lists, widths); default assets/associator.yaml when the\n"
    "                        associator is the bundled one, else the released defaults\n"
    "  --association gnn|iou the association GNN (released, paper) or the 3D-IoU rule (odam: the same map\n"
    "                        as the checked GNN with the bundled models, at a fraction of the cost;\n"
    "                        docs/pipeline.md)\n"
    "  --gnn-checks on|off   on (odam): a GNN attachment needs the track's class and an overlapping box, and\n"
    "                        the detections the GNN leaves are matched by 3D IoU to the tracks it left free;\n"
    "                        off (released, paper): the released decision rule alone (docs/associator.md)\n"
    "  --gnn-padded-windows  the GNN's fuser over the released padded windows (100 rows a track) instead of\n"
    "                        the packed ones: the same result to rounding, slower (docs/associator.md)\n"
    "  --representation R    superquadric (released, paper), cuboid (odam: an exact box, whose corners bound\n"
    "                        its image as the detector's boxes do, docs/backend.md), rounded-cuboid (the\n"
    "                        super-quadric held at e = 0.2) or ellipsoid\n"
    "  --prior P             released (released), paper (paper, odam) or none\n"
    "  --loss L              box-side loss: l1 (released), gaussian (paper) or robust (odam: Cauchy;\n"
    "                        docs/backend.md)\n"
    "  --box-sigma PX        the box sides' noise sigma in pixels, for the robust and gaussian losses (default\n"
    "                        4.47: the paper's sigma^2 = 20 px^2)\n"
    "  --short-weight W      a box side inside the object's projection (cut short by an occluder or the border)\n"
    "                        costs W times one outside it, 0..1 (default 1: symmetric, as released)\n"
    "  --anchor detections|none  detections (odam): the fit holds the detections' average yaw and keeps each\n"
    "                        size within --anchor-size-rel (default 0.05) of their average, so the boxes\n"
    "                        mostly move the centre; none (released, paper): the free fit (docs/backend.md)\n"
    "  --floor estimate|none  estimate (odam): the floor's height from the map, and the objects of\n"
    "                        floor-standing classes that end near it refitted standing on it; none (released,\n"
    "                        paper) (docs/backend.md, \"The floor\")\n"
    "  --floor-slack C       keep an object's refit on the floor only if it raises its box term by at most C\n"
    "                        per view (default 1; 0.3 for modal boxes; inf: always keep it)\n"
    "  --no-optimization     no back-end fit: every object keeps its detections' average\n"
    "  --min-frames N        leave objects seen in fewer than N frames out of the map (odam 30; released and\n"
    "                        paper 1, every object kept)\n"
    "  --min-seen-share S    ... but keep one seen in at least 5 frames and in at least S (0..1) of the frames\n"
    "                        that had it in view (default 0: off; 0.5 suits exact or modal detections,\n"
    "                        docs/pipeline.md, \"Short objects\")\n"
    "  --short-side S, --max-size M   detector input size; default: the checkpoint's, else 800 / 1333\n"
    "  --fp16-weights        store the detector's gemm/conv weights as fp16\n"
    "  --scale-prior FILE    class scale prior; default assets/scale_prior.json\n"
    "  --device NAME|INDEX   Vulkan device (odam devices lists them)\n";

pipeline::PipelineSettings pipeline_settings(const Args& a) {
  pipeline::PipelineSettings s = pipeline::preset_settings(pipeline::parse_preset(a.get("preset", "odam")));
  if (a.has("association")) s.association = pipeline::parse_association(a.get("association"));
  if (a.has("gnn-checks")) {
    const std::string v = a.get("gnn-checks");
    if (v != "on" && v != "off") throw std::invalid_argument("--gnn-checks expects on or off, got '" + v + "'");
    s.gnn_checks = v == "on";
  }
  s.fit = fit_options(a, s.fit);
  if (a.has("no-optimization")) s.optimise = false;
  if (a.has("floor")) s.floor.prior = backend::parse_floor_prior(a.get("floor"));
  if (a.has("floor-slack"))
    s.floor.slack = a.get("floor-slack") == "inf"
                        ? std::numeric_limits<double>::infinity()
                        : a.get_real("floor-slack", 0, 0, 1e6, "a cost per view >= 0, or inf");
  s.min_frames = a.get_positive("min-frames", uint32_t(s.min_frames));
  s.min_seen_share = a.get_real("min-seen-share", s.min_seen_share, 0, 1, "a share of frames in 0..1");
  return s;
}

RunModels::RunModels(const Args& a) : settings(pipeline_settings(a)) {
  prior = backend::read_scale_prior(a.has("scale-prior") ? std::filesystem::path(a.get("scale-prior"))
                                                         : io::asset_path("scale_prior.json"));
  rt::DeviceOptions o;
  o.device = a.get("device");
  device = std::make_unique<rt::Device>(o);
}

std::filesystem::path detector_path(const Args& a) {
  return a.has("detector") ? std::filesystem::path(a.get("detector")) : io::asset_path("detector.pth");
}

void RunModels::load_detector(const Args& a) {
  const io::Checkpoint ckpt = io::read_checkpoint(detector_path(a));
  detector::DetectorOptions options;
  options.fp16_weights = a.has("fp16-weights");
  options.profile = a.has("profile");
  detector = std::make_unique<detector::Detector>(*device, ckpt, options);
  detector_meta = detector::read_meta(ckpt);
  detector_run.detector = detector.get();
  detector_run.short_side =
      uint32_t(a.get_int_in("short-side", int(detector_meta.short_side), 1, kMaxDetectorInputSide));
  detector_run.max_size = uint32_t(a.get_int_in("max-size", int(detector_meta.max_size), 1, kMaxDetectorInputSide));
  detector_run.postprocess = detector::postprocess_options(detector_meta);
}

void RunModels::load_associator(const Args& a, bool always) {
  if (!always && settings.association != pipeline::Association::Gnn) return;
  const bool bundled = !a.has("associator");
  const std::filesystem::path path =
      bundled ? io::asset_path("associator.pth") : std::filesystem::path(a.get("associator"));
  associator::AssociatorConfig config;
  if (a.has("config"))
    config = associator::read_config(a.get("config"));
  else if (bundled && std::filesystem::exists(path.parent_path() / "associator.yaml"))
    config = associator::read_config(path.parent_path() / "associator.yaml");
  associator::AssociatorOptions options;
  options.packed = !a.has("gnn-padded-windows");
  associator = std::make_unique<associator::Associator>(*device, io::read_checkpoint(path), config, options);
}

const backend::ScalePrior* RunModels::prior_or_null() const {
  return settings.fit.prior == backend::PriorKind::None ? nullptr : &prior;
}

pipeline::MapperOptions RunModels::mapper_options() const {
  pipeline::MapperOptions mo;
  mo.gnn = associator.get();
  mo.settings = settings;
  return mo;
}

}  // namespace odam::cli
