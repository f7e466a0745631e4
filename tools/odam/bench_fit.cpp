// odam bench fit: the full fit of one object (1000 surface points, 100 views) with Ceres, beside
// a PyTorch Adam implementation of the released loss (tools/python/bench_fit_adam.py: 200
// iterations, the released learning rates, one CPU thread as the Ceres fit) on the same
// observations and surface samples, in the same run. Both are scored by their box's 3D IoU.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>

#include "host/backend/enclosing_box.h"
#include "host/backend/fit.h"
#include "host/backend/json_matrix.h"
#include "host/backend/scale_prior.h"
#include "host/core/camera.h"
#include "host/core/sampling.h"
#include "host/io/assets.h"
#include "host/io/atomic_file.h"
#include "host/io/file.h"
#include "reference/scenes/backend.h"
#include "tools/odam/bench_timing.h"
#include "tools/odam/cli.h"

namespace odam::cli {
namespace {

constexpr int kViews = 100;
constexpr uint32_t kChair = 5;

std::string adam_script() { return (std::filesystem::path(ODAM_PYTHON_TOOLS) / "bench_fit_adam.py").string(); }

// OBS.json of the object (docs/backend.md, "Files"), plus what the Adam baseline needs beyond it:
// the surface angles, the border and depth cut, and the class's inverse covariance.
nlohmann::json bench_input(const backend::test::Simulated& s, const CameraModel& cam,
                           const std::vector<SurfaceAngle>& angles, const backend::ClassPrior& prior,
                           const backend::FitOptions& o, int repeats) {
  nlohmann::json obs = nlohmann::json::array();
  for (const backend::View& v : s.views)
    obs.push_back({{"T_wc", backend::matrix_to_json(v.t_wc)}, {"box", v.box}, {"frame", v.frame}});
  nlohmann::json eta = nlohmann::json::array(), omega = nlohmann::json::array();
  for (const SurfaceAngle& a : angles) eta.push_back(a.eta), omega.push_back(a.omega);
  return {{"K", backend::matrix_to_json(cam.k)},
          {"width", cam.width},
          {"height", cam.height},
          {"objects",
           {{{"class", "chair"},
             {"init", {{"center", s.average.t_wo}, {"yaw", s.average.yaw_wo}, {"size", s.average.dims}}},
             {"observations", obs}}}},
          {"bench",
           {{"eta", eta},
            {"omega", omega},
            {"border", o.border},
            {"min_depth", o.min_depth},
            {"inverse_covariance", backend::matrix_to_json(prior.inverse_covariance)},
            {"iterations", 200},
            {"repeat", repeats}}}};
}

// Runs the Adam baseline; its last line is `adam_result {json}`. Empty (with the reason) when unavailable.
nlohmann::json run_adam(const std::string& command, std::string& report) {
  std::unique_ptr<FILE, int (*)(FILE*)> p(popen((command + " 2>&1").c_str(), "r"), pclose);
  if (!p) {
    report = "unavailable (cannot start " + command + ")";
    return {};
  }
  std::string out;
  char buf[4096];
  while (size_t n = fread(buf, 1, sizeof buf, p.get())) out.append(buf, n);
  const int status = pclose(p.release());
  const size_t at = out.rfind("adam_result ");
  if (status != 0 || at == std::string::npos) {
    report = "unavailable (" + command + " failed: " + out.substr(0, out.find('\n')) + ")";
    return {};
  }
  return nlohmann::json::parse(out.substr(at + 12));
}

// The measurement behind the default loss (docs/backend.md): mean IoU over the 8 classes and 3
// scans each, for every loss and prior, with exact boxes, 10 px box noise, 30% of the boxes cut on
// a random side, and 80% cut at the bottom (one occluder in front, seen from most views).
int loss_table(double short_weight) {
  using namespace backend;
  const ScalePrior prior = read_scale_prior(io::asset_path("scale_prior.json"));
  const char* conditions[] = {"exact boxes", "10 px noise", "30% occluded", "80% bottom cut"};
  std::printf(
      "mean 3D IoU over 8 classes x 3 scans (30-58 views), start 20%% / 0.3 m / 30 degrees off; short sides "
      "weighted %g\n",
      short_weight);
  std::printf("%-10s %-9s %12s %12s %12s %14s %9s\n", "loss", "prior", conditions[0], conditions[1], conditions[2],
              conditions[3], "ms/fit");
  for (const LossKind loss : {LossKind::Robust, LossKind::Gaussian, LossKind::L1})
    for (const PriorKind p : {PriorKind::Paper, PriorKind::Released, PriorKind::None}) {
      FitOptions o;
      o.loss = loss;
      o.prior = p;
      o.short_weight = short_weight;
      double iou[4] = {0, 0, 0, 0}, ms = 0;
      int fits = 0;
      for (int c = 0; c < 4; ++c)
        for (int trial = 0; trial < 3; ++trial)
          for (int cls = 0; cls < 8; ++cls) {
            test::Simulated s = test::simulate_class(cls, 30 + 4 * cls, uint32_t(100 + cls + 17 * trial + 7 * c));
            if (c == 1) test::add_box_noise(s.views, 10, test::camera(), uint32_t(200 + cls + 13 * trial));
            if (c == 2) test::occlude(s.views, 0.3, uint32_t(300 + cls + 13 * trial));
            if (c == 3) test::occlude_bottom(s.views, 0.8, uint32_t(400 + cls + 13 * trial));
            const auto t0 = std::chrono::steady_clock::now();
            const FitResult r = fit_object(uint32_t(cls), s.average, s.views, test::camera(), &prior, o);
            ms += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
            iou[c] += odam::iou(r.box, s.truth) / 24;
            ++fits;
          }
      std::printf("%-10s %-9s %12.3f %12.3f %12.3f %14.3f %9.1f\n", std::string(name(loss)).c_str(),
                  std::string(name(p)).c_str(), iou[0], iou[1], iou[2], iou[3], ms / fits);
    }
  return kExitOk;
}

void row(const char* what, double ms, double iou) { std::printf("%-46s %9.1f ms per fit | IoU %.3f\n", what, ms, iou); }

}  // namespace

int bench_fit(const Args& a, int repeats) {
  using namespace backend;
  if (a.has("losses")) return loss_table(a.get_real("short-weight", 1, 0, 1, "a weight in [0, 1]"));
  const CameraModel cam = test::camera();
  test::Simulated s = test::simulate_class(int(kChair), kViews, 7);
  test::add_box_noise(s.views, 5, cam, 8);
  const ScalePrior prior = read_scale_prior(io::asset_path("scale_prior.json"));

  std::printf(
      "one chair (true size %.2f x %.2f x %.2f m), %d views of %ux%u px with 5 px box noise, %d surface points;\n"
      "start 20%% off in size, 0.3 m in position, 30 degrees in yaw (IoU %.3f)\n",
      s.truth.size[0], s.truth.size[1], s.truth.size[2], kViews, cam.width, cam.height, FitOptions{}.points,
      odam::iou(mapping::to_box(s.average), s.truth));
  FitOptions released;
  released.loss = LossKind::L1;
  released.prior = PriorKind::Released;
  for (const auto& [what, o] : {std::pair{"Ceres LM, robust loss + paper prior (default)", FitOptions{}},
                                std::pair{"Ceres LM, released loss (L1 + released prior)", released}}) {
    FitResult r;
    const double ms = median_ms(repeats, [&] { r = fit_object(kChair, s.average, s.views, cam, &prior, o); });
    row(what, ms, odam::iou(r.box, s.truth));
    std::printf("%-46s %d iterations\n", "", r.iterations);
  }

  // The Adam baseline on the same observations and the same 1000 surface angles.
  const std::string python = a.get("python", "/usr/bin/python3");
  const auto dir = std::filesystem::temp_directory_path() / ("odam_bench_fit_" + std::to_string(::getpid()));
  io::create_folder(dir);
  const SuperQuadric start = initial_shape(s.average, Representation::SuperQuadric);
  const std::vector<SurfaceAngle> angles = sample_surface(start.axes, start.epsilon, FitOptions{}.points);
  io::write_file_atomically(dir / "bench.json",
                            bench_input(s, cam, angles, *prior.find(kChair), FitOptions{}, repeats).dump());
  std::string report;
  const nlohmann::json adam = run_adam(python + " " + adam_script() + " " + (dir / "bench.json").string(), report);
  std::filesystem::remove_all(dir);
  if (adam.is_null()) {
    std::printf("%-46s %s\n", "PyTorch Adam, released loss, 200 iterations", report.c_str());
    return kExitOk;
  }
  const auto v = [&](const char* key, int i) { return adam[key][size_t(i)].get<double>(); };
  const SuperQuadric q = upright({v("center", 0), v("center", 1), v("center", 2)}, adam["yaw"].get<double>(),
                                 {v("axes", 0), v("axes", 1), v("axes", 2)}, {v("epsilon", 0), v("epsilon", 1)});
  row("PyTorch Adam, released loss, 200 iterations", adam["ms"].get<double>(), odam::iou(enclosing_box(q), s.truth));
  std::printf("%-46s %s\n", "", adam["threads"].get<std::string>().c_str());
  return kExitOk;
}

}  // namespace odam::cli
