// odam fit: the back-end alone on given observations (docs/backend.md): one super-quadric per
// object of OBS.json, fitted to its boxes, printed as map.json.
#include <algorithm>
#include <cstdio>
#include <stdexcept>

#include "host/backend/map_file.h"
#include "host/backend/observations_file.h"
#include "host/backend/ply_file.h"
#include "host/backend/scale_prior.h"
#include "host/io/assets.h"
#include "host/io/file.h"
#include "host/pipeline/progress.h"
#include "tools/odam/cli.h"
#include "tools/odam/fit_args.h"

namespace odam::cli {

int cmd_fit(const std::vector<std::string>& argv) {
  const Args a = parse(argv, {"help", "full-rotation", "ascii-ply"},
                       {"input", "representation", "prior", "loss", "iterations", "points", "prior-file", "ply",
                        "box-sigma", "anchor", "anchor-size-rel", "short-weight"});
  if (a.has("help") || !a.has("input") || !a.positional.empty()) {
    if (!a.has("help"))
      std::fprintf(stderr, "odam fit: %s (usage on stdout)\n",
                   a.positional.empty() ? "--input OBS.json is required"
                                        : ("unexpected argument '" + a.positional[0] + "'").c_str());
    std::printf(
        "usage: odam fit --input OBS.json [--representation superquadric|cuboid|rounded-cuboid|ellipsoid] [--prior "
        "paper|released|none]\n"
        "                [--loss robust|gaussian|l1] [--box-sigma PX] [--short-weight W] [--anchor none|detections\n"
        "                [--anchor-size-rel R]]\n"
        "                [--iterations N] [--points N] [--full-rotation] [--prior-file scale_prior.json]\n"
        "                [--ply objects.ply [--ascii-ply]]\n"
        "Fits one super-quadric per object of OBS.json ({\"K\", \"width\", \"height\", \"objects\": [{\"class\",\n"
        "\"init\": {\"center\", \"yaw\", \"size\"}, \"observations\": [{\"T_wc\", \"box\"}]}]}) to its boxes and "
        "prints\n"
        "map.json. Objects with fewer than 10 usable views keep their init. See docs/backend.md.\n");
    return a.has("help") ? kExitOk : kExitBadInput;
  }
  backend::FitOptions o = fit_options(a);
  o.iterations = a.get_int_in("iterations", o.iterations, 1, 10000);
  o.points = a.get_int_in("points", o.points, 4, 100000);
  o.full_rotation = a.has("full-rotation");
  if (a.has("ply")) io::check_output_file(a.get("ply"));

  const backend::FitInput in = backend::read_fit_input(a.get("input"));
  const backend::ScalePrior prior =
      o.prior == backend::PriorKind::None
          ? backend::ScalePrior{}
          : backend::read_scale_prior(a.get("prior-file", io::asset_path("scale_prior.json").string()));
  std::vector<backend::MappedObject> map;
  pipeline::Progress progress("odam fit", in.objects.size(), "objects");  // a large input fits for minutes
  for (const backend::ObjectObservations& obj : in.objects) {
    backend::MappedObject m;
    m.id = uint32_t(map.size());
    m.class_id = obj.class_id;
    m.fit = backend::fit_object(obj.class_id, obj.average, obj.views, in.camera, &prior, o);
    for (const backend::View& v : obj.views) m.frames.push_back(v.frame);
    std::sort(m.frames.begin(), m.frames.end());
    map.push_back(std::move(m));
    progress.step();
  }
  progress.finish();
  const nlohmann::ordered_json meta = {{"representation", backend::name(o.representation)},
                                       {"prior", backend::name(o.prior)},
                                       {"loss", backend::name(o.loss)},
                                       {"anchor", backend::name(o.anchor)}};
  if (a.has("ply"))
    backend::write_ply(a.get("ply"), map, a.has("ascii-ply") ? io::PlyEncoding::Ascii : io::PlyEncoding::Binary);
  std::printf("%s\n", backend::map_json(map, meta).dump(2).c_str());
  return kExitOk;
}

}  // namespace odam::cli
