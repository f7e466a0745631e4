// odam bench associate: one association step (60 tracks x 30 detections, 100-step histories) on
// the device, beside the PyTorch reference on CPU (2 threads) run as a subprocess in the same run.
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <random>
#include <stdexcept>

#include "host/associator/associator.h"
#include "host/io/file.h"
#include "host/mapping/decide.h"
#include "runtime/device.h"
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

}  // namespace

int bench_associate(const Args& a, int repeats) {
  constexpr uint32_t kTracks = 60, kDetections = 30;
  const std::string python = a.get("python", "/usr/bin/python3");
  const std::string script = default_bench_script();
  const auto tmp = std::filesystem::temp_directory_path() / ("odam_bench_associate_" + std::to_string(::getpid()));
  io::create_folder(tmp);
  std::string weights = a.get("weights");
  std::string command = python + " " + script + " --repeat " + std::to_string(repeats);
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
  associator::Associator net(dev, ckpt, config);

  std::mt19937 rng(0);
  std::uniform_real_distribution<float> u(0, 1);
  auto observation = [&](float frame) {
    associator::Observation obs;
    for (auto& v : obs) v = u(rng);
    obs[0] = frame;
    std::fill(obs.begin() + 15, obs.end(), associator::kPad);  // the unused code
    return obs;
  };
  std::vector<associator::Track> tracks(kTracks);
  for (auto& t : tracks)
    for (uint32_t f = 0; f < associator::kWindow; ++f) t.push_back(observation(float(f)));
  std::vector<associator::Observation> dets;
  for (uint32_t i = 0; i < kDetections; ++i) dets.push_back(observation(float(associator::kWindow)));
  auto step = [&] { mapping::decide_matches(net.run(tracks, dets), config.match_threshold); };
  const auto t0 = std::chrono::steady_clock::now();
  step();
  const double first = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  const double ms = median_ms(repeats, step);

  std::printf("device: %s (%s tier); one association step, %u tracks x %u detections, %u-step histories\n",
              dev.caps().name.c_str(), rt::tier_name(dev.tier()), kTracks, kDetections, associator::kWindow);
  std::printf("%-28s %9.1f ms per step (first %.1f ms: recording and pipelines), %zu dispatches\n", "Vulkan", ms, first,
              net.stream()->dispatch_count());
  if (torch_ms >= 0) {
    std::printf("%-28s %9.1f ms per step | x%.2f of PyTorch\n", "PyTorch CPU, 2 threads", torch_ms, torch_ms / ms);
    std::printf("%-28s BLAS: %s\n", "", report.c_str());
  } else
    std::printf("%-28s %s\n", "PyTorch CPU, 2 threads", report.c_str());
  return kExitOk;
}

}  // namespace odam::cli
