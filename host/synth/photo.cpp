#include "host/synth/photo.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "host/synth/random.h"

namespace odam::synth {
namespace {

// Pixel (x, y) of `f` (colour channel c), bilinear between the four pixel centres around a
// point; points off the image are black, as outside a lens's image circle.
float bilinear(const Frame& f, const Pinhole& cam, const Eigen::Vector2d& p, int c) {
  const double x0 = std::floor(p.x()), y0 = std::floor(p.y());
  const double ax = p.x() - x0, ay = p.y() - y0;
  double sum = 0;
  for (int dy = 0; dy < 2; ++dy)
    for (int dx = 0; dx < 2; ++dx) {
      const int x = int(x0) + dx, y = int(y0) + dy;
      if (x < 0 || y < 0 || x >= cam.width || y >= cam.height) continue;
      const double w = (dx ? ax : 1 - ax) * (dy ? ay : 1 - ay);
      sum += w * f.rgb[(size_t(y) * size_t(cam.width) + size_t(x)) * 3 + size_t(c)];
    }
  return float(sum);
}

Frame distort(const Frame& sharp, const Pinhole& cam, const PhotoEffects& e) {
  Frame out;
  out.rgb.assign(sharp.rgb.size(), 0);
  out.instance.assign(sharp.instance.size(), 0);
  for (int y = 0; y < cam.height; ++y)
    for (int x = 0; x < cam.width; ++x) {
      const Eigen::Vector2d p = undistorted_pixel(x, y, cam, e);
      const size_t at = size_t(y) * size_t(cam.width) + size_t(x);
      for (int c = 0; c < 3; ++c) out.rgb[at * 3 + size_t(c)] = uint8_t(std::lround(bilinear(sharp, cam, p, c)));
      const long nx = std::lround(p.x()), ny = std::lround(p.y());
      if (nx >= 0 && ny >= 0 && nx < cam.width && ny < cam.height)
        out.instance[at] = sharp.instance[size_t(ny) * size_t(cam.width) + size_t(nx)];
    }
  return out;
}

}  // namespace

PhotoEffects random_photo_effects(uint64_t seed, Sensor& s) {
  Rng rng(seed);
  PhotoEffects e;
  e.blur = float(rng.uniform(0.03, 0.15));
  e.k1 = float(rng.uniform(-0.06, 0.06));
  e.k2 = float(rng.uniform(-0.02, 0.02));
  e.jpeg_quality = rng.integer(40, 90);
  s.exposure = float(rng.uniform(0.6, 1.5));
  s.white_balance = Eigen::Vector3f(float(rng.uniform(0.8, 1.2)), 1.f, float(rng.uniform(0.8, 1.2)));
  s.vignetting = float(rng.uniform(0.0, 0.6));
  s.noise = float(rng.uniform(2.0, 8.0));
  return e;
}

Eigen::Vector2d undistorted_pixel(double x, double y, const Pinhole& c, const PhotoEffects& e) {
  const double xn = (x - c.cx) / c.fx, yn = (y - c.cy) / c.fy, r2 = xn * xn + yn * yn;
  const double f = 1 + e.k1 * r2 + e.k2 * r2 * r2;
  return {c.cx + c.fx * xn * f, c.cy + c.fy * yn * f};
}

Eigen::Matrix4d interpolate_pose(const Eigen::Matrix4d& a, const Eigen::Matrix4d& b, double t) {
  const Eigen::Quaterniond qa(Eigen::Matrix3d(a.block<3, 3>(0, 0))), qb(Eigen::Matrix3d(b.block<3, 3>(0, 0)));
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<3, 3>(0, 0) = qa.slerp(t, qb).toRotationMatrix();
  m.block<3, 1>(0, 3) = (1 - t) * a.block<3, 1>(0, 3) + t * b.block<3, 1>(0, 3);
  return m;
}

Frame render_photo(const Scene& scene, const Eigen::Matrix4d& t_wc, const Eigen::Matrix4d& previous,
                   const Pinhole& camera, int supersample, int frame, const PhotoEffects& e) {
  Frame f = render_frame(scene, t_wc, camera, supersample, frame);
  const int samples = std::max(e.blur_samples, 1);
  if (e.blur > 0 && samples > 1 && previous != t_wc) {
    // The shutter's poses from (1 - blur) of the way to this frame's, averaged.
    std::vector<uint32_t> sum(f.rgb.begin(), f.rgb.end());
    for (int k = 1; k < samples; ++k) {
      const double t = 1 - e.blur * double(k) / double(samples - 1);
      const Frame s = render_frame(scene, interpolate_pose(previous, t_wc, t), camera, supersample, frame);
      for (size_t i = 0; i < sum.size(); ++i) sum[i] += s.rgb[i];
    }
    for (size_t i = 0; i < sum.size(); ++i) f.rgb[i] = uint8_t((sum[i] + uint32_t(samples / 2)) / uint32_t(samples));
  }
  if (e.k1 != 0 || e.k2 != 0) f = distort(f, camera, e);
  return f;
}

}  // namespace odam::synth
