// odam profile: per-dispatch GPU times of the detector on one image, with the share of each,
// totals per stage, GPU against wall time and device memory; optionally a Chrome trace.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "host/detector/checkpoint_meta.h"
#include "host/detector/detector.h"
#include "host/detector/output_files.h"
#include "host/detector/preprocess.h"
#include "host/io/checkpoint.h"
#include "host/io/file.h"
#include "host/io/image.h"
#include "host/io/image_header.h"
#include "host/io/json_file.h"
#include "runtime/device.h"
#include "tools/odam/cli.h"

namespace odam::cli {

namespace {

constexpr double kMiB = 1024.0 * 1024.0;

// Dispatch names start with their stage: "backbone.layer1.0.conv1+bn1+relu" -> "backbone".
std::string stage_of(const std::string& name) { return name.substr(0, name.find('.')); }

// Dispatches laid end to end (the stream runs them in order), times in microseconds.
nlohmann::json chrome_trace(const std::vector<rt::DispatchTiming>& timings) {
  nlohmann::json events = nlohmann::json::array();
  double t = 0;
  for (const auto& d : timings) {
    events.push_back({{"name", d.name},
                      {"cat", stage_of(d.name)},
                      {"ph", "X"},
                      {"ts", t * 1e3},
                      {"dur", d.gpu_ms * 1e3},
                      {"pid", 1},
                      {"tid", 1}});
    t += d.gpu_ms;
  }
  return {{"traceEvents", events}, {"displayTimeUnit", "ms"}};
}

}  // namespace

int cmd_profile(const std::vector<std::string>& argv) {
  const Args a = parse(argv, {"help", "fp16-weights"},
                       {"weights", "image", "repeat", "trace", "device", "short-side", "max-size"});
  if (a.has("help")) {
    std::printf(
        "usage: odam profile --weights W --image IMG [--repeat N] [--trace F] [--short-side S --max-size M]\n"
        "                    [--device NAME|INDEX] [--fp16-weights]\n"
        "Runs the detector on IMG once to warm up, then N times (default 3), and prints every dispatch's GPU time\n"
        "(mean over the N runs) with its share of the total, the totals per stage, GPU against wall time, and the\n"
        "device memory held. --trace F writes the last run as a Chrome trace (chrome://tracing, Perfetto).\n");
    return kExitOk;
  }
  if (!a.positional.empty()) throw std::invalid_argument("unexpected argument '" + a.positional[0] + "'");
  if (!a.has("weights")) throw std::invalid_argument("--weights W is required");
  if (!a.has("image")) throw std::invalid_argument("--image IMG is required");
  const int repeat = a.get_int_in("repeat", 3, 1, kMaxRepeat);
  if (a.has("trace")) io::check_output_file(a.get("trace"));

  io::read_image_header(a.get("image"));  // a huge declared size is refused before decoding
  const io::RgbImage image = io::load_rgb(a.get("image"));
  const io::Checkpoint ckpt = io::read_checkpoint(a.get("weights"));
  const detector::CheckpointMeta meta = detector::read_meta(ckpt);  // the default input size
  const uint32_t short_side = uint32_t(a.get_int_in("short-side", int(meta.short_side), 1, kMaxDetectorInputSide));
  const uint32_t max_size = uint32_t(a.get_int_in("max-size", int(meta.max_size), 1, kMaxDetectorInputSide));
  rt::DeviceOptions o;
  o.device = a.get("device");
  rt::Device dev(o);
  for (const auto& n : dev.notes()) std::fprintf(stderr, "odam profile: note: %s\n", n.c_str());
  detector::Detector det(dev, ckpt, {true, rt::ShapeMode::Specialize, a.has("fp16-weights")});
  const detector::NetworkInput input = detector::preprocess(image, short_side, max_size);

  const auto t0 = std::chrono::steady_clock::now();
  det.run(input.nhwc, input.height, input.width);  // records the stream and compiles its pipelines
  const double first_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  const rt::Stream& s = *det.stream();
  std::vector<double> gpu(s.dispatch_count(), 0.0);
  double wall = 0, host_wall = 0, best_host = 1e300;
  for (int i = 0; i < repeat; ++i) {
    const auto r0 = std::chrono::steady_clock::now();
    det.run(input.nhwc, input.height, input.width);
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - r0).count();
    host_wall += ms, best_host = std::min(best_host, ms), wall += s.wall_ms();
    for (size_t j = 0; j < s.timings().size() && j < gpu.size(); ++j) gpu[j] += s.timings()[j].gpu_ms;
  }
  double total = 0;
  for (double& g : gpu) total += (g /= repeat);

  std::printf("device: %s (%s tier)\n", dev.caps().name.c_str(), rt::tier_name(dev.tier()));
  std::printf("network: %s; input %ux%u (WxH)\n", det.architecture().summary().c_str(), input.width, input.height);
  const auto& timings = s.timings();
  std::map<std::string, double> stages;
  std::vector<std::string> stage_order;
  if (timings.empty())
    std::printf("(no timestamps on this device: wall time only)\n");
  else
    std::printf("\n%4s  %-52s %10s %7s\n", "#", "dispatch", "GPU ms", "share");
  for (size_t j = 0; j < timings.size(); ++j) {
    const std::string stage = stage_of(timings[j].name);
    if (!stages.count(stage)) stage_order.push_back(stage);
    stages[stage] += gpu[j];
    std::printf("%4zu  %-52s %10.3f %6.1f%%\n", j, timings[j].name.c_str(), gpu[j],
                total > 0 ? 100 * gpu[j] / total : 0);
  }
  if (!timings.empty()) {
    std::printf("\nper stage:\n");
    for (const auto& st : stage_order)
      std::printf("  %-12s %10.3f ms %6.1f%%\n", st.c_str(), stages[st], total > 0 ? 100 * stages[st] / total : 0);
  }
  std::printf("\n%zu dispatches, %zu barriers; mean of %d runs:\n", s.dispatch_count(), s.barrier_count(), repeat);
  if (!timings.empty()) std::printf("  GPU (sum of dispatches)   %10.3f ms\n", total);
  std::printf("  wall, submit to fence     %10.3f ms\n", wall / repeat);
  std::printf("  wall per image (host)     %10.3f ms (best %.3f ms; upload, run, download)\n", host_wall / repeat,
              best_host);
  std::printf("  first run (records, builds pipelines) %.0f ms\n", first_ms);
  std::printf("device memory: weights %.1f MiB, activations %.1f MiB, all tensors %.1f MiB in %zu blocks\n",
              det.weight_bytes() / kMiB, det.activation_bytes() / kMiB, dev.memory().bytes_in_use() / kMiB,
              dev.memory().block_count());

  if (a.has("trace")) {
    std::vector<rt::DispatchTiming> mean = timings;
    for (size_t j = 0; j < mean.size(); ++j) mean[j].gpu_ms = gpu[j];
    io::write_json_file(a.get("trace"), chrome_trace(mean));
  }
  return validation_status(dev, "profile");
}

}  // namespace odam::cli
