// odam associate: ODAM's association GNN on one problem (tracks and detections already in the
// current camera frame's 79-value layout), writing the log assignment and the released matches.
#include <cstdio>
#include <stdexcept>

#include "host/associator/associator.h"
#include "host/associator/problem.h"
#include "host/detector/output_files.h"
#include "host/io/checkpoint.h"
#include "host/io/file.h"
#include "host/io/json_file.h"
#include "host/mapping/decide.h"
#include "runtime/device.h"
#include "tools/odam/cli.h"

namespace odam::cli {

int cmd_associate(const std::vector<std::string>& argv) {
  const Args a = parse(argv, {"help"}, {"weights", "config", "input", "raw", "device"});
  if (a.has("help")) {
    std::printf(
        "usage: odam associate --weights W [--config YAML] --input IN.json --raw OUT.json [--device NAME|INDEX]\n"
        "Matches tracks to detections with ODAM's associator (an associator.pth) on the device.\n"
        "  --config YAML   ODAM-style config (descriptor_dim, keypoint_encoder, GNN_layers, self_GNN_layers,\n"
        "                  sinkhorn_iterations, match_threshold; YAML or JSON); default: the released values\n"
        "  --input IN.json {\"tracks\": [[obs79, ...], ...], \"detections\": [obs79, ...]}\n"
        "  --raw OUT.json  {\"log_assignment\": (m+1)x(n+1), \"matches\": [track index or -1 per detection]}\n"
        "As released, only the first %u detections are seen (n is at most %u).\n",
        associator::kMaxDetections, associator::kMaxDetections);
    return kExitOk;
  }
  if (!a.positional.empty()) throw std::invalid_argument("unexpected argument '" + a.positional[0] + "'");
  for (const char* k : {"weights", "input", "raw"})
    if (!a.has(k)) throw std::invalid_argument(std::string("--") + k + " is required");
  io::check_output_file(a.get("raw"));

  const associator::AssociatorConfig config =
      a.has("config") ? associator::read_config(a.get("config")) : associator::AssociatorConfig{};
  const associator::Problem problem = associator::read_problem(a.get("input"));
  const io::Checkpoint ckpt = io::read_checkpoint(a.get("weights"));
  rt::DeviceOptions o;
  o.device = a.get("device");
  rt::Device dev(o);
  for (const auto& n : dev.notes()) std::fprintf(stderr, "odam associate: note: %s\n", n.c_str());
  associator::Associator net(dev, ckpt, config);

  const associator::LogAssignment z = net.run(problem.tracks, problem.detections);
  if (z.n < problem.detections.size())
    std::fprintf(stderr, "odam associate: note: %zu detections, the associator sees the first %u\n",
                 problem.detections.size(), z.n);
  const std::vector<int> matches = mapping::decide_matches(z, config.match_threshold);
  io::write_json_file(a.get("raw"), associator::result_to_json(z, matches));
  size_t matched = 0;
  for (int t : matches) matched += t >= 0;
  std::printf("%u tracks, %u detections: %zu matched\n", z.m, z.n, matched);
  return validation_status(dev, "associate");
}

}  // namespace odam::cli
