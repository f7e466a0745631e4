#include "host/synth/trajectory.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include <Eigen/Geometry>

#include "host/synth/random.h"

namespace odam::synth {
namespace {

constexpr double kPi = std::numbers::pi;
// Waypoints keep this far from obstacles (and so does every straight path between two); the
// spline through them stays within kFrameMargin or the trajectory is drawn again.
constexpr float kWaypointMargin = 0.5f, kFrameMargin = 0.3f, kRoomyMargin = 0.8f;

// One knot of the path: position and viewing angles.
struct Knot {
  Eigen::Vector3d p;
  double yaw = 0, pitch = 0;
};

bool segment_free(const ScanArea& a, const Eigen::Vector2f& from, const Eigen::Vector2f& to, float margin) {
  const int steps = std::max(1, int((to - from).norm() / 0.05f));
  for (int i = 0; i <= steps; ++i)
    if (!a.free(from + (to - from) * (float(i) / float(steps)), margin)) return false;
  return true;
}

// Uniform Catmull-Rom between b and c (a and d are their neighbours), t in [0, 1].
template <typename T>
T catmull_rom(const T& a, const T& b, const T& c, const T& d, double t) {
  const double t2 = t * t, t3 = t2 * t;
  return 0.5 * ((2.0 * b) + (c - a) * t + (2.0 * a - 5.0 * b + 4.0 * c - d) * t2 + (3.0 * b - a - 3.0 * c + d) * t3);
}

// Slow hand shake: a sum of three sines of random phase, amplitude about `amp`.
struct Shake {
  std::array<double, 3> freq{}, phase{};
  double amp = 0;
  Shake(Rng& rng, double amplitude) : amp(amplitude) {
    for (int i = 0; i < 3; ++i) {
      freq[size_t(i)] = rng.uniform(0.02, 0.12) * (i + 1);  // cycles per frame
      phase[size_t(i)] = rng.uniform(0, 2 * kPi);
    }
  }
  double at(int frame) const {
    double s = 0;
    for (int i = 0; i < 3; ++i) s += std::sin(2 * kPi * freq[size_t(i)] * frame + phase[size_t(i)]) / (i + 1);
    return amp * s / 1.8;
  }
};

Eigen::Vector2f random_free_point(const ScanArea& a, Rng& rng, float margin) {
  for (int i = 0; i < 2000; ++i) {
    const Eigen::Vector2f p(float(rng.uniform(a.lo.x(), a.hi.x())), float(rng.uniform(a.lo.y(), a.hi.y())));
    if (a.free(p, margin)) return p;
  }
  throw std::invalid_argument("synth: no free space for the camera in the scene");
}

// The waypoints: a loop around the centre, each reachable in a straight line from the last.
std::vector<Knot> waypoints(const ScanArea& a, int count, Rng& rng) {
  const Eigen::Vector2f centre = (a.lo + a.hi) / 2, half = (a.hi - a.lo) / 2;
  const double start = rng.uniform(0, 2 * kPi), turn = rng.chance(0.5) ? 1.0 : -1.0;
  std::vector<Knot> knots;
  Eigen::Vector2f prev = Eigen::Vector2f::Zero();
  size_t last_target = size_t(-1);
  for (int k = 0; k < count; ++k) {
    const double angle = start + turn * 2 * kPi * k / count;
    Eigen::Vector2f p = prev;
    bool found = false;
    for (int t = 0; t < 40 && !found; ++t) {
      const float f = float(rng.uniform(0.15, 0.85));
      const Eigen::Vector2f q =
          centre + Eigen::Vector2f(float(std::cos(angle)) * half.x() * f, float(std::sin(angle)) * half.y() * f) +
          Eigen::Vector2f(float(rng.normal(0, 0.15)), float(rng.normal(0, 0.15)));
      // Rather a step back from the furniture (more of the room in view), else just clear of it.
      if (!a.free(q, t < 25 ? kRoomyMargin : kWaypointMargin)) continue;
      if (k > 0 && !segment_free(a, prev, q, kWaypointMargin)) continue;
      p = q;
      found = true;
    }
    // In a cluttered room the loop may have no free spot in that direction: walk anywhere free and
    // reachable instead of standing still (a scan without baseline cannot be mapped).
    for (int t = 0; t < 200 && !found && k > 0; ++t) {
      const Eigen::Vector2f q(float(rng.uniform(a.lo.x(), a.hi.x())), float(rng.uniform(a.lo.y(), a.hi.y())));
      if ((q - prev).norm() < 0.6f || !a.free(q, kWaypointMargin) || !segment_free(a, prev, q, kWaypointMargin))
        continue;
      p = q;
      found = true;
    }
    if (k == 0 && !found) p = random_free_point(a, rng, kWaypointMargin);
    prev = p;
    Knot knot;
    knot.p = Eigen::Vector3d(p.x(), p.y(), a.floor_z + rng.uniform(1.2, 1.7));
    // Mostly an object not looked at just before (and not right under the camera), else a backdrop.
    Eigen::Vector3d target;
    const bool object = !a.targets.empty() && (a.backdrops.empty() || rng.chance(0.8));
    if (object) {
      size_t pick = size_t(rng.integer(0, int(a.targets.size()) - 1));
      // Scans look at things from a step or two away: prefer targets 1.2 m off or more.
      for (int t = 0; t < 12; ++t) {
        const double d = (a.targets[pick].head<2>().cast<double>() - knot.p.head<2>()).norm();
        if (pick != last_target && d > (t < 8 ? 1.2 : 0.7)) break;
        pick = size_t(rng.integer(0, int(a.targets.size()) - 1));
      }
      last_target = pick;
      target = a.targets[pick].cast<double>();
    } else if (!a.backdrops.empty()) {
      // Looking past the objects means looking across the room, not at the nearest wall.
      for (int t = 0; t < 8; ++t) {
        target = a.backdrops[size_t(rng.integer(0, int(a.backdrops.size()) - 1))].cast<double>();
        if ((target.head<2>() - knot.p.head<2>()).norm() > 2.0) break;
      }
    } else {
      target = knot.p + Eigen::Vector3d(std::cos(angle + kPi), std::sin(angle + kPi), -0.5);
    }
    const Eigen::Vector3d d = target - knot.p;
    knot.yaw = std::atan2(d.y(), d.x());
    knot.pitch = std::clamp(std::atan2(d.z(), d.head<2>().norm()), -1.0, 0.25);
    if (!knots.empty())  // unwrap, so the spline turns the short way
      knot.yaw = knots.back().yaw + std::remainder(knot.yaw - knots.back().yaw, 2 * kPi);
    knots.push_back(knot);
  }
  return knots;
}

// The poses along the knots: a Catmull-Rom spline (or straight segments) with hand shake.
std::vector<Eigen::Matrix4d> follow(const ScanArea& a, const std::vector<Knot>& knots, int frames, Rng& rng,
                                    bool straight, bool& collided) {
  const Shake sx(rng, 0.012), sy(rng, 0.012), sz(rng, 0.01), syaw(rng, 0.025), spitch(rng, 0.02), sroll(rng, 0.03);
  const int n = int(knots.size());
  std::vector<Eigen::Matrix4d> poses;
  collided = false;
  for (int i = 0; i < frames; ++i) {
    const double u = frames == 1 ? 0 : double(i) * (n - 1) / (frames - 1);
    const int s = std::min(int(u), n - 2);
    const double t = u - s;
    const Knot& k0 = knots[size_t(std::max(s - 1, 0))];
    const Knot& k1 = knots[size_t(s)];
    const Knot& k2 = knots[size_t(s + 1)];
    const Knot& k3 = knots[size_t(std::min(s + 2, n - 1))];
    Eigen::Vector3d p;
    double yaw, pitch;
    if (straight) {
      p = k1.p + (k2.p - k1.p) * t;
    } else {
      p = catmull_rom(k0.p, k1.p, k2.p, k3.p, t);
    }
    yaw = catmull_rom(k0.yaw, k1.yaw, k2.yaw, k3.yaw, t);
    pitch = std::clamp(catmull_rom(k0.pitch, k1.pitch, k2.pitch, k3.pitch, t), -1.1, 0.3);
    p += Eigen::Vector3d(sx.at(i), sy.at(i), sz.at(i));
    if (!a.free(p.head<2>().cast<float>(), kFrameMargin)) collided = true;
    poses.push_back(camera_pose(p, yaw + syaw.at(i), pitch + spitch.at(i), sroll.at(i)));
  }
  return poses;
}

}  // namespace

Eigen::Matrix4d camera_pose(const Eigen::Vector3d& eye, double yaw, double pitch, double roll) {
  const Eigen::Vector3d f(std::cos(pitch) * std::cos(yaw), std::cos(pitch) * std::sin(yaw), std::sin(pitch));
  const Eigen::Vector3d right0 = f.cross(Eigen::Vector3d::UnitZ()).normalized();
  const Eigen::Vector3d down0 = f.cross(right0);
  const Eigen::Vector3d right = std::cos(roll) * right0 + std::sin(roll) * down0;
  const Eigen::Vector3d down = f.cross(right);
  Eigen::Matrix4d t = Eigen::Matrix4d::Identity();
  t.block<3, 1>(0, 0) = right;
  t.block<3, 1>(0, 1) = down;
  t.block<3, 1>(0, 2) = f;
  t.block<3, 1>(0, 3) = eye;
  return t;
}

std::vector<Eigen::Matrix4d> scan_trajectory(const ScanArea& area, int frames, uint64_t seed) {
  const int count = std::clamp(frames / 25 + 1, 4, 40);
  bool collided = false;
  std::vector<Eigen::Matrix4d> poses;
  for (int attempt = 0; attempt < 8; ++attempt) {
    Rng rng(child_seed(seed, uint64_t(attempt)));
    const auto knots = waypoints(area, count, rng);
    // If the spline cuts a corner, the straight segments between the checked waypoints cannot.
    for (const bool straight : {false, true}) {
      Rng shake = rng;
      poses = follow(area, knots, frames, shake, straight, collided);
      if (!collided) return poses;
    }
  }
  return poses;
}

}  // namespace odam::synth
