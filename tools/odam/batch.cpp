// odam batch: every scene of a list (ScanNet's scannetv2_val.txt layout) through odam run, one
// process per scene, resumable, with the scores pooled over the scenes as the released
// evaluation pools them; --shard splits a list over machines and --merge pools their folders.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "host/core/error.h"
#include "host/eval/files.h"
#include "host/io/atomic_file.h"
#include "host/io/file.h"
#include "host/io/scan2cad.h"
#include "host/io/scene_list.h"
#include "host/pipeline/batch_folder.h"
#include "tools/odam/child_process.h"
#include "tools/odam/gt_noise_args.h"
#include "tools/odam/run_models.h"
#include "tools/odam/scan2cad_gt.h"
#include "tools/odam/sequence_args.h"

namespace odam::cli {

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// The options of odam batch itself; every other one goes to each scene's odam run.
const std::vector<std::string> kBatchFlags = {"help", "merge", "model-center"};
const std::vector<std::string> kBatchValued = {"root",       "out",  "scan2cad", "jobs",   "shard",
                                               "detections", "json", "gt-noise", "gt-seed"};
const std::vector<std::string> kRunValued = {"stride", "max-frames", "overlays"};

bool is_batch_option(const std::string& key) {
  return std::find(kBatchFlags.begin(), kBatchFlags.end(), key) != kBatchFlags.end() ||
         std::find(kBatchValued.begin(), kBatchValued.end(), key) != kBatchValued.end();
}

// The run options, as odam run takes them (sorted by name: the same options give the same list).
std::vector<std::string> run_options(const Args& a) {
  std::vector<std::string> out;
  for (const auto& [key, value] : a.options) {
    if (is_batch_option(key)) continue;
    out.push_back("--" + key);
    if (std::find(kModelFlags.begin(), kModelFlags.end(), key) == kModelFlags.end()) out.push_back(value);
  }
  return out;
}

int merge(const Args& a) {
  if (a.positional.empty())
    throw std::invalid_argument("--merge expects the batch folders to pool (odam batch --merge DIR...)");
  for (const char* k : {"root", "out", "scan2cad", "jobs", "shard", "detections"})
    if (a.has(k))
      throw std::invalid_argument(std::string("--merge pools finished folders: --") + k + " does not apply");
  if (a.has("json")) io::check_output_file(a.get("json"));
  std::vector<fs::path> folders;
  std::map<std::string, std::string> where;  // scene -> the folder it finished in
  const nlohmann::json settings = pipeline::BatchFolder(a.positional[0]).settings();
  for (const std::string& dir : a.positional) {
    const pipeline::BatchFolder folder(dir);
    const nlohmann::json s = folder.settings();
    if (s != settings)
      throw Error(dir + "/batch.json: run with other settings than " + a.positional[0] + " (" + s.dump() + " against " +
                  settings.dump() + "); their maps do not pool");
    for (const std::string& scene : folder.finished_scenes()) {
      if (const auto [it, fresh] = where.emplace(scene, dir); !fresh)
        throw Error("scene " + scene + " finished in both " + it->second + " and " + dir + " (pool each scene once)");
      folders.push_back(folder.scene(scene));
    }
  }
  std::printf("%zu batch folder(s), %zu finished scene(s)\n\n", a.positional.size(), folders.size());
  const pipeline::BatchScores scores = pipeline::score_scenes(folders, gt_noise(a));
  std::printf("%s", pipeline::format_scores(scores).c_str());
  if (a.has("json")) io::write_file_atomically(a.get("json"), pipeline::scores_json(scores).dump(1) + "\n");
  return kExitOk;
}

}  // namespace

int cmd_batch(const std::vector<std::string>& argv) {
  std::vector<std::string> flags = kModelFlags, valued = kModelValued;
  flags.insert(flags.end(), kBatchFlags.begin(), kBatchFlags.end());
  valued.insert(valued.end(), kBatchValued.begin(), kBatchValued.end());
  valued.insert(valued.end(), kRunValued.begin(), kRunValued.end());
  const Args a = parse(argv, flags, valued);
  if (a.has("help")) {
    std::printf(
        "usage: odam batch LIST --root DIR --out DIR [--scan2cad full_annotations.json [--model-center]]\n"
        "                  [--jobs N] [--shard K/N] [--detections DIR] [odam run options]\n"
        "       odam batch --merge DIR... [--json FILE]\n"
        "Runs odam run on every scene of LIST (one scene id per line, as ScanNet's scannetv2_val.txt): ROOT/<scene>\n"
        "is an export folder, a folder holding the scene's .sens (ScanNet's scans/ layout) or any layout odam run\n"
        "reads. Each scene's outputs go to OUT/<scene>/ with its log, OUT/<scene>/run.log. Then prints the scores\n"
        "pooled over the scenes with ground truth (the released protocol at IoU 0.25 and 0.5, each scene matched on\n"
        "its own) and writes them to OUT/pooled.md and OUT/pooled.json (docs/pipeline.md, \"Batches\").\n"
        "Resumable: a scene whose OUT/<scene>/map.json exists is kept; one that was cut short left nothing and runs\n"
        "again. OUT/batch.json records the run options, and a batch with other options into the same OUT is refused.\n"
        "  --scan2cad FILE   score every scene against its Scan2CAD boxes (as odam gt-from-scan2cad, aligned by\n"
        "                    ROOT/<scene>/<scene>.txt); without it, against each scene's own (gt/objects.json,\n"
        "                    or an ARKitScenes capture's annotation)\n"
        "  --model-center    with --scan2cad: boxes centred on the CAD model's bounding box\n"
        "  --jobs N          scenes run at once, each its own process (default 1)\n"
        "  --shard K/N       only the K-th of N parts of the list: its scenes K, K+N, K+2N, ... (1-based), so\n"
        "                    that a Slurm job array or GNU parallel spreads a list over machines; their OUT\n"
        "                    folders (or one shared OUT) pool with --merge; the table goes to OUT/pooled.K-of-N.md\n"
        "  --detections DIR  per-scene detections DIR/<scene>.json (odam oracle's format) instead of the detector\n"
        "  --merge DIR...    pool the finished scenes of batch folders run with the same settings (each scene once)\n"
        "  --json FILE       with --merge: also write the pooled scores as JSON\n"
        "%s"
        "Every other option (--preset, --association, --stride, --short-side, ...) goes to odam run unchanged.\n",
        kGtNoiseHelp);
    return kExitOk;
  }
  if (a.has("merge")) return merge(a);
  if (a.has("json")) throw std::invalid_argument("--json goes with --merge (a batch writes OUT/pooled.json)");
  if (a.positional.size() != 1)
    throw std::invalid_argument("expected one scene list (odam batch LIST --root DIR --out DIR)");
  for (const char* k : {"root", "out"})
    if (!a.has(k)) throw std::invalid_argument(std::string("--") + k + " DIR is required (see --help)");
  if (a.has("model-center") && !a.has("scan2cad")) throw std::invalid_argument("--model-center goes with --scan2cad");
  const int jobs = a.get_int_in("jobs", 1, 1, 64);
  const eval::AnnotationNoise noise = gt_noise(a);
  const io::Shard shard = a.has("shard") ? io::parse_shard(a.get("shard")) : io::Shard{};
  // The run options are checked here, once, rather than failing every scene the same way.
  (void)pipeline_settings(a);
  (void)sequence_options(a);
  (void)a.get_int_in("overlays", 1, 0, 1000000);

  const std::vector<std::string> listed = io::read_scene_list(a.positional[0]);
  const std::vector<std::string> scenes = io::shard_of(listed, shard);
  const fs::path root = a.get("root");
  if (!fs::is_directory(root)) throw Error(root.string() + ": not a folder (--root holds the scenes of the list)");
  std::vector<std::string> missing;
  for (const std::string& s : scenes)
    if (!fs::exists(root / s)) missing.push_back(s);
  if (!missing.empty())
    throw Error(root.string() + ": " + std::to_string(missing.size()) + " of the " + std::to_string(scenes.size()) +
                " scenes have no folder there (" + first_of(missing) + ")");
  const fs::path detections = a.get("detections");
  if (a.has("detections")) {
    for (const std::string& s : scenes)
      if (!fs::is_regular_file(detections / (s + ".json"))) missing.push_back(s);
    if (!missing.empty())
      throw Error(detections.string() + ": no <scene>.json for " + std::to_string(missing.size()) + " scene(s) (" +
                  (detections / (missing[0] + ".json")).string() + ")");
  }
  std::optional<io::Scan2CadAnnotations> annotations;
  if (a.has("scan2cad")) annotations.emplace(a.get("scan2cad"));

  const std::vector<std::string> forwarded = run_options(a);
  // What makes the maps and scores comparable; not the paths, which differ between the machines
  // of a sharded batch.
  const nlohmann::json settings = {
      {"run_options", forwarded},
      {"detections", a.has("detections") ? "--detections DIR/<scene>.json" : "the detector"},
      {"ground_truth",
       annotations ? (a.has("model-center") ? "Scan2CAD, model centres" : "Scan2CAD") : "each scene's own"}};
  const pipeline::BatchFolder folder(a.get("out"));
  folder.claim(settings);

  std::vector<std::string> queue;
  for (const std::string& s : scenes)
    if (!folder.finished(s)) queue.push_back(s);
  std::fprintf(
      stderr, "odam batch: %zu scene(s)%s, %zu finished earlier (kept), %zu to run, %d at a time\n", scenes.size(),
      a.has("shard") ? (" (part " + a.get("shard") + " of " + std::to_string(listed.size()) + ")").c_str() : "",
      scenes.size() - queue.size(), queue.size(), jobs);

  // Each scene's Scan2CAD boxes, before any scene runs: a malformed entry fails the batch now.
  const fs::path gt_dir = folder.dir() / ".scan2cad";  // scene ids cannot start with '.'
  std::vector<std::string> absent;
  if (annotations) {
    io::create_folder(gt_dir);
    for (const std::string& s : queue) {
      if (!annotations->has(s)) {
        absent.push_back(s);
        continue;
      }
      eval::write_ground_truth(
          gt_dir / (s + ".json"), s,
          scene_folder_ground_truth(*annotations, s, root / s, {.model_center = a.has("model-center")}).boxes);
    }
    if (!absent.empty())
      std::fprintf(stderr, "odam batch: no Scan2CAD entry for %zu scene(s) (%s): they run but are not scored\n",
                   absent.size(), first_of(absent).c_str());
  }

  struct Running {
    std::string scene;
    Clock::time_point start;
  };
  std::map<pid_t, Running> running;
  std::vector<std::string> failed;
  int exit_code = kExitOk;
  size_t next = 0, done = 0;
  while (next < queue.size() || !running.empty()) {
    while (next < queue.size() && running.size() < size_t(jobs)) {
      const std::string& s = queue[next++];
      std::vector<std::string> args = {"run", (root / s).string(), "--out", folder.scene(s).string()};
      if (annotations) {  // scored against Scan2CAD only, never the scene's own gt/objects.json
        if (annotations->has(s))
          args.insert(args.end(), {"--gt", (gt_dir / (s + ".json")).string()});
        else
          args.push_back("--no-gt");
      }
      if (a.has("detections")) args.insert(args.end(), {"--detections", (detections / (s + ".json")).string()});
      args.insert(args.end(), forwarded.begin(), forwarded.end());
      io::create_folder(folder.scene(s));
      running[start_odam(args, folder.log(s))] = {s, Clock::now()};
    }
    const Finished f = wait_for_child();
    const auto it = running.find(f.pid);
    if (it == running.end()) continue;
    const Running r = it->second;
    running.erase(it);
    const double seconds = std::chrono::duration<double>(Clock::now() - r.start).count();
    ++done;
    if (f.exit_code == kExitOk && folder.finished(r.scene)) {
      std::fprintf(stderr, "[%zu/%zu] %s: finished in %.1f s\n", done, queue.size(), r.scene.c_str(), seconds);
    } else {
      failed.push_back(r.scene);
      exit_code = f.exit_code == kExitBadInput && exit_code != kExitFailure ? kExitBadInput : kExitFailure;
      std::fprintf(stderr, "[%zu/%zu] %s: failed (exit %d) after %.1f s: %s (log %s)\n", done, queue.size(),
                   r.scene.c_str(), f.exit_code, seconds, last_line(folder.log(r.scene)).c_str(),
                   folder.log(r.scene).c_str());
    }
  }

  std::vector<fs::path> finished;
  for (const std::string& s : scenes)
    if (folder.finished(s)) finished.push_back(folder.scene(s));
  std::printf("%zu of %zu scene(s) finished\n\n", finished.size(), scenes.size());
  const pipeline::BatchScores scores = pipeline::score_scenes(finished, noise);
  const std::string table = pipeline::format_scores(scores);
  std::printf("%s", table.c_str());
  const std::string name =
      a.has("shard") ? "pooled." + std::to_string(shard.k) + "-of-" + std::to_string(shard.n) : std::string("pooled");
  io::write_file_atomically(folder.dir() / (name + ".md"), table);
  io::write_file_atomically(folder.dir() / (name + ".json"), pipeline::scores_json(scores).dump(1) + "\n");
  if (!failed.empty())
    std::printf("\n%zu scene(s) failed: %s (each OUT/<scene>/run.log says why; run the batch again to retry them)\n",
                failed.size(), first_of(failed).c_str());
  return exit_code;
}

}  // namespace odam::cli
