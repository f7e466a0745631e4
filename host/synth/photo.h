#pragma once
// The faults of a real camera that a render lacks (docs/synth.md, "Photographic effects"): motion
// blur along the trajectory, the lens distortion that calibration leaves, harsher exposure,
// white balance, vignetting and noise than the default sensor, and lower JPEG quality. Drawn
// once per sequence, from its seed, so one sequence is one camera.
#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "host/synth/camera.h"
#include "host/synth/render.h"
#include "host/synth/shading.h"

namespace odam::synth {

struct PhotoEffects {
  // The shutter stays open for this fraction of the motion from the previous frame's pose to
  // this one's; 0 is a sharp frame. Rendered as `blur_samples` poses over that stretch, averaged.
  float blur = 0;
  int blur_samples = 4;
  // Radial distortion left in the frames, in normalised image coordinates: the frame's pixel at
  // radius r shows what an ideal pinhole sees at r (1 + k1 r^2 + k2 r^4).
  float k1 = 0, k2 = 0;
  int jpeg_quality = 90;
};

// A camera of this kind: blur 0.03-0.15 (a shutter open for 1/60-1/30 s while a step of a
// 150-frame room scan is some 10-30 video frames at 30 Hz), k1 within +-0.06 and k2 within +-0.02, JPEG quality 40-90;
// and `sensor` made harsher (exposure 0.6-1.5, white balance 0.8-1.2, vignetting up to 0.6,
// noise 2-8 levels).
PhotoEffects random_photo_effects(uint64_t seed, Sensor& sensor);

// Frame `frame` at `t_wc` with the effects: `previous` (the pose of frame - 1, or t_wc for the
// first frame) sets the blur. The instance image is the sharp one at t_wc, distorted as the
// colour is, so each pixel keeps the instance it shows.
Frame render_photo(const Scene& scene, const Eigen::Matrix4d& t_wc, const Eigen::Matrix4d& previous,
                   const Pinhole& camera, int supersample, int frame, const PhotoEffects& effects);

// Where the frame's pixel (x, y) looks in the ideal pinhole image (pixel coordinates).
Eigen::Vector2d undistorted_pixel(double x, double y, const Pinhole& camera, const PhotoEffects& effects);

// The pose a fraction t of the way from `a` to `b`: positions interpolated linearly, rotations
// along the shortest arc.
Eigen::Matrix4d interpolate_pose(const Eigen::Matrix4d& a, const Eigen::Matrix4d& b, double t);

}  // namespace odam::synth
