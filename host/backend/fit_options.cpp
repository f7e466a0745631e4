#include "host/backend/fit_options.h"

#include <array>
#include <stdexcept>
#include <utility>

namespace odam::backend {
namespace {

template <typename E, size_t N>
E parse(std::string_view s, const std::array<std::pair<std::string_view, E>, N>& names, std::string_view what) {
  std::string choices;
  for (const auto& [n, e] : names) {
    if (n == s) return e;
    choices += (choices.empty() ? "" : "|") + std::string(n);
  }
  throw std::invalid_argument("--" + std::string(what) + " expects " + choices + ", got '" + std::string(s) + "'");
}

template <typename E, size_t N>
std::string_view lookup(E e, const std::array<std::pair<std::string_view, E>, N>& names) {
  for (const auto& [n, v] : names)
    if (v == e) return n;
  return "?";
}

constexpr std::array<std::pair<std::string_view, Representation>, 4> kRepresentations{
    {{"superquadric", Representation::SuperQuadric},
     {"cuboid", Representation::Cuboid},
     {"rounded-cuboid", Representation::RoundedCuboid},
     {"ellipsoid", Representation::Ellipsoid}}};
constexpr std::array<std::pair<std::string_view, PriorKind>, 3> kPriors{
    {{"paper", PriorKind::Paper}, {"released", PriorKind::Released}, {"none", PriorKind::None}}};
constexpr std::array<std::pair<std::string_view, LossKind>, 3> kLosses{
    {{"gaussian", LossKind::Gaussian}, {"l1", LossKind::L1}, {"robust", LossKind::Robust}}};
constexpr std::array<std::pair<std::string_view, Anchor>, 2> kAnchors{
    {{"none", Anchor::None}, {"detections", Anchor::Detections}}};

}  // namespace

std::string_view name(Representation r) { return lookup(r, kRepresentations); }
std::string_view name(PriorKind p) { return lookup(p, kPriors); }
std::string_view name(LossKind l) { return lookup(l, kLosses); }
std::string_view name(Anchor a) { return lookup(a, kAnchors); }
Representation parse_representation(std::string_view s) { return parse(s, kRepresentations, "representation"); }
PriorKind parse_prior(std::string_view s) { return parse(s, kPriors, "prior"); }
LossKind parse_loss(std::string_view s) { return parse(s, kLosses, "loss"); }
Anchor parse_anchor(std::string_view s) { return parse(s, kAnchors, "anchor"); }

}  // namespace odam::backend
