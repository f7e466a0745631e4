#include "host/synth/render.h"

#include "host/synth/rasterizer.h"
#include "host/synth/shading.h"

namespace odam::synth {

Pinhole supersampled(const Pinhole& c, int s) {
  // Pixel u covers [u - 0.5, u + 0.5]; its sample k sits at u - 0.5 + (k + 0.5) / s, which the
  // fine camera sees as pixel s u + k.
  const double shift = (s - 1) / 2.0;
  return {c.fx * s, c.fy * s, c.cx * s + shift, c.cy * s + shift, c.width * s, c.height * s};
}

Frame render_frame(const Scene& scene, const Eigen::Matrix4d& t_wc, const Pinhole& camera, int supersample, int frame) {
  thread_local GBuffer g;
  Frame f;
  const Eigen::Vector3f eye = t_wc.block<3, 1>(0, 3).cast<float>();
  rasterize(scene.mesh, t_wc, camera, g);
  f.instance = instance_ids(g, scene.mesh);
  if (supersample > 1) rasterize(scene.mesh, t_wc, supersampled(camera, supersample), g);
  f.rgb = shade_srgb(g, supersample, scene.mesh, scene.lighting, scene.sensor, frame, eye);
  return f;
}

}  // namespace odam::synth
