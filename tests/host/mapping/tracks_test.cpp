// Track store, camera azimuth, re-expression in the camera frame and the super-quadric
// projection of a track's estimate.
#include "host/mapping/tracks.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>

#include "tests/host/mapping/scene.h"

namespace odam::mapping {
namespace {

using test::camera;
using test::kPi;
using test::look_at;

Detection detection(std::array<double, 3> center, std::array<double, 3> size, double yaw) {
  Detection d;
  d.class_id = 3;
  d.score = 0.9;
  d.box = {100, 120, 300, 360};
  d.center = center;
  d.size = size;
  d.yaw = yaw;
  return d;
}

// A world yaw as a released detector reports it: yaw_co = yaw_wo - get_cam_azi(T_wc), the
// heading atan2(f_y, f_x) of the camera's forward axis f, the third column of R_wc.
double released_yaw_co(const Eigen::Matrix4d& t_wc, double yaw_wo) {
  return yaw_wo - std::atan2(t_wc(1, 2), t_wc(0, 2));
}

// A camera at `eye` looking along `heading` in the world xy plane, tilted up by `pitch` and
// rolled by `roll` about its forward axis.
Eigen::Matrix4d camera_pose(double heading, double pitch, double roll, const Eigen::Vector3d& eye) {
  const Eigen::Vector3d fwd(std::cos(heading) * std::cos(pitch), std::sin(heading) * std::cos(pitch), std::sin(pitch));
  return ref::rolled(look_at(eye, eye + fwd), roll);
}

double wrap(double a) { return std::remainder(a, 2 * kPi); }

TEST(Reexpress, RoundTripWorldCameraWorld) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-3, 3);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::Vector3d eye(u(rng), u(rng), 1 + std::abs(u(rng)) / 3);
    const Eigen::Matrix4d t_wc = look_at(eye, Eigen::Vector3d(u(rng), u(rng), 0.5));
    const std::array<double, 3> t_wo{u(rng), u(rng), u(rng)};
    const std::array<double, 3> back = camera_to_world(t_wc, world_to_camera(t_wc, t_wo));
    for (int a = 0; a < 3; ++a) EXPECT_NEAR(back[a], t_wo[a], 1e-12);

    // A detection into the world and the track re-expressed in the same camera: the same values.
    const Detection det = detection({u(rng) / 3, u(rng) / 3, 2 + u(rng) / 2}, {0.5, 0.6, 0.7}, 1.1);
    MapTrack track{0, {to_world(det, t_wc, 5)}};
    const associator::Track rows = reexpress(track, t_wc, camera());
    ASSERT_EQ(rows.size(), 1u);
    const associator::Observation& r = rows[0];
    EXPECT_EQ(r[0], 5.0f);
    EXPECT_EQ(r[1], 3.0f);
    for (int a = 0; a < 3; ++a) {
      EXPECT_NEAR(r[size_t(6 + a)], det.size[a], 1e-6);
      EXPECT_NEAR(r[size_t(9 + a)], det.center[a], 1e-5);
    }
    EXPECT_NEAR(r[12], std::sin(det.yaw), 1e-6);
    EXPECT_NEAR(r[13], std::cos(det.yaw), 1e-6);
    EXPECT_NEAR(r[14], 0.9, 1e-6);
    for (size_t c = 15; c < associator::kObsDim; ++c) EXPECT_EQ(r[c], associator::kPad);
    // The same track in another camera: world values unchanged, camera values follow the pose.
    const Eigen::Matrix4d other = look_at(Eigen::Vector3d(u(rng), u(rng), 1.5), Eigen::Vector3d(0, 0, 0));
    const associator::Observation r2 = reexpress(track, other, camera())[0];
    const std::array<double, 3> t_co2 = world_to_camera(other, track.observations[0].t_wo);
    for (int a = 0; a < 3; ++a) EXPECT_NEAR(r2[size_t(9 + a)], t_co2[a], 1e-5);
    const double yaw2 = released_yaw_co(other, track.observations[0].yaw_wo);
    EXPECT_NEAR(r2[12], std::sin(yaw2), 1e-6);
    EXPECT_NEAR(r2[13], std::cos(yaw2), 1e-6);
  }
}

TEST(Reexpress, AzimuthIsTheHeadingOfTheForwardAxis) {
  // Looking along +y: the released azimuth is 90 degrees. Turned by 90 degrees about z, looking
  // along -x: 180 degrees. Tilting or rolling the camera does not change where it looks.
  const Eigen::Matrix4d a = look_at({0, 0, 1}, {0, 5, 1});
  Eigen::Matrix4d b = Eigen::Matrix4d::Identity();
  b.block<3, 3>(0, 0) = Eigen::AngleAxisd(kPi / 2, Eigen::Vector3d::UnitZ()) * a.block<3, 3>(0, 0);
  b.block<3, 1>(0, 3) = a.block<3, 1>(0, 3);
  EXPECT_NEAR(camera_azimuth(a), kPi / 2, 1e-12);
  EXPECT_NEAR(std::abs(camera_azimuth(b)), kPi, 1e-12);
  EXPECT_NEAR(camera_azimuth(look_at({0, 0, 1}, {-5, 0, 0})), kPi, 1e-12);
  EXPECT_NEAR(camera_azimuth(camera_pose(0.7, -0.5, 0.3, {1, 2, 1.5})), 0.7, 1e-12);
  // Looking straight down there is no heading: atan2(0, 0) = 0, as released.
  Eigen::Matrix4d down = Eigen::Matrix4d::Identity();
  down.block<3, 3>(0, 0) << 1, 0, 0, 0, -1, 0, 0, 0, -1;
  EXPECT_EQ(camera_azimuth(down), 0.0);
}

// A released-convention detection (camera-frame centre and yaw of an elongated box) goes to the
// world as released: t_wo = R_wc t_co + t_wc, yaw_wo = yaw_co + atan2(f_y, f_x); and an object
// seen from many poses comes back to one world box, its length and width not swapped.
TEST(ReleasedConvention, DetectionToWorldUnderHeadingsPitchesAndRoll) {
  const std::array<double, 3> t_wo{1.5, -0.4, 0.45}, dims{0.9, 2.1, 0.8};
  const double yaw_wo = 0.35;
  int checked = 0;
  for (double heading : {0.0, 1.1, 2.6, -2.0, -0.6})
    for (double pitch : {0.0, -0.45, 0.2})
      for (double roll : {0.0, 0.25, -0.5}) {
        const Eigen::Vector3d centre(t_wo[0], t_wo[1], t_wo[2]);
        const Eigen::Vector3d eye =
            centre - 3.0 * Eigen::Vector3d(std::cos(heading), std::sin(heading), 0) + Eigen::Vector3d(0, 0, 0.8);
        const Eigen::Matrix4d t_wc = camera_pose(heading, pitch, roll, eye);
        const Eigen::Matrix3d r_wc = t_wc.block<3, 3>(0, 0);
        const Eigen::Vector3d t_co = r_wc.transpose() * (centre - eye);
        const double forward_heading = std::atan2(r_wc(1, 2), r_wc(0, 2));
        Detection det = detection({t_co.x(), t_co.y(), t_co.z()}, dims, yaw_wo - forward_heading);
        const WorldObservation o = to_world(det, t_wc, 0);
        const Eigen::Vector3d want_t = r_wc * t_co + eye;
        for (int a = 0; a < 3; ++a) EXPECT_NEAR(o.t_wo[a], want_t[a], 1e-12);
        EXPECT_NEAR(wrap(o.yaw_wo - (det.yaw + forward_heading)), 0, 1e-12);
        EXPECT_NEAR(wrap(o.yaw_wo - yaw_wo), 0, 1e-12);
        EXPECT_EQ(o.dims, dims);
        // And back: the row the released _preprocess_tracks builds holds yaw_wo - azimuth.
        EXPECT_NEAR(wrap(released_yaw_co(t_wc, o.yaw_wo) - det.yaw), 0, 1e-12);
        ++checked;
      }
  EXPECT_EQ(checked, 45);
}

// The released _prepare_tracks estimate, by hand: means of the rows as they are, the yaws
// averaged as numbers (np.mean), the dims clipped at 0.05 m after averaging.
TEST(ReleasedConvention, TrackEstimateIsThePlainMean) {
  MapTrack track{0, {}};
  const double yaws[] = {0.1, 3.0, -0.2};
  const std::array<double, 3> dims[] = {{1.0, 0.02, 0.5}, {1.3, 0.04, 0.6}, {0.7, 0.06, 0.7}};
  for (int i = 0; i < 3; ++i) {
    WorldObservation o;
    o.t_wo = {double(i), 2.0 * i, 1.0};
    o.dims = dims[i];
    o.yaw_wo = yaws[i];
    track.observations.push_back(o);
  }
  const TrackEstimate e = released_estimate(track);
  EXPECT_NEAR(e.t_wo[0], 1.0, 1e-12);
  EXPECT_NEAR(e.t_wo[1], 2.0, 1e-12);
  EXPECT_NEAR(e.t_wo[2], 1.0, 1e-12);
  EXPECT_NEAR(e.dims[0], 1.0, 1e-12);
  EXPECT_NEAR(e.dims[1], 0.05, 1e-12);  // mean 0.04, clipped
  EXPECT_NEAR(e.dims[2], 0.6, 1e-12);
  EXPECT_NEAR(e.yaw_wo, 2.9 / 3, 1e-12);
  EXPECT_EQ(e.epsilon, (std::array<double, 2>{0.9, 0.9}));
}

TEST(Reexpress, HeadOnBoxProjection) {
  // A 1.0 x 0.6 x 0.8 box 3 m in front of the camera, centred on the optical axis, faces
  // parallel to the image. With epsilon 0.9 < 1 the super-quadric lies inside the box and
  // contains the ellipsoid of the same semi-axes: its projection lies between the box's (the
  // front face at 2.7 m) and the ellipsoid's (tangent rays: f a / sqrt(d^2 - c^2) for semi-axis
  // a across and c along the view at distance d), symmetric about the principal point.
  const Eigen::Matrix4d t_wc = look_at({0, -3, 1}, {0, 0, 1});
  const TrackEstimate e{{0, 0, 1}, {1.0, 0.6, 0.8}, 0};
  const std::array<double, 4> box = project_estimate(e, t_wc, camera());
  const double outer_x = 500 * 0.5 / 2.7, outer_y = 500 * 0.4 / 2.7;
  const double inner_x = 500 * 0.5 / std::sqrt(9 - 0.09), inner_y = 500 * 0.4 / std::sqrt(9 - 0.09);
  EXPECT_NEAR(box[0] + box[2], 640, 1e-6);
  EXPECT_NEAR(box[1] + box[3], 480, 1e-6);
  EXPECT_LE(box[2] - 320, outer_x + 1e-9);
  EXPECT_GE(box[2] - 320, inner_x - 1e-9);
  EXPECT_LE(box[3] - 240, outer_y + 1e-9);
  EXPECT_GE(box[3] - 240, inner_y - 1e-9);
  // Tight: epsilon 0.9 is close to the ellipsoid, within 1% of its bound.
  EXPECT_LT(box[2] - 320, 1.01 * inner_x);
  EXPECT_LT(box[3] - 240, 1.01 * inner_y);

  // In the re-expressed rows: normalised by W, H.
  const MapTrack track{0, {{1, 0.8, {0, 0, 1, 1}, e.dims, e.t_wo, e.yaw_wo, 0}}};
  const associator::Observation r = reexpress(track, t_wc, camera())[0];
  EXPECT_NEAR(r[2], box[0] / 640, 1e-6);
  EXPECT_NEAR(r[3], box[1] / 480, 1e-6);
  EXPECT_NEAR(r[4], box[2] / 640, 1e-6);
  EXPECT_NEAR(r[5], box[3] / 480, 1e-6);
}

TEST(Reexpress, BoxBehindOrCloseToTheCamera) {
  const Eigen::Matrix4d t_wc = look_at({0, -3, 1}, {0, 0, 1});
  // Behind: nothing to project.
  const TrackEstimate behind{{0, -5, 1}, {1, 1, 1}, 0};
  for (double v : project_estimate(behind, t_wc, camera())) EXPECT_EQ(v, -1);
  // Straddling the camera: huge projections, clipped to [-1, 2] once normalised.
  const MapTrack track{0, {{1, 0.8, {0, 0, 1, 1}, {2, 2, 2}, {0.3, -2.8, 1}, 0, 0}}};
  const associator::Observation r = reexpress(track, t_wc, camera())[0];
  EXPECT_EQ(r[2], -1.0f);
  EXPECT_EQ(r[4], 2.0f);
  EXPECT_EQ(r[3], -1.0f);
  EXPECT_EQ(r[5], 2.0f);
}

TEST(Reexpress, DetectionObservationAndWindow) {
  const Detection det = detection({0.1, 0.2, 2}, {0.5, 0.6, 0.7}, 0.4);
  const associator::Observation o = detection_observation(det, 9, camera());
  EXPECT_EQ(o[0], 9.0f);
  EXPECT_NEAR(o[2], 100.0 / 640, 1e-7);
  EXPECT_NEAR(o[3], 120.0 / 480, 1e-7);
  EXPECT_NEAR(o[4], 300.0 / 640, 1e-7);
  EXPECT_NEAR(o[5], 360.0 / 480, 1e-7);
  EXPECT_NEAR(o[11], 2.0, 1e-7);
  EXPECT_NEAR(o[12], std::sin(0.4), 1e-7);
  EXPECT_EQ(o[15], associator::kPad);

  // A long history: only the last kWindow observations, oldest first.
  const Eigen::Matrix4d t_wc = look_at({0, -3, 1}, {0, 0, 1});
  MapTrack track;
  for (uint32_t f = 0; f < 130; ++f) track.observations.push_back(to_world(det, t_wc, f));
  const associator::Track rows = reexpress(track, t_wc, camera());
  ASSERT_EQ(rows.size(), associator::kWindow);
  EXPECT_EQ(rows.front()[0], 30.0f);
  EXPECT_EQ(rows.back()[0], 129.0f);
}

TEST(TrackStore, EstimateAndClass) {
  TrackStore store;
  WorldObservation o{1, 0.9, {}, {1, 2, 3}, {1, 0, 0}, 0.05, 0};
  EXPECT_EQ(store.start(o), 0u);
  o.class_id = 2;
  o.dims = {3, 2, 1};
  o.t_wo = {3, 2, 0};
  o.yaw_wo = kPi - 0.05;  // the same box as yaw -0.05
  store.attach(0, o);
  store.attach(0, o);
  EXPECT_EQ(store.start(o), 1u);
  ASSERT_EQ(store.size(), 2u);
  const MapTrack& t = store.tracks()[0];
  EXPECT_EQ(t.observations.size(), 3u);
  EXPECT_EQ(track_class(t), 2u);
  const TrackEstimate e = estimate(t);
  EXPECT_NEAR(e.t_wo[0], 7.0 / 3, 1e-12);
  EXPECT_NEAR(e.t_wo[1], 4.0 / 3, 1e-12);
  EXPECT_NEAR(e.dims[0], 7.0 / 3, 1e-12);
  // Circular mean with period pi: between 0.05 and -0.05, weighted 1:2.
  EXPECT_NEAR(e.yaw_wo, std::atan2(std::sin(0.1) - 2 * std::sin(0.1), 3 * std::cos(0.1)) / 2, 1e-12);
  EXPECT_LT(std::abs(e.yaw_wo), 0.05);
}

TEST(TrackStore, EstimateTakesBothFormsOfABoxAsOne) {
  // A 2 x 1 footprint at yaw 0.1, seen twice as the same box turned a quarter turn with its sides
  // swapped (1 x 2 at 0.1 + pi/2) and once at 0.1 - pi/2: one box, 2 x 1 at 0.1.
  TrackStore store;
  WorldObservation o{1, 0.9, {}, {2, 1, 0.5}, {0, 0, 0}, 0.1, 0};
  store.start(o);
  o.dims = {1, 2, 0.5};
  for (const double yaw : {0.1 + kPi / 2, 0.1 - kPi / 2}) {
    o.yaw_wo = yaw;
    store.attach(0, o);
  }
  const TrackEstimate e = estimate(store.tracks()[0]);
  // Either form of the answer is right; bring it to the first.
  const bool turned = std::abs(std::remainder(e.yaw_wo - 0.1, kPi)) > kPi / 4;
  EXPECT_NEAR(std::remainder(e.yaw_wo - 0.1 - (turned ? kPi / 2 : 0), kPi), 0.0, 1e-12);
  EXPECT_NEAR(e.dims[turned ? 1 : 0], 2.0, 1e-12);
  EXPECT_NEAR(e.dims[turned ? 0 : 1], 1.0, 1e-12);
  EXPECT_NEAR(e.dims[2], 0.5, 1e-12);
}

}  // namespace
}  // namespace odam::mapping
