#include "tools/odam/gt_noise_args.h"

#include <stdexcept>

#include "host/io/number_text.h"

namespace odam::cli {

eval::AnnotationNoise gt_noise(const Args& a) {
  eval::AnnotationNoise n;
  if (a.has("gt-seed") && !a.has("gt-noise")) throw std::invalid_argument("--gt-seed goes with --gt-noise");
  if (!a.has("gt-noise")) return n;
  const std::vector<std::string> items = comma_list(a.get("gt-noise"));
  const double limits[] = {10, 180, 1};
  double v[3] = {0, 0, 0};
  bool ok = items.size() == 3;
  for (size_t i = 0; ok && i < 3; ++i) {
    const auto x = io::parse_number(items[i]);
    ok = x && *x >= 0 && *x <= limits[i];
    if (ok) v[i] = *x;
  }
  if (!ok)
    throw std::invalid_argument(
        "--gt-noise expects C,Y,S: sigmas of the centre (0..10 m), the yaw (0..180 deg) and "
        "the size (0..1), got '" +
        a.get("gt-noise") + "'");
  n.center_m = v[0], n.yaw_deg = v[1], n.size_rel = v[2];
  n.seed = uint64_t(a.get_int_in("gt-seed", 0, 0, 1 << 30));
  return n;
}

}  // namespace odam::cli
