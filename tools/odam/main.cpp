// odam: posed RGB video in, object map out. See README.md and docs/.
#include <cstdio>
#include <cstring>
#include <exception>
#include <stdexcept>
#include <string>
#include <vector>

#include "host/core/error.h"
#include "tools/odam/cli.h"

namespace {

struct Verb {
  const char* name;
  int (*run)(const std::vector<std::string>&);
  const char* summary;
};

const Verb kVerbs[] = {
    {"run", odam::cli::cmd_run,
     "the main job: a posed RGB sequence in, an object map (map.json, objects.ply, pictures) out"},
    {"devices", odam::cli::cmd_devices, "list Vulkan devices and their capabilities"},
    {"demo", odam::cli::cmd_demo, "run a small conv + attention network on the device and check it against the CPU"},
    {"bench", odam::cli::cmd_bench,
     "benchmarks: odam bench kernels|associate|fit (beside an Eigen or PyTorch baseline)"},
    {"detect", odam::cli::cmd_detect, "run the detector on one image: detections, and its raw outputs with --raw"},
    {"profile", odam::cli::cmd_profile, "per-dispatch GPU time of the detector on one image"},
    {"associate", odam::cli::cmd_associate,
     "match tracks to detections with the association GNN (log assignment, matches)"},
    {"fit", odam::cli::cmd_fit,
     "fit one super-quadric per object to its posed 2D boxes (the back-end alone): map.json"},
    {"view", odam::cli::cmd_view,
     "a map.json as map.html: the objects, ground truth and camera path in 3D, in the browser"},
    {"eval", odam::cli::cmd_eval, "precision/recall/F1 of a map.json against GT.json boxes (Scan2CAD protocol)"},
    {"synth", odam::cli::cmd_synth, "render synthetic rooms (or a mesh) as sequences with exact ground truth"},
    {"oracle", odam::cli::cmd_oracle,
     "detections from a sequence's ground truth, with seeded noise (--detections format)"},
    {"gt-from-scan2cad", odam::cli::cmd_gt_from_scan2cad,
     "Scan2CAD annotations as GT.json boxes, for one scene or every scene of a list"},
    {"batch", odam::cli::cmd_batch,
     "odam run on every scene of a list (resumable, --jobs, --shard), the scores pooled; --merge pools shards"},
    {"ablate", odam::cli::cmd_ablate,
     "the paper's ablations (representation, prior, optimisation, association, oracle) on sequences"},
};

void usage(FILE* f) {
  std::fprintf(f, "usage: odam VERB [options]   (odam VERB --help for its options)\n\nverbs:\n");
  for (const auto& v : kVerbs) std::fprintf(f, "  %-17s %s\n", v.name, v.summary);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || !std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h")) {
    usage(argc < 2 ? stderr : stdout);
    return argc < 2 ? odam::cli::kExitBadInput : odam::cli::kExitOk;
  }
  const std::vector<std::string> rest(argv + 2, argv + argc);
  for (const auto& v : kVerbs) {
    if (std::strcmp(argv[1], v.name) != 0) continue;
    try {
      return v.run(rest);
    } catch (const std::invalid_argument& e) {
      std::fprintf(stderr, "odam %s: %s\n", v.name, e.what());
      return odam::cli::kExitBadInput;
    } catch (const odam::Error& e) {
      std::fprintf(stderr, "odam %s: %s\n", v.name, e.what());
      return odam::cli::kExitBadInput;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "odam %s: internal error: %s\n", v.name, e.what());
      return odam::cli::kExitFailure;
    }
  }
  std::fprintf(stderr, "odam: unknown verb '%s' (odam --help lists the verbs)\n", argv[1]);
  return odam::cli::kExitBadInput;
}
