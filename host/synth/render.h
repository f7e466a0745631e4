#pragma once
// One frame of a scene: the colour image (optionally supersampled) and the instance-id image.
#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "host/synth/camera.h"
#include "host/synth/scene.h"

namespace odam::synth {

struct Frame {
  std::vector<uint8_t> rgb;        // width x height x 3, sRGB
  std::vector<uint16_t> instance;  // width x height, 0 = background
};

// `supersample` s renders the colour at s x s samples per pixel and averages them (anti-aliased
// edges); the instance image always samples the pixel centre, exactly once.
// `frame` (the frame id) varies the sensor's exposure drift and noise.
Frame render_frame(const Scene& scene, const Eigen::Matrix4d& t_wc, const Pinhole& camera, int supersample,
                   int frame = 0);

// The camera with s x s pixels in place of each pixel, sample centres spread evenly inside it.
Pinhole supersampled(const Pinhole& camera, int s);

}  // namespace odam::synth
