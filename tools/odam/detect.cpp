// odam detect: the detector on one image, with its raw outputs and post-processed detections.
#include <cstdio>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "host/core/classes.h"
#include "host/detector/checkpoint_meta.h"
#include "host/detector/detector.h"
#include "host/detector/output_files.h"
#include "host/detector/preprocess.h"
#include "host/io/checkpoint.h"
#include "host/io/file.h"
#include "host/io/image.h"
#include "host/io/image_header.h"
#include "host/io/intrinsics.h"
#include "host/io/json_file.h"
#include "runtime/device.h"
#include "tools/odam/cli.h"

namespace odam::cli {

int cmd_detect(const std::vector<std::string>& argv) {
  const Args a = parse(argv, {"help", "fp16-weights"},
                       {"weights", "image", "short-side", "max-size", "raw", "json", "device", "intrinsics"});
  if (a.has("help")) {
    std::printf(
        "usage: odam detect --weights W --image IMG [--short-side S --max-size M] [--raw R.json] [--json D.json]\n"
        "                   [--intrinsics K.txt] [--device NAME|INDEX] [--fp16-weights]\n"
        "Runs ODAM's detector (a DETR checkpoint, .pth or .safetensors) on one image and prints its detections.\n"
        "  --short-side, --max-size  resize so the shorter side is S and the longer at most M, bilinear (default: the\n"
        "                            checkpoint's odam_meta, else 800 and 1333); an image of that size is not "
        "resampled\n"
        "  --raw R.json              the last decoder layer's per-query outputs before post-processing: pred_logits,\n"
        "                            pred_boxes (cxcywh normalised), pred_angle, pred_offset, pred_size, pred_depth\n"
        "  --json D.json             the detections (score > 0.6 or odam_meta's threshold, 3D and 2D NMS, at most 30;\n"
        "                            docs/detector.md)\n"
        "  --fp16-weights            store gemm/conv weights as fp16: half the memory (parity: docs/detector.md)\n"
        "  --intrinsics K.txt        4x4 (ScanNet intrinsic_color.txt) or 3x3 K of the original image; default:\n"
        "                            ScanNet's colour camera scaled to the image size\n");
    return kExitOk;
  }
  if (!a.positional.empty()) throw std::invalid_argument("unexpected argument '" + a.positional[0] + "'");
  if (!a.has("weights")) throw std::invalid_argument("--weights W is required");
  if (!a.has("image")) throw std::invalid_argument("--image IMG is required");
  for (const char* k : {"json", "raw"})
    if (a.has(k)) io::check_output_file(a.get(k));
  io::read_image_header(a.get("image"));  // a huge declared size is refused before decoding
  const io::RgbImage image = io::load_rgb(a.get("image"));
  const Eigen::Matrix3d k = a.has("intrinsics") ? io::read_intrinsics(a.get("intrinsics"))
                                                : io::default_intrinsics(image.width, image.height);
  const io::Checkpoint ckpt = io::read_checkpoint(a.get("weights"));
  const detector::CheckpointMeta meta = detector::read_meta(ckpt);
  const uint32_t short_side = uint32_t(a.get_int_in("short-side", int(meta.short_side), 1, kMaxDetectorInputSide));
  const uint32_t max_size = uint32_t(a.get_int_in("max-size", int(meta.max_size), 1, kMaxDetectorInputSide));
  rt::DeviceOptions o;
  o.device = a.get("device");
  rt::Device dev(o);
  for (const auto& n : dev.notes()) std::fprintf(stderr, "odam detect: note: %s\n", n.c_str());
  detector::DetectorOptions options;
  options.fp16_weights = a.has("fp16-weights");
  detector::Detector det(dev, ckpt, options);

  const detector::NetworkInput input = detector::preprocess(image, short_side, max_size);
  const detector::RawOutputs raw = det.run(input.nhwc, input.height, input.width);
  const auto detections = detector::postprocess(raw, image.width, image.height, k, detector::postprocess_options(meta));

  if (a.has("raw")) io::write_json_file(a.get("raw"), detector::raw_to_json(raw));
  if (a.has("json"))
    io::write_json_file(a.get("json"), detector::detections_to_json(detections, image.width, image.height, k));
  std::printf("%s; input %ux%u (WxH); %zu detections\n", det.architecture().summary().c_str(), input.width,
              input.height, detections.size());
  for (const auto& d : detections)
    std::printf("  %-10s %.3f  box [%.1f %.1f %.1f %.1f]  center [%.2f %.2f %.2f] m  yaw %.0f deg\n",
                odam::class_name(d.class_id).c_str(), d.score, d.box[0], d.box[1], d.box[2], d.box[3], d.center[0],
                d.center[1], d.center[2], d.yaw * 180.0 / 3.141592653589793);
  return validation_status(dev, "detect");
}

}  // namespace odam::cli
