// odam synth: synthetic rooms (or a given mesh) rendered along scan trajectories, written in the
// sequence layout with exact ground truth.
#include <chrono>
#include <cstdio>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "host/io/file.h"
#include "host/pipeline/progress.h"
#include "host/synth/camera.h"
#include "host/synth/synth.h"
#include "tools/odam/cli.h"

namespace odam::cli {
namespace {

uint64_t parse_seed(const std::string& s) {
  size_t used = 0;
  unsigned long long v = 0;
  try {
    if (!s.empty() && s[0] != '-') v = std::stoull(s, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (s.empty() || used != s.size())
    throw std::invalid_argument("--seed expects a non-negative integer, got '" + s + "'");
  return v;
}

// "WxH", each 16..4096.
std::pair<int, int> parse_resolution(const std::string& s) {
  const auto x = s.find('x');
  int w = 0, h = 0;
  size_t uw = 0, uh = 0;
  try {
    if (x != std::string::npos && x > 0) {
      w = std::stoi(s.substr(0, x), &uw);
      h = std::stoi(s.substr(x + 1), &uh);
    }
  } catch (const std::exception&) {
    uw = 0;
  }
  if (x == std::string::npos || uw != x || uh != s.size() - x - 1 || w < 16 || h < 16 || w > 4096 || h > 4096)
    throw std::invalid_argument("--resolution expects WIDTHxHEIGHT (16..4096 each, e.g. 640x480), got '" + s + "'");
  return {w, h};
}

}  // namespace

int cmd_synth(const std::vector<std::string>& argv) {
  const Args a = parse(argv, {"help"},
                       {"out", "scenes", "frames", "seed", "resolution", "threads", "supersample", "color",
                        "jpeg-quality", "mesh", "gt", "occlusion", "style"});
  if (a.has("help")) {
    std::printf(
        "usage: odam synth --out DIR [--scenes N] [--frames F] [--seed S] [--resolution 320x240|640x480|WxH]\n"
        "                  [--threads T] [--supersample K] [--color jpg|png] [--jpeg-quality Q]\n"
        "                  [--occlusion normal|heavy] [--style procedural|scan|photo]\n"
        "       odam synth --out DIR --mesh PLY [--gt GT.json] [--frames F] [--seed S] ...\n"
        "Renders synthetic indoor scenes as sequences (docs/files.md) with exact ground truth: colour frames,\n"
        "poses, ScanNet's colour intrinsics scaled to the resolution, gt/objects.json (amodal boxes) and the\n"
        "16-bit instance images gt/instances/<i>.png. Scene i of seed S goes to DIR/synth<S>_<iiii> and depends\n"
        "only on S and i. An existing scene directory of the same name is replaced.\n"
        "  --scenes N        generated rooms (default 1)\n"
        "  --frames F        frames per scene, ids 0..F-1 (default 300)\n"
        "  --seed S          (default 0); the same seed gives the same bytes, whatever --threads is\n"
        "  --resolution WxH  (default 320x240)\n"
        "  --threads T       frames rendered in parallel (default: the number of CPU cores)\n"
        "  --supersample K   colour samples per pixel K x K, for anti-aliased edges (default 2; 1 is fastest)\n"
        "  --color jpg|png   colour frame format (default jpg, quality --jpeg-quality, default 90)\n"
        "  --occlusion O     normal (default) or heavy: chairs pushed under their tables, pieces packed against\n"
        "                    each other and the walls, cartons in front of objects, crowded tables (docs/synth.md)\n"
        "  --style S         procedural (default): lit, textured surfaces; scan: the room as a scanner captures it\n"
        "                    (baked vertex colours, decimated, jittered, holes, no ceiling), written to\n"
        "                    <scene>/mesh.ply and rendered unlit as --mesh renders a scan; photo: a real camera's\n"
        "                    faults (motion blur, lens distortion, harsh exposure and noise, JPEG quality\n"
        "                    40-90, drawn per scene) (docs/synth.md)\n"
        "  --mesh PLY        render this mesh (ascii or binary little-endian PLY; per-vertex red/green/blue and\n"
        "                    an optional integer `instance`, 0 = background) along a trajectory inside its bounds,\n"
        "                    into DIR/<the scene of --gt, else the PLY's name>\n"
        "  --gt GT.json      with --mesh: copied to gt/objects.json\n");
    return kExitOk;
  }
  if (!a.positional.empty()) throw std::invalid_argument("unexpected argument '" + a.positional.front() + "'");
  if (!a.has("out")) throw std::invalid_argument("--out DIR is required");
  if (a.has("gt") && !a.has("mesh"))
    throw std::invalid_argument("--gt is only for --mesh (generated scenes write their own)");
  const int scenes = a.get_int_in("scenes", 1, 1, 100000);
  if (a.has("mesh") && scenes != 1) throw std::invalid_argument("--scenes must be 1 with --mesh");
  if (a.has("mesh") && a.has("occlusion"))
    throw std::invalid_argument("--occlusion is only for generated rooms (a --mesh has its own layout)");
  if (a.has("mesh") && a.has("style"))
    throw std::invalid_argument("--style is only for generated rooms (a --mesh is drawn as it is)");

  synth::SynthOptions o;
  o.frames = a.get_int_in("frames", 300, 1, 100000);
  o.seed = parse_seed(a.get("seed", "0"));
  o.occlusion = synth::parse_occlusion(a.get("occlusion", "normal"));
  o.style = synth::parse_style(a.get("style", "procedural"));
  if (o.style == synth::Style::Photo && a.has("jpeg-quality"))
    throw std::invalid_argument("--jpeg-quality is drawn per scene with --style photo");
  const auto [w, h] = parse_resolution(a.get("resolution", "320x240"));
  o.sequence.camera = synth::scannet_camera(w, h);
  o.sequence.threads = a.get_int_in("threads", int(std::max(1u, std::thread::hardware_concurrency())), 1, 256);
  o.sequence.supersample = a.get_int_in("supersample", 2, 1, 4);
  o.sequence.jpeg_quality = a.get_int_in("jpeg-quality", 90, 1, 100);
  const std::string colour = a.get("color", "jpg");
  if (colour != "jpg" && colour != "png")
    throw std::invalid_argument("--color expects jpg or png, got '" + colour + "'");
  o.sequence.png_colour = colour == "png";

  std::optional<pipeline::Progress> progress;  // one per scene
  o.sequence.on_frame = [&](size_t done, size_t total) {
    if (done == 0) return void(progress.emplace("odam synth", total));
    progress->step();
    if (done == total) progress->finish();
  };

  const std::filesystem::path out = a.get("out");
  const bool made_out = !std::filesystem::exists(out);
  io::create_folder(out);
  // A synth that fails (a broken --mesh, a full disk) leaves no empty --out behind; each finished
  // scene stays, as it is whole.
  struct RemoveIfEmpty {
    std::filesystem::path dir;
    ~RemoveIfEmpty() {
      std::error_code ec;
      if (!dir.empty() && std::filesystem::is_empty(dir, ec)) std::filesystem::remove(dir, ec);
    }
  } const cleanup{made_out ? out : std::filesystem::path()};

  const auto t0 = std::chrono::steady_clock::now();
  long frames = 0;
  auto report = [&](const synth::SceneReport& r) {
    frames += r.frames;
    std::printf("%s: %d frames, %d objects, %.1f s (%.1f frames/s)\n", (out / r.name).string().c_str(), r.frames,
                r.objects, r.seconds, r.frames / std::max(r.seconds, 1e-9));
    std::fflush(stdout);
  };
  if (a.has("mesh")) {
    std::optional<std::filesystem::path> gt;
    if (a.has("gt")) gt = a.get("gt");
    report(synth::write_mesh_scene(out, a.get("mesh"), gt, o));
  } else {
    for (int i = 0; i < scenes; ++i) report(synth::write_room_scene(out, i, o));
  }
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (scenes > 1)
    std::printf("%d scenes, %ld frames in %.1f s (%.1f frames/s)\n", scenes, frames, s, frames / std::max(s, 1e-9));
  return kExitOk;
}

}  // namespace odam::cli
