// odam oracle: detections made from a sequence's ground truth (instance images and boxes), with
// optional seeded noise, in the --detections format.
#include "host/oracle/oracle.h"

#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include "host/io/file.h"
#include "tools/odam/cli.h"
#include "tools/odam/sequence_args.h"

namespace odam::cli {
namespace {

oracle::OracleOptions oracle_options(const Args& a) {
  constexpr double kAny = 1e12;
  constexpr const char* kSigma = "a standard deviation >= 0";
  constexpr const char* kProbability = "a probability in [0, 1]";
  oracle::OracleOptions o;
  const int min_pixels = a.get_int("min-pixels", int(o.min_pixels)), seed = a.get_int("seed", 0);
  if (min_pixels < 0) throw std::invalid_argument("--min-pixels expects an integer >= 0");
  if (seed < 0) throw std::invalid_argument("--seed expects an integer >= 0");
  o.min_pixels = uint32_t(min_pixels);
  o.amodal = a.has("amodal");
  o.noise.seed = uint64_t(seed);
  o.noise.box_px = a.get_real("box-px", 0, 0, kAny, kSigma);
  o.noise.depth_rel = a.get_real("depth-rel", 0, 0, kAny, kSigma);
  o.noise.size_rel = a.get_real("size-rel", 0, 0, kAny, kSigma);
  o.noise.yaw_deg = a.get_real("yaw-deg", 0, 0, kAny, kSigma);
  o.noise.depth_bias_rel = a.get_real("depth-bias-rel", 0, 0, kAny, kSigma);
  o.noise.size_bias_rel = a.get_real("size-bias-rel", 0, 0, kAny, kSigma);
  o.noise.yaw_bias_deg = a.get_real("yaw-bias-deg", 0, 0, kAny, kSigma);
  o.noise.flip_prob = a.get_real("flip-prob", 0, 0, 1, kProbability);
  o.noise.drop_prob = a.get_real("drop-prob", 0, 0, 1, kProbability);
  o.noise.spurious_rate = a.get_real("spurious-rate", 0, 0, 30, "a mean count per frame in [0, 30]");
  return o;
}

nlohmann::json meta_of(const io::Sequence& s, const oracle::OracleOptions& o) {
  const oracle::OracleNoise& n = o.noise;
  return {{"source", "odam oracle"},
          {"sequence", s.name()},
          {"min_pixels", o.min_pixels},
          {"seed", n.seed},
          {"amodal", o.amodal},
          {"box_px", n.box_px},
          {"depth_rel", n.depth_rel},
          {"size_rel", n.size_rel},
          {"yaw_deg", n.yaw_deg},
          {"flip_prob", n.flip_prob},
          {"drop_prob", n.drop_prob},
          {"spurious_rate", n.spurious_rate},
          {"depth_bias_rel", n.depth_bias_rel},
          {"size_bias_rel", n.size_bias_rel},
          {"yaw_bias_deg", n.yaw_bias_deg}};
}

}  // namespace

int cmd_oracle(const std::vector<std::string>& argv) {
  const Args a =
      parse(argv, {"help", "amodal"},
            {"out", "min-pixels", "seed", "box-px", "depth-rel", "size-rel", "yaw-deg", "flip-prob", "drop-prob",
             "spurious-rate", "depth-bias-rel", "size-bias-rel", "yaw-bias-deg", "stride", "max-frames"});
  if (a.has("help")) {
    std::printf(
        "usage: odam oracle SEQ --out dets.json [noise options] [--stride N] [--max-frames N]\n"
        "Detections from the sequence's ground truth (gt/instances/<i>.png and gt/objects.json): per frame, one\n"
        "per visible instance, with its modal 2D box (the extent of its pixels), its class, score 1, its instance\n"
        "id, and its ground-truth box in the camera frame. Written in the --detections format (docs/files.md).\n"
        "  --min-pixels N      skip instances covering fewer pixels of a frame (default 50)\n"
        "  --amodal            the amodal box instead: the projection of the ground-truth 3D box, clipped\n"
        "                      to the image (covers the occluded parts, as the back-end's box term assumes)\n"
        "  --seed S            seed of the noise (default 0); a seed gives the same file every time\n"
        "  --box-px S          Gaussian noise on each box side, sigma in pixels\n"
        "  --depth-rel S       relative depth noise (sigma); the centre moves along its ray\n"
        "  --size-rel S        relative noise on each size (sigma)\n"
        "  --yaw-deg S         yaw noise, sigma in degrees\n"
        "  --flip-prob P       probability of a flip to a random other class\n"
        "  --drop-prob P       probability that a detection is dropped\n"
        "  --spurious-rate R   mean number of spurious detections per frame (random box and class, instance 0)\n"
        "  --depth-bias-rel S, --size-bias-rel S, --yaw-bias-deg S\n"
        "                      correlated errors, as a trained detector makes them: drawn once per object (the\n"
        "                      same in every frame, sigmas as above) and added to the per-frame noise\n"
        "%s",
        kSequenceOptionsHelp);
    return kExitOk;
  }
  if (a.positional.size() != 1) throw std::invalid_argument("expected one sequence directory SEQ (see --help)");
  if (!a.has("out")) throw std::invalid_argument("--out dets.json is required");
  io::check_output_file(a.get("out"));
  const oracle::OracleOptions options = oracle_options(a);
  const io::Sequence sequence(a.positional.front(), sequence_options(a));
  std::printf("%s\n", describe(sequence).c_str());

  oracle::OracleStats stats;
  const io::DetectionsFile dets = oracle::oracle_detections(sequence, options, &stats);
  io::write_detections(a.get("out"), dets, meta_of(sequence, options));
  std::printf(
      "%zu detections in %zu frames: %zu dropped, %zu class flips, %zu spurious; %zu instance views under %u px\n",
      stats.detections, stats.frames, stats.dropped, stats.flipped, stats.spurious, stats.small, options.min_pixels);
  if (stats.unknown > 0)
    std::printf("warning: %zu instance views name no object of gt/objects.json of the 8 classes (ignored)\n",
                stats.unknown);
  std::printf("wrote %s\n", a.get("out").c_str());
  return kExitOk;
}

}  // namespace odam::cli
