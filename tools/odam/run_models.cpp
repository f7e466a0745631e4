#include "tools/odam/run_models.h"

#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "host/associator/config.h"
#include "host/detector/checkpoint_meta.h"
#include "host/io/assets.h"
#include "host/io/checkpoint.h"
#include "tools/odam/fit_args.h"

namespace odam::cli {

const std::vector<std::string> kModelFlags = {"no-optimization", "fp16-weights"};
const std::vector<std::string> kModelValued = {"detector",  "associator",     "config", "association", "representation",
                                               "prior",     "loss",       "short-side",     "max-size", "device",    "scale-prior",
                                               "min-frames", "box-sigma", "anchor", "anchor-size-rel", "floor"};
const char* const kModelOptionsHelp =
    "  --detector W          detector checkpoint (.pth/.safetensors); default assets/detector.pth\n"
    "  --associator W        associator checkpoint; default assets/associator.pth\n"
    "  --config YAML         associator config (layer lists, widths); default assets/associator.yaml when the\n"
    "                        associator is the bundled one, else the released defaults\n"
    "  --association gnn|iou the association GNN or the 3D-IoU rule (default: with the bundled models it maps\n"
    "                        better, docs/pipeline.md; the paper's pipeline and released checkpoints use gnn)\n"
    "  --representation R    cuboid (default: the detector's boxes are a cuboid's image bounds, docs/backend.md),\n"
    "                        superquadric (the paper's) or ellipsoid\n"
    "  --prior P             paper (default), released or none\n"
    "  --loss L              box-side loss: robust (default, Cauchy; docs/backend.md), gaussian (the paper's)\n"
    "                        or l1 (released)\n"
    "  --box-sigma PX        the box sides' noise sigma in pixels, for the robust and gaussian losses (default\n"
    "                        4.47: the paper's sigma^2 = 20 px^2)\n"
    "  --anchor detections|none  detections (default): the fit holds the detections' average yaw and keeps\n"
    "                        each size within --anchor-size-rel (default 0.05) of their average, so the boxes\n"
    "                        mostly move the centre; none: the paper's free fit (docs/backend.md)\n"
    "  --floor estimate|none  estimate: the floor's height from the map, and the objects of floor-standing\n"
    "                        classes that end near it refitted standing on it; none: the paper's fit\n"
    "                        (default estimate; docs/backend.md, \"The floor\")\n"
    "  --no-optimization     no back-end fit: every object keeps its detections' average\n"
    "  --min-frames N        leave objects seen in fewer than N frames out of the map (default 30; 1 keeps all,\n"
    "                        as released)\n"
    "  --short-side S, --max-size M   detector input size; default: the checkpoint's, else 800 / 1333\n"
    "  --fp16-weights        store the detector's gemm/conv weights as fp16\n"
    "  --scale-prior FILE    class scale prior; default assets/scale_prior.json\n"
    "  --device NAME|INDEX   Vulkan device (odam devices lists them)\n";

RunModels::RunModels(const Args& a) {
  const std::string association = a.get("association", "iou");
  if (association != "gnn" && association != "iou")
    throw std::invalid_argument("--association expects gnn or iou, got '" + association + "'");
  gnn = association == "gnn";
  backend::FitOptions defaults;
  // Both measured with the bundled detector (docs/backend.md, "The anchor" and "Super-quadric or cuboid").
  defaults.anchor = backend::Anchor::Detections;
  defaults.representation = backend::Representation::Cuboid;
  fit = fit_options(a, defaults);
  optimise = !a.has("no-optimization");
  floor.prior = backend::parse_floor_prior(a.get("floor", std::string(backend::name(floor.prior))));
  min_frames = a.get_positive("min-frames", uint32_t(min_frames));
  prior = backend::read_scale_prior(a.has("scale-prior") ? std::filesystem::path(a.get("scale-prior"))
                                                         : io::asset_path("scale_prior.json"));
  rt::DeviceOptions o;
  o.device = a.get("device");
  device = std::make_unique<rt::Device>(o);
}

void RunModels::load_detector(const Args& a) {
  const std::filesystem::path path = a.has("detector") ? std::filesystem::path(a.get("detector"))
                                                        : io::asset_path("detector.pth");
  const io::Checkpoint ckpt = io::read_checkpoint(path);
  detector::DetectorOptions options;
  options.fp16_weights = a.has("fp16-weights");
  options.profile = a.has("profile");
  detector = std::make_unique<detector::Detector>(*device, ckpt, options);
  detector_meta = detector::read_meta(ckpt);
  detector_run.detector = detector.get();
  detector_run.short_side = uint32_t(a.get_int_in("short-side", int(detector_meta.short_side), 1, kMaxDetectorInputSide));
  detector_run.max_size = uint32_t(a.get_int_in("max-size", int(detector_meta.max_size), 1, kMaxDetectorInputSide));
  detector_run.postprocess = detector::postprocess_options(detector_meta);
}

void RunModels::load_associator(const Args& a) {
  if (!gnn) return;
  const bool bundled = !a.has("associator");
  const std::filesystem::path path = bundled ? io::asset_path("associator.pth") : std::filesystem::path(a.get("associator"));
  associator::AssociatorConfig config;
  if (a.has("config"))
    config = associator::read_config(a.get("config"));
  else if (bundled && std::filesystem::exists(path.parent_path() / "associator.yaml"))
    config = associator::read_config(path.parent_path() / "associator.yaml");
  associator = std::make_unique<associator::Associator>(*device, io::read_checkpoint(path), config);
}

const backend::ScalePrior* RunModels::prior_or_null() const {
  return fit.prior == backend::PriorKind::None ? nullptr : &prior;
}

}  // namespace odam::cli
