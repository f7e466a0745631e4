#pragma once
// The choices of a back-end fit: representation, scale prior, loss on the box sides, and the
// constants of the objective (docs/released-code.md, "Back-end"; docs/backend.md).
#include <optional>
#include <string>
#include <string_view>

namespace odam::backend {

enum class Representation {
  SuperQuadric,   // e1, e2 free in [0.2, 1.6]
  Cuboid,         // an exact box: its corners (host/backend/cuboid_cost.h); drawn as e1 = e2 = 0.2
  RoundedCuboid,  // the super-quadric held at e1 = e2 = 0.2, whose corners are rounded
  Ellipsoid,      // e1 = e2 = 1
};

enum class PriorKind {
  Paper,     // -log N(dims | detector average, Sigma0): 0.5 (2a - mu0)^T Sigma0^-1 (2a - mu0)
  Released,  // 20 (s0 - s)^T Sigma0^-1 (s0 - s), s = sqrt(a), s0 = sqrt(mu0 / 2)
  None,
};

enum class LossKind {
  Gaussian,  // the paper's MAP term: r^2 / (2 sigma^2) per side
  L1,        // the released term: |r| per side, averaged over the views (smoothed within 0.5 px)
  Robust,    // Cauchy: (c^2 / 2) log(1 + (r / (c sigma))^2), quadratic like Gaussian for small r
};

// How far the fit may move from the detections' 3D average (docs/backend.md, "The anchor").
enum class Anchor {
  None,        // the paper's fit: the boxes and the scale prior alone decide
  Detections,  // yaw held at the average's; log size ~ N(log average, anchor_size_rel^2) per axis
};

struct FitOptions {
  Representation representation = Representation::SuperQuadric;
  PriorKind prior = PriorKind::Paper;
  LossKind loss = LossKind::Robust;  // chosen by measurement (docs/backend.md)
  Anchor anchor = Anchor::None;      // odam run/ablate default to Detections (docs/backend.md)
  double anchor_size_rel = 0.05;     // the anchor's sigma on each log size
  int iterations = 50;               // Levenberg-Marquardt iterations at most
  int points = 1000;                 // surface samples
  int min_views = 10;                // fewer usable views: keep the detector average, not optimised
  bool full_rotation = false;        // rotate about all three axes instead of yaw about world z
  double sigma2 = 20;                // px^2, the assumed box-side noise (Gaussian and robust)
  double cauchy_scale = 3;           // the robust loss's scale, in sigmas (measured: docs/backend.md)
  double short_weight = 1;           // a side inside the projection costs this times one outside (side_loss.h)
  double border = 20;                // px: a detected side this close to the image border is truncated
  double min_depth = 0.5;            // m: surface points closer to the camera are not projected
  // World height of the floor the object stands on: its lowest point is pulled there with
  // sigma floor_sigma (docs/backend.md, "The floor"). Ignored with full_rotation.
  std::optional<double> floor;
  double floor_sigma = 0.02;  // m
};

// Names as the CLI spells them; parse_* throw std::invalid_argument listing the choices.
std::string_view name(Representation r);
std::string_view name(PriorKind p);
std::string_view name(LossKind l);
std::string_view name(Anchor a);
Representation parse_representation(std::string_view s);
PriorKind parse_prior(std::string_view s);
LossKind parse_loss(std::string_view s);
Anchor parse_anchor(std::string_view s);

}  // namespace odam::backend
