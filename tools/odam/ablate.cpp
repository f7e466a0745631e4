// odam ablate: the paper's ablations (Tables 2 and 3) on several sequences with ground truth:
// representation, optimisation and prior, GNN against 3D-IoU association, and oracle detections
// against the detector, pooled over the sequences.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>

#include "host/core/camera.h"
#include "host/core/error.h"
#include "host/eval/assignments_file.h"
#include "host/eval/files.h"
#include "host/eval/map_boxes.h"
#include "host/eval/table.h"
#include "host/io/atomic_file.h"
#include "host/io/checkpoint.h"
#include "host/io/file.h"
#include "host/oracle/oracle.h"
#include "host/pipeline/instance_labels.h"
#include "host/pipeline/map_scores.h"
#include "host/pipeline/output_folder.h"
#include "host/pipeline/run_outputs.h"
#include "host/pipeline/run_sequence.h"
#include "tools/odam/run_models.h"
#include "tools/odam/sequence_args.h"

namespace odam::cli {

namespace {

struct Variant {
  const char* key;  // for --rows
  const char* name;
  bool oracle = false;                                    // ground-truth detections instead of the detector's
  bool swap_association = false;                          // the other association than the run's (GNN <-> 3D IoU)
  std::optional<backend::Representation> representation;  // none: the run's (odam run's default: cuboid)
  backend::PriorKind prior = backend::PriorKind::Paper;
  bool optimise = true;
  bool by_instance = false;  // detections join their ground-truth instance's track
  bool free_fit = false;     // --anchor none: the paper's fit, whatever the run's anchor
  bool no_floor = false;     // --floor none, whatever the run's floor
  // Every setting from this preset instead of the run's (host/pipeline/preset.h); the fields
  // above are then ignored.
  std::optional<pipeline::Preset> preset;
};

using R = backend::Representation;
using P = backend::PriorKind;
const Variant kVariants[] = {
    {"full", "full: cuboid, prior, anchor, floor"},
    {.key = "superquadric", .name = "super-quadric (the paper's)", .representation = R::SuperQuadric},
    {.key = "ellipsoid", .name = "ellipsoid", .representation = R::Ellipsoid},
    {.key = "no-opt", .name = "no optimisation", .optimise = false},
    {.key = "no-prior", .name = "no prior", .prior = P::None},
    {.key = "free-fit", .name = "no anchor (the paper's free fit)", .free_fit = true},
    {.key = "no-floor", .name = "no floor", .no_floor = true},
    {"other-assoc", "other association", false, true},
    {.key = "gt-assoc", .name = "ground-truth association", .by_instance = true},
    {"oracle", "oracle detections", true},
    {"oracle-other", "oracle detections, other association", true, true},
    {.key = "released", .name = "released pipeline (--preset released)", .preset = pipeline::Preset::Released},
    {.key = "paper", .name = "paper pipeline (--preset paper)", .preset = pipeline::Preset::Paper},
};

// "other association" rows say which one they use, and whether the GNN's are checked by 3D IoU.
std::string variant_name(const Variant& v, bool gnn, bool checks) {
  const std::string checked = checks ? ", 3D-IoU checks" : "";
  const std::string assoc = gnn ? "GNN" + checked : "3D IoU";
  const std::string other = gnn ? "3D IoU association" : "GNN association" + checked;
  std::string name = v.name;
  if (v.by_instance || v.preset) return name;
  if (const auto at = name.find("other association"); at != std::string::npos)
    return name.replace(at, std::string("other association").size(), other);
  return name + " (" + assoc + ")";
}

// The --rows keys, comma-separated, in table order.
std::string row_keys() {
  std::string all;
  for (const Variant& v : kVariants) all += std::string(all.empty() ? "" : ", ") + v.key;
  return all;
}

// --rows KEY,KEY,... (default: all rows), in table order.
std::vector<Variant> selected_rows(const Args& a) {
  if (!a.has("rows")) return {std::begin(kVariants), std::end(kVariants)};
  const std::vector<std::string> keys = comma_list(a.get("rows"));
  for (const std::string& k : keys)
    if (std::none_of(std::begin(kVariants), std::end(kVariants), [&](const Variant& v) { return k == v.key; }))
      throw std::invalid_argument("--rows: unknown row '" + k + "', expected some of " + row_keys());
  std::vector<Variant> rows;
  for (const Variant& v : kVariants)
    if (std::find(keys.begin(), keys.end(), v.key) != keys.end()) rows.push_back(v);
  return rows;
}

struct Pooled {
  std::vector<eval::Prediction> pred;
  std::vector<eval::GroundTruth> gt;
  int correct = 0, counted = 0;
  eval::IdentityScore identity;  // summed over the sequences
};

// One table row from the variant's scores at kThresholds.
std::string row(const std::string& name, std::span<const eval::Evaluation> e, const Pooled& p) {
  // "-" where no detection has a known instance.
  char accuracy[16] = "-", idf1[16] = "-", switches[16] = "-", frags[16] = "-";
  if (p.counted) {
    std::snprintf(accuracy, sizeof accuracy, "%.3f", double(p.correct) / p.counted);
    std::snprintf(idf1, sizeof idf1, "%.3f", p.identity.idf1());
    std::snprintf(switches, sizeof switches, "%d", p.identity.switches);
    std::snprintf(frags, sizeof frags, "%d", p.identity.fragmentations);
  }
  const auto& a = e[0].average;
  const auto& b = e[1].average;
  char line[256];
  std::snprintf(line, sizeof line, "| %-44s | %5.1f | %5.1f | %5.1f | %5.1f | %5.1f | %5.1f | %s | %s | %s | %s |\n",
                name.c_str(), 100 * a.precision(), 100 * a.recall(), 100 * a.f1(), 100 * b.precision(),
                100 * b.recall(), 100 * b.f1(), accuracy, idf1, switches, frags);
  return line;
}

// The pooled identity counts (the per-object rows are in each row's assignments.json).
nlohmann::ordered_json identity_json(const eval::IdentityScore& s) {
  return {{"idf1", s.idf1()},
          {"idtp", s.idtp},
          {"object_frames", s.object_frames},
          {"track_frames", s.track_frames},
          {"switches", s.switches},
          {"fragmentations", s.fragmentations}};
}

}  // namespace

int cmd_ablate(const std::vector<std::string>& argv) {
  std::vector<std::string> flags = kModelFlags, valued = kModelValued;
  flags.push_back("help");
  valued.insert(valued.end(), {"out", "rows", "stride", "max-frames", "detections"});
  const Args a = parse(argv, flags, valued);
  if (a.has("help")) {
    std::printf(
        "usage: odam ablate SEQ... --out DIR [options]\n"
        "Runs the ablations of the paper's Tables 2 and 3 on sequences that have ground truth (gt/objects.json\n"
        "and gt/instances/): the full system (odam run's defaults: cuboids), super-quadrics and ellipsoids instead,\n"
        "no optimisation, no prior, no anchor (the paper's free fit), no floor, the other association (rows use\n"
        "--association, default iou; \"other\" rows swap GNN and 3D IoU), the detector's detections associated\n"
        "by their ground-truth instances, and exact oracle detections instead of the detector (amodal boxes\n"
        "when the detector's odam_meta says it learned those).\n"
        "The detector runs once per sequence; its detections get the ground-truth instance of the oracle box\n"
        "they overlap most (2D IoU >= 0.5) so the association accuracy, IDF1, ID switches and fragmentations\n"
        "are measured for them too (docs/evaluation.md). Scores are pooled over the sequences (released\n"
        "protocol). Writes DIR/ablation.md, DIR/ablation.json, DIR/<sequence>/detections.json and each row's\n"
        "map, DIR/<sequence>/<row key>/map.json, objects.ply and assignments.json (for odam eval --assignments).\n"
        "  --rows KEY,...        only these rows (default: all), of\n"
        "                        %s\n"
        "  --detections DIR      DIR/<sequence name>.json (odam oracle's format, e.g. with correlated noise) in\n"
        "                        place of the detector, for every row but the oracle rows; the detector is not run\n"
        "%s%s",
        row_keys().c_str(), kSequenceOptionsHelp, kModelOptionsHelp);
    return kExitOk;
  }
  if (a.positional.empty()) throw std::invalid_argument("expected one or more sequence folders");
  if (!a.has("out")) throw std::invalid_argument("--out DIR is required");
  for (const char* k : {"representation", "prior", "no-optimization", "anchor"})
    if (a.has(k))
      throw std::invalid_argument(std::string("--") + k + " is set by each ablation row, not on the command line");
  const std::vector<Variant> rows = selected_rows(a);  // refused before any model loads
  // Written in full, then swapped in (commit below): a failed or interrupted ablation leaves DIR as
  // it was. The sequence folders it writes replace those of the same name.
  constexpr std::string_view kAblateOutputs[] = {"ablation.md", "ablation.json"};
  pipeline::OutputFolder folder(a.get("out"), kAblateOutputs);
  const std::filesystem::path& out = folder.staging();

  RunModels models(a);
  const std::optional<std::filesystem::path> given =
      a.has("detections") ? std::optional<std::filesystem::path>(a.get("detections")) : std::nullopt;
  if (given) {
    // Every sequence's file, before anything runs.
    for (const std::string& dir : a.positional) {
      const std::filesystem::path file = *given / (io::Sequence(dir, sequence_options(a)).name() + ".json");
      if (!std::filesystem::is_regular_file(file))
        throw Error(file.string() + ": missing (--detections DIR needs DIR/<sequence name>.json for every sequence)");
    }
    // Only the checkpoint's meta: whether the oracle rows draw amodal boxes.
    models.detector_meta = detector::read_meta(io::read_checkpoint(detector_path(a)));
  } else {
    models.load_detector(a);
  }
  const bool gnn = models.settings.association == pipeline::Association::Gnn;  // "other" rows swap it
  const auto row_name = [&](const Variant& v) { return variant_name(v, gnn, models.settings.gnn_checks); };
  models.load_associator(a, true);
  std::vector<Pooled> pooled(rows.size());
  for (const std::string& dir : a.positional) {
    const io::Sequence sequence(dir, sequence_options(a));
    std::fprintf(stderr, "%s\n", describe(sequence).c_str());
    std::vector<eval::GroundTruth> gt = eval::read_ground_truth(sequence.gt_objects_path());
    for (auto& g : gt) g.scene = sequence.name();
    // The oracle draws the boxes the detector learned, so that it is the detector's upper bound.
    oracle::OracleOptions oracle_options;
    oracle_options.amodal = models.detector_meta.amodal_boxes;
    const io::DetectionsFile oracle = oracle::oracle_detections(sequence, oracle_options);
    io::DetectionsFile detected;
    if (given) {
      detected = io::read_detections(*given / (sequence.name() + ".json"));
      if (!detected.has_instances) pipeline::label_instances(detected, oracle);
    } else {
      pipeline::Progress progress("detector " + sequence.name(), sequence.size());
      const auto source = pipeline::detector_source(sequence, models.detector_run, nullptr);
      for (size_t k = 0; k < sequence.size(); ++k) {
        detected.frames.push_back(source(k));
        progress.step();
      }
      progress.finish();
      detected.width = sequence.width();
      detected.height = sequence.height();
      detected.has_3d = true;
      pipeline::label_instances(detected, oracle);
      io::create_folder(out / sequence.name());  // in the staging folder
      io::write_detections(out / sequence.name() / "detections.json", detected, {{"source", "odam ablate"}});
    }
    const CameraModel camera{sequence.k(), sequence.width(), sequence.height()};
    for (size_t v = 0; v < rows.size(); ++v) {
      const Variant& var = rows[v];
      pipeline::MapperOptions mo = models.mapper_options();
      pipeline::PipelineSettings& s = mo.settings;
      mo.by_instance = var.by_instance;
      if (var.preset) {
        s = pipeline::preset_settings(*var.preset);
      } else {
        if (var.swap_association) s.association = gnn ? pipeline::Association::Iou : pipeline::Association::Gnn;
        s.fit.representation = var.representation.value_or(s.fit.representation);
        s.fit.prior = var.prior;
        if (var.free_fit) s.fit.anchor = backend::Anchor::None;
        s.optimise = var.optimise;
        if (var.no_floor) s.floor.prior = backend::FloorPrior::None;
      }
      pipeline::SequenceMapper mapper(camera, s.fit.prior == P::None ? nullptr : &models.prior, mo);
      const io::DetectionsFile& dets = var.oracle ? oracle : detected;
      const auto run =
          pipeline::run_sequence(sequence, pipeline::file_source(sequence, dets, sequence.name()), mapper, nullptr);
      nlohmann::ordered_json meta = {{"sequence", sequence.name()}, {"row", row_name(var)}};
      meta.update(pipeline::map_meta(s, run.map));
      pipeline::write_map_files(out / sequence.name() / var.key, run.map.objects, meta);
      for (auto& p : eval::predictions(run.map.objects, sequence.name())) pooled[v].pred.push_back(p);
      pooled[v].gt.insert(pooled[v].gt.end(), gt.begin(), gt.end());
      if (const auto s = pipeline::score_association(run.map.assignments)) {
        pooled[v].correct += s->correct;
        pooled[v].counted += s->counted;
      }
      if (const auto s = pipeline::score_identity(run.map.assignments)) pooled[v].identity.add(*s);
      eval::write_assignments(out / sequence.name() / var.key / "assignments.json",
                              pipeline::assigned_detections(run.map.assignments),
                              {{"sequence", sequence.name()}, {"row", row_name(var)}});
      std::fprintf(stderr, "  %-44s %zu objects\n", row_name(var).c_str(), run.map.objects.size());
    }
  }

  std::string table =
      "| variant | P@0.25 | R@0.25 | F1@0.25 | P@0.5 | R@0.5 | F1@0.5 | association accuracy | IDF1 | ID switches "
      "| fragmentations |\n"
      "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n";
  nlohmann::ordered_json j = {{"sequences", a.positional}, {"variants", nlohmann::ordered_json::array()}};
  std::vector<std::vector<eval::Evaluation>> scores;
  for (size_t v = 0; v < rows.size(); ++v) {
    const auto& e = scores.emplace_back(eval::score_boxes(pooled[v].pred, pooled[v].gt));
    table += row(row_name(rows[v]), e, pooled[v]);
    j["variants"].push_back({{"name", row_name(rows[v])},
                             {"scores", eval::results_json(e)},
                             {"association_correct", pooled[v].correct},
                             {"association_counted", pooled[v].counted},
                             {"identity", identity_json(pooled[v].identity)}});
  }
  // The first row (the full system unless --rows leaves it out) per class, as the paper's Table 1.
  std::string per_class;
  for (const auto& e : scores[0]) per_class += "\n" + eval::format_table(e, eval::Protocol::Released);
  table += "\n" + row_name(rows[0]) + ", per class:\n```" + per_class + "```\n";
  std::printf("%zu sequence(s), pooled:\n\n%s", a.positional.size(), table.c_str());
  io::write_file_atomically(out / "ablation.md", table);
  io::write_file_atomically(out / "ablation.json", j.dump(1) + "\n");
  folder.commit();
  return validation_status(*models.device, "ablate");
}

}  // namespace odam::cli
