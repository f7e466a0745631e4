// odam bench associate: one association step (N tracks x 30 detections) on the device, with the
// released padded windows and with packed ones, on tracks with 100-step histories and on tracks
// as long as those of the bundled sample, beside the PyTorch reference on CPU (2 threads) run as a
// subprocess in the same run; with --profile, where each step's time goes.
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <memory>
#include <random>
#include <stdexcept>

#include "host/associator/associator.h"
#include "host/io/file.h"
#include "host/mapping/decide.h"
#include "runtime/device.h"
#include "runtime/ops/sinkhorn.h"
#include "tools/odam/bench_timing.h"
#include "tools/odam/cli.h"

namespace odam::cli {

namespace {

// tools/python/bench_associator.py of the source tree odam was built from.
std::string default_bench_script() {
  return (std::filesystem::path(ODAM_PYTHON_TOOLS) / "bench_associator.py").string();
}

// Runs the PyTorch reference; returns its median ms, with the BLAS it ran on in `report` (negative
// when unavailable, with the reason).
double pytorch_step_ms(const std::string& command, std::string& report) {
  std::unique_ptr<FILE, int (*)(FILE*)> p(popen((command + " 2>&1").c_str(), "r"), pclose);
  if (!p) {
    report = "unavailable (cannot start " + command + ")";
    return -1;
  }
  std::string out;
  char buf[4096];
  while (size_t n = fread(buf, 1, sizeof buf, p.get())) out.append(buf, n);
  const int status = pclose(p.release());
  const size_t at = out.rfind("pytorch_ms ");
  if (status != 0 || at == std::string::npos) {
    report = "unavailable (" + command + " failed: " + out.substr(0, out.find('\n')) + ")";
    return -1;
  }
  report = out.substr(0, out.find('\n'));
  if (const size_t blas = out.rfind("pytorch_blas "); blas != std::string::npos)
    report = out.substr(blas + 13, out.find('\n', blas) - blas - 13);
  return std::atof(out.c_str() + at + 11);
}

// The track lengths of `odam run assets/sample/synth1000_0000 --association gnn` at its last frame
// (107 tracks, measured at 4a99435): these, then one observation each.
constexpr uint32_t kSampleLengths[] = {119, 106, 65, 8, 2, 2};

// Dispatch names -> the stages of docs/associator.md's breakdown.
std::string stage_of(const std::string& name) {
  auto starts = [&](const char* p) { return name.rfind(p, 0) == 0; };
  if (name.find("final_proj") != std::string::npos || starts("scores")) return "final_proj + scores";
  if (starts("history.average_pool")) return "track pool";
  if (starts("history.")) return "track encoder";
  if (starts("fuser.")) return "fuser (self layers over the windows)";
  if (starts("detections.")) return "detection encoder";
  if (starts("gnn."))
    return name.find(".cross") != std::string::npos ? "matcher, cross layers" : "matcher, self layers";
  if (starts("sinkhorn")) return "Sinkhorn";
  return name;
}

struct PathResult {
  double ms = 0, rerecord_ms = 0;
  size_t dispatches = 0;
  associator::LogAssignment z;
  std::vector<int> matches;
};

}  // namespace

int bench_associate(const Args& a, int repeats) {
  constexpr uint32_t kDetections = 30;
  const uint32_t tracks_n = uint32_t(a.get_int_in("tracks", 60, 1, int(rt::ops::kSinkhornMaxSide)));
  const std::string python = a.get("python", "/usr/bin/python3");
  const std::string script = default_bench_script();
  const auto tmp = std::filesystem::temp_directory_path() / ("odam_bench_associate_" + std::to_string(::getpid()));
  io::create_folder(tmp);
  std::string weights = a.get("weights");
  std::string command =
      python + " " + script + " --repeat " + std::to_string(repeats) + " --tracks " + std::to_string(tracks_n);
  if (weights.empty())
    command += " --save " + (tmp / "associator.pth").string();
  else
    command += " --weights " + weights;
  if (a.has("config")) command += " --config " + a.get("config");
  std::string report;
  const bool have_python = std::filesystem::exists(python) && std::filesystem::exists(script);
  const double torch_ms = have_python ? pytorch_step_ms(command, report) : -1;
  if (!have_python) report = "unavailable (no " + python + " or " + script + ")";
  if (weights.empty()) {
    if (torch_ms < 0) {
      std::filesystem::remove_all(tmp);
      throw std::invalid_argument("--weights W is required when the PyTorch reference cannot make random ones: " +
                                  report);
    }
    weights = (tmp / "associator.pth").string();
  }

  const associator::AssociatorConfig config =
      a.has("config") ? associator::read_config(a.get("config")) : associator::AssociatorConfig{};
  const io::Checkpoint ckpt = io::read_checkpoint(weights);
  std::filesystem::remove_all(tmp);
  rt::DeviceOptions o;
  o.device = a.get("device");
  rt::Device dev(o);
  for (const auto& n : dev.notes()) std::fprintf(stderr, "odam bench: note: %s\n", n.c_str());

  std::mt19937 rng(0);
  std::uniform_real_distribution<float> u(0, 1);
  auto observation = [&](float frame) {
    associator::Observation obs;
    for (auto& v : obs) v = u(rng);
    obs[0] = frame;
    std::fill(obs.begin() + 15, obs.end(), associator::kPad);  // the unused code
    return obs;
  };
  auto make_tracks = [&](bool sample) {
    std::vector<associator::Track> tracks(tracks_n);
    for (uint32_t t = 0; t < tracks_n; ++t) {
      const uint32_t length = !sample ? associator::kWindow : t < std::size(kSampleLengths) ? kSampleLengths[t] : 1;
      for (uint32_t f = 0; f < length; ++f) tracks[t].push_back(observation(float(f)));
    }
    return tracks;
  };
  std::vector<associator::Observation> dets;
  for (uint32_t i = 0; i < kDetections; ++i) dets.push_back(observation(float(associator::kWindow)));

  std::printf("device: %s (%s tier); one association step, %u tracks x %u detections, median of %d\n",
              dev.caps().name.c_str(), rt::tier_name(dev.tier()), tracks_n, kDetections, repeats);
  const bool profile = a.has("profile");
  for (const bool sample : {false, true}) {
    const std::vector<associator::Track> tracks = make_tracks(sample);
    size_t rows = 0;
    for (const auto& t : tracks) rows += std::min<size_t>(t.size(), associator::kWindow);
    std::printf("\n%s: %zu observations in the windows\n",
                sample ? "tracks as long as the sample's (119, 106, 65, 8, 2, 2, then 1 each)" : "100-step histories",
                rows);
    PathResult results[2];
    for (const bool packed : {false, true}) {
      associator::Associator net(dev, ckpt, config, {false, rt::ShapeMode::Push, packed});
      PathResult& r = results[packed];
      auto step = [&] {
        r.z = net.run(tracks, dets);
        r.matches = mapping::decide_matches(r.z, config.match_threshold);
      };
      r.ms = median_ms(repeats, step);
      r.dispatches = net.stream()->dispatch_count();
      // As on most of the pipeline's frames, where a track or a detection more or less changes
      // the shapes: every step records the stream again (its pipelines are built by now).
      const std::span<const associator::Track> all(tracks), fewer(tracks.data(), tracks.size() - 1);
      int k = 0;
      r.rerecord_ms = tracks.size() < 2 ? 0 : median_ms(repeats, [&] {
        mapping::decide_matches(net.run(++k % 2 ? fewer : all, dets), config.match_threshold);
      });
      std::printf("  %-40s %9.1f ms per step, %zu dispatches; %.1f ms when each step records anew\n",
                  packed ? "Vulkan, packed windows (default)" : "Vulkan, padded windows (released layout)", r.ms,
                  r.dispatches, r.rerecord_ms);
    }
    float worst = 0;
    for (size_t i = 0; i < results[0].z.values.size(); ++i)
      if (std::isfinite(results[0].z.values[i]))
        worst = std::max(worst, std::abs(results[0].z.values[i] - results[1].z.values[i]));
    std::printf(
        "  packed / padded: x%.2f faster (x%.2f recording anew); log assignment max |difference| %.2e, "
        "matches %s\n",
        results[0].ms / results[1].ms, results[0].rerecord_ms / std::max(results[1].rerecord_ms, 1e-9), worst,
        results[0].matches == results[1].matches ? "identical" : "DIFFER");
    if (!profile) continue;
    for (const bool packed : {false, true}) {
      associator::Associator net(dev, ckpt, config, {true, rt::ShapeMode::Push, packed});
      net.run(tracks, dets);  // records, builds pipelines
      std::map<std::string, double> stages;
      std::vector<std::string> order;
      std::vector<rt::DispatchTiming> each;  // summed over the runs
      associator::Associator::HostTimes host{};
      double gpu = 0, decide_ms = 0;
      for (int i = 0; i < repeats; ++i) {
        const auto z = net.run(tracks, dets);
        const auto t0 = std::chrono::steady_clock::now();
        mapping::decide_matches(z, config.match_threshold);
        decide_ms += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
        const auto& h = net.host_times();
        host.prepare_ms += h.prepare_ms, host.run_ms += h.run_ms, host.download_ms += h.download_ms;
        const auto& timings = net.stream()->timings();
        if (each.empty()) each = std::vector<rt::DispatchTiming>(timings.size());
        for (size_t j = 0; j < timings.size() && j < each.size(); ++j)
          each[j].name = timings[j].name, each[j].gpu_ms += timings[j].gpu_ms;
        for (const auto& d : timings) {
          const std::string st = stage_of(d.name);
          if (!stages.count(st)) order.push_back(st);
          stages[st] += d.gpu_ms;
          gpu += d.gpu_ms;
        }
      }
      std::printf("  %s, profiled (timestamps around every dispatch), mean of %d:\n",
                  packed ? "packed windows" : "padded windows", repeats);
      for (const auto& st : order) std::printf("    %-40s %9.2f ms GPU\n", st.c_str(), stages[st] / repeats);
      std::printf("    %-40s %9.2f ms GPU\n", "all dispatches", gpu / repeats);
      std::sort(each.begin(), each.end(), [](const auto& x, const auto& y) { return x.gpu_ms > y.gpu_ms; });
      for (size_t j = 0; j < std::min<size_t>(6, each.size()); ++j)
        std::printf("      %-38s %9.2f ms GPU\n", each[j].name.c_str(), each[j].gpu_ms / repeats);
      std::printf("    %-40s %9.2f ms host\n", "windowing, packing, uploads", host.prepare_ms / repeats);
      std::printf("    %-40s %9.2f ms host\n", "submit to fence", host.run_ms / repeats);
      std::printf("    %-40s %9.2f ms host\n", "download", host.download_ms / repeats);
      std::printf("    %-40s %9.2f ms host\n", "decision (Hungarian)", decide_ms / repeats);
    }
  }
  if (torch_ms >= 0) {
    std::printf(
        "\n%-28s %9.1f ms per step (100-step histories: it pads every track to them, so its time is\n"
        "%-28s the same for shorter ones)\n",
        "PyTorch CPU, 2 threads", torch_ms, "");
    std::printf("%-28s BLAS: %s\n", "", report.c_str());
  } else
    std::printf("\n%-28s %s\n", "PyTorch CPU, 2 threads", report.c_str());
  return kExitOk;
}

}  // namespace odam::cli
