// odam view: a map.json as map.html, the self-contained 3D page that odam run writes beside its
// map (docs/viewer.md), for a map made elsewhere or shown with other ground truth.
#include <cstdio>
#include <filesystem>
#include <optional>
#include <stdexcept>

#include "host/backend/map_reader.h"
#include "host/eval/files.h"
#include "host/io/file.h"
#include "host/viewer/map_page.h"
#include "tools/odam/cli.h"
#include "tools/odam/sequence_args.h"

namespace odam::cli {

int cmd_view(const std::vector<std::string>& argv) {
  const Args a = parse(argv, {"help"}, {"gt", "seq", "out", "stride", "max-frames"});
  if (a.has("help")) {
    std::printf(
        "usage: odam view MAP.json [--gt GT.json] [--seq SEQ] --out FILE\n"
        "Writes FILE, one HTML page that opens from disk with no server and no network: the map's objects in 3D,\n"
        "coloured by class, with the ground-truth boxes, the camera path and the evaluation table (docs/viewer.md).\n"
        "  --seq SEQ         the sequence the map was made from: its camera path, with a frustum per frame that shows\n"
        "                    the frame's overlay from MAP.json's folder (overlays/<frame>.jpg) or else its colour\n"
        "                    image, referenced by relative paths. Its ground truth (gt/objects.json, or an\n"
        "                    ARKitScenes capture's annotation) is shown unless --gt.\n"
        "  --gt GT.json      ground-truth boxes (docs/files.md): wireframes, and the evaluation table\n"
        "%s",
        kSequenceOptionsHelp);
    return kExitOk;
  }
  if (a.positional.size() != 1) throw std::invalid_argument("expected one map file (odam view MAP.json --out FILE)");
  if (!a.has("out")) throw std::invalid_argument("--out FILE is required");
  const std::filesystem::path map_path = a.positional[0], out = a.get("out");
  if (std::filesystem::is_directory(out))
    throw std::invalid_argument("--out " + out.string() + " is a folder, expected a file name");

  const backend::MapFile map = backend::read_map(map_path);
  std::optional<io::Sequence> sequence;
  if (a.has("seq")) sequence.emplace(a.get("seq"), sequence_options(a));
  std::vector<eval::GroundTruth> gt;
  if (a.has("gt"))
    gt = eval::read_ground_truth(a.get("gt"));
  else if (sequence)
    gt = eval::read_sequence_ground_truth(*sequence).value_or(std::vector<eval::GroundTruth>{});

  const auto named = map.meta.find("sequence");
  const std::string title = named != map.meta.end() && named->is_string() ? named->get<std::string>()
                                                                          : map_path.parent_path().filename().string();
  viewer::ViewerInput input;
  input.title = title;
  input.meta = map.meta;
  input.objects = map.objects;
  input.ground_truth = gt;
  if (out.has_parent_path()) io::create_folder(out.parent_path());
  viewer::write_map_page(out, std::move(input), sequence ? &*sequence : nullptr, map_path.parent_path() / "overlays");
  std::printf("%s: %zu objects, %zu ground-truth boxes, %zu frames -> %s\n", title.c_str(), map.objects.size(),
              gt.size(), sequence ? sequence->size() : size_t(0), out.c_str());
  return kExitOk;
}

}  // namespace odam::cli
