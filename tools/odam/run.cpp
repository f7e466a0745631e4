// odam run: a posed RGB sequence in, an object map out (detector -> association -> online
// back-end -> final fit -> merge -> re-fit), with pictures, and scores when there is ground truth.
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "host/detector/output_files.h"
#include "host/eval/assignments_file.h"
#include "host/eval/association_report.h"
#include "host/eval/files.h"
#include "host/eval/map_boxes.h"
#include "host/eval/table.h"
#include "host/io/atomic_file.h"
#include "host/io/detections_file.h"
#include "host/pipeline/map_scores.h"
#include "host/pipeline/output_folder.h"
#include "host/pipeline/run_outputs.h"
#include "host/pipeline/run_sequence.h"
#include "tools/odam/run_models.h"
#include "tools/odam/sequence_args.h"

namespace odam::cli {

namespace {

// Prints the tables and writes them to `json`.
void report_scores(const pipeline::SequenceRun& run, std::span<const eval::GroundTruth> gt,
                   const std::filesystem::path& json) {
  auto pred = eval::predictions(run.map.objects, "");
  std::vector<eval::GroundTruth> truth(gt.begin(), gt.end());
  eval::reconcile_scenes(pred, truth);
  const auto scores = eval::score_boxes(pred, truth);
  for (const auto& e : scores) std::printf("\n%s", eval::format_table(e, eval::Protocol::Released).c_str());
  eval::write_results(json, scores);
  if (const auto a = pipeline::score_association(run.map.assignments))
    std::printf("\n%s", eval::format_association(*a, *pipeline::score_identity(run.map.assignments)).c_str());
}

}  // namespace

int cmd_run(const std::vector<std::string>& argv) {
  std::vector<std::string> flags = kModelFlags, valued = kModelValued;
  flags.insert(flags.end(), {"help", "profile", "no-gt"});
  valued.insert(valued.end(), {"out", "detections", "gt", "stride", "max-frames", "overlays"});
  const Args a = parse(argv, flags, valued);
  if (a.has("help")) {
    std::printf(
        "usage: odam run SEQ --out DIR [options]\n"
        "Turns a posed RGB sequence (ScanNet export layout: color/, pose/, intrinsic/; or a ScanNet .sens file;\n"
        "docs/files.md) into an object map: detector, association (3D IoU or the GNN), super-quadric back-end\n"
        "with track merging, as --preset says (default odam). Writes DIR/map.json, DIR/objects.ply,\n"
        "DIR/objects.glb, DIR/map.html (the map in 3D for a browser), DIR/overlays/<frame>.jpg, DIR/topdown.png\n"
        "and DIR/detections.json; with ground truth (SEQ/gt/objects.json, or --gt) it prints the evaluation\n"
        "table, and writes DIR/eval.json and the ground truth it scored against, DIR/gt.json.\n"
        "  --detections FILE     use these per-frame detections (odam oracle, or a previous run's detections.json)\n"
        "                        instead of the detector\n"
        "  --gt GT.json          score against these boxes (odam gt-from-scan2cad) instead of SEQ/gt/objects.json\n"
        "  --no-gt               leave SEQ/gt/objects.json unused: no scores\n"
        "  --overlays N          an overlay for every N-th frame (default 1; 0: none)\n"
        "  --profile             per-stage and per-layer timing: printed, and DIR/profile.json\n"
        "%s%s"
        "The settings these options give (written to map.json's meta too):\n%s",
        kSequenceOptionsHelp, kModelOptionsHelp, pipeline::describe(pipeline_settings(a)).c_str());
    return kExitOk;
  }
  if (a.positional.size() != 1) throw std::invalid_argument("expected one sequence folder (odam run SEQ --out DIR)");
  if (!a.has("out")) throw std::invalid_argument("--out DIR is required");
  const int overlays = a.get_int("overlays", 1);
  if (overlays < 0) throw std::invalid_argument("--overlays expects 0 or a positive integer");
  const std::filesystem::path out = a.get("out");

  // Every input, and the output folder, before the first frame: a run fails before it starts.
  const io::Sequence sequence(a.positional[0], sequence_options(a));
  if (a.has("gt") && a.has("no-gt")) throw std::invalid_argument("--gt and --no-gt exclude each other");
  std::optional<std::vector<eval::GroundTruth>> gt;
  if (a.has("gt"))
    gt = eval::read_ground_truth(a.get("gt"));
  else if (!a.has("no-gt"))
    gt = eval::read_sequence_ground_truth(sequence);
  std::optional<io::DetectionsFile> external;
  if (a.has("detections")) external = io::read_detections(a.get("detections"));
  pipeline::OutputFolder folder(out);  // written in full, then swapped in (commit below)
  const std::filesystem::path staged = folder.staging();
  RunModels models(a);  // its settings and device, before anything is printed: a refusal is one line
  std::fprintf(stderr, "%s\n", describe(sequence).c_str());

  pipeline::RunProfile profile;
  pipeline::RunProfile* prof = a.has("profile") ? &profile : nullptr;
  pipeline::DetectionSource source;
  if (external) {
    source = pipeline::file_source(sequence, *external, a.get("detections"));
  } else {
    models.load_detector(a);
    std::fprintf(stderr, "detector: %s, input short side %u, max %u\n",
                 models.detector->architecture().summary().c_str(), models.detector_run.short_side,
                 models.detector_run.max_size);
    source = pipeline::detector_source(sequence, models.detector_run, prof);
  }
  models.load_associator(a);

  pipeline::SequenceMapper mapper({sequence.k(), sequence.width(), sequence.height()}, models.prior_or_null(),
                                  models.mapper_options(), prof);
  pipeline::Progress progress("odam run", sequence.size());
  const pipeline::SequenceRun run = pipeline::run_sequence(sequence, source, mapper, &progress);
  const double fps = progress.frames_per_second();

  nlohmann::ordered_json meta = {{"run", folder.run_id()},
                                 {"sequence", sequence.name()},
                                 {"frames", sequence.size()},
                                 {"detections", external ? a.get("detections") : "detector"}};
  meta.update(pipeline::map_meta(models.settings, run.map));
  {
    pipeline::RunProfile::Scope s(profile, "outputs");
    pipeline::write_map_files(staged, run.map.objects, meta);
    io::write_detections(staged / "detections.json", run.detections,
                         {{"source", "odam run"}, {"sequence", sequence.name()}});
    eval::write_assignments(staged / "assignments.json", pipeline::assigned_detections(run.map.assignments),
                            {{"source", "odam run"}, {"sequence", sequence.name()}});
    pipeline::write_pictures(staged, sequence, run.map.objects, gt.value_or(std::vector<eval::GroundTruth>{}),
                             {size_t(overlays)});
  }
  std::printf("%s: %zu frames at %.1f frames/s, preset %s, %zu tracks, %zu objects -> %s\n", sequence.name().c_str(),
              sequence.size(), fps, std::string(pipeline::name(models.settings.preset)).c_str(), run.map.tracks,
              run.map.objects.size(), (out / "map.json").c_str());
  if (gt) {
    report_scores(run, *gt, staged / "eval.json");
    eval::write_ground_truth(staged / "gt.json", sequence.name(), *gt);
  }
  if (prof) {
    std::printf("\n%s", profile.table().c_str());
    io::write_file_atomically(staged / "profile.json", profile.to_json().dump(1) + "\n");
  }
  folder.commit();
  return validation_status(*models.device, "run");
}

}  // namespace odam::cli
