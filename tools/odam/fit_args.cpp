#include "tools/odam/fit_args.h"

#include <cmath>
#include <string>

namespace odam::cli {

backend::FitOptions fit_options(const Args& a, backend::FitOptions o) {
  if (a.has("representation")) o.representation = backend::parse_representation(a.get("representation"));
  if (a.has("prior")) o.prior = backend::parse_prior(a.get("prior"));
  if (a.has("loss")) o.loss = backend::parse_loss(a.get("loss"));
  if (a.has("box-sigma")) o.sigma2 = std::pow(a.get_real("box-sigma", 0, 0.1, 1000, "a sigma in [0.1, 1000] px"), 2);
  o.short_weight = a.get_real("short-weight", o.short_weight, 0, 1, "a weight in [0, 1]");
  if (a.has("anchor")) o.anchor = backend::parse_anchor(a.get("anchor"));
  o.anchor_size_rel = a.get_real("anchor-size-rel", o.anchor_size_rel, 1e-3, 10, "a relative sigma in [0.001, 10]");
  return o;
}

}  // namespace odam::cli
