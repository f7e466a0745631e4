// ARKitScenes 3DOD captures read as sequences, on captures the tests write: the pose convention
// against a camera placed by hand, the z-up world, frame-to-trajectory matching, frame
// selection, the layouts, one K from the .pincam files, and one-line errors naming the file.
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>
#include <numbers>

#include "host/eval/files.h"
#include "host/io/arkit_capture.h"
#include "host/io/sequence.h"
#include "tests/host/io/builders.h"
#include "tests/host/io/tiny_capture.h"
#include "tests/support/scratch_dir.h"

namespace odam::io {
namespace {

using test::error_of;
using test::TinyCapture;

constexpr const char* kVideo = "41254925";
constexpr const char* kIntrinsics = "256 192 200 210 128 96";

// A camera at (1, -2, 1.5) looking along world +y, level: its right is +x, its down -z. Its
// world-to-camera rotation is a turn of +90 degrees about x, (x, y, z) -> (x, -z, y), so the
// line holds the axis-angle (pi/2, 0, 0) and t = -R C = (-1, 1.5, 2).
constexpr const char* kLevelCameraLine = "100.000 1.5707963267948966 0 0 -1 1.5 2\n";

class ArkitCaptureReader : public test::ScratchDirTest {
 protected:
  TinyCapture capture() const { return TinyCapture(dir(), kVideo); }
  // Frames at these timestamps, each with a sample of identity rotation at the same time whose
  // camera sits at (k, 0, 0) for the k-th of them.
  TinyCapture with_frames(std::initializer_list<const char*> times) const {
    const TinyCapture c = capture();
    std::string traj;
    int k = 0;
    for (const char* t : times) {
      c.frame(t, 64, 48, "64 48 50 50 32 24");
      traj += std::string(t) + " 0 0 0 " + std::to_string(-k++) + " 0 0\n";
    }
    c.traj(traj);
    return c;
  }
};

TEST_F(ArkitCaptureReader, HandPlacedCameraProjectsTheAnnotatedBoxCentreWhereWorkedOut) {
  const TinyCapture c = capture();
  c.frame("100.000", 256, 192, kIntrinsics);
  c.traj(kLevelCameraLine);
  const Sequence seq(c.dir());
  EXPECT_EQ(seq.name(), kVideo);
  ASSERT_EQ(seq.size(), 1u);
  EXPECT_EQ(seq.width(), 256u);
  EXPECT_EQ(seq.height(), 192u);
  Eigen::Matrix3d k;
  k << 200, 0, 128, 0, 210, 96, 0, 0, 1;
  EXPECT_EQ(seq.k(), k);
  const Eigen::Matrix4d& t_wc = seq.frames()[0].t_wc;
  EXPECT_TRUE((t_wc.block<3, 1>(0, 3).isApprox(Eigen::Vector3d(1, -2, 1.5), 1e-12)));
  // The image's up (-y) is world +z, and the camera looks along +y: the world is z up.
  EXPECT_TRUE((-t_wc.block<3, 1>(0, 1)).isApprox(Eigen::Vector3d(0, 0, 1), 1e-12));
  EXPECT_TRUE((t_wc.block<3, 1>(0, 2).isApprox(Eigen::Vector3d(0, 1, 0), 1e-12)));
  // (1.3, 1, 1.2) lies (0.3, 3, -0.3) from the camera: (0.3, 0.3, 3) in its frame, so at
  // u = 200 * 0.1 + 128 = 148, v = 210 * 0.1 + 96 = 117.
  const Eigen::Vector4d p = t_wc.inverse() * Eigen::Vector4d(1.3, 1.0, 1.2, 1);
  const Eigen::Vector3d uv = seq.k() * p.head<3>() / p.z();
  EXPECT_NEAR(uv.x(), 148, 1e-9);
  EXPECT_NEAR(uv.y(), 117, 1e-9);
  EXPECT_TRUE(seq.axis_alignment().isIdentity());
  EXPECT_TRUE(seq.arkit_annotation().empty());
  EXPECT_FALSE(eval::read_sequence_ground_truth(seq));  // no ground truth at all
}

TEST_F(ArkitCaptureReader, GroundTruthIsTheAnnotationsBoxesOfOdamClassesUnlessGtObjectsExists) {
  const TinyCapture c = capture();
  c.frame("100.000", 256, 192, kIntrinsics);
  c.traj(kLevelCameraLine);
  // A chair turned by 30 degrees about up (rows: its axes in the world), and a bed.
  const double s = 0.5, co = std::sqrt(3.0) / 2;
  c.annotation({TinyCapture::box("chair", {1.3, 1.0, 1.2}, {0.6, 0.5, 0.9}, {co, s, 0, -s, co, 0, 0, 0, 1}),
                TinyCapture::box("bed", {0, 0, 0.3}, {2, 1.6, 0.6}, {1, 0, 0, 0, 1, 0, 0, 0, 1})});
  const Sequence seq(c.dir());
  EXPECT_EQ(seq.arkit_annotation(), c.annotation_path());
  const std::vector<eval::GroundTruth> gt = eval::read_sequence_ground_truth(seq).value();
  ASSERT_EQ(gt.size(), 1u);
  EXPECT_EQ(gt[0].class_id, 5);
  EXPECT_EQ(gt[0].box.center, (std::array<double, 3>{1.3, 1.0, 1.2}));
  EXPECT_EQ(gt[0].box.size, (std::array<double, 3>{0.6, 0.5, 0.9}));
  EXPECT_NEAR(gt[0].box.yaw, std::numbers::pi / 6, 1e-12);

  std::filesystem::create_directories(c.dir() / "gt");
  TinyCapture::text(c.dir() / "gt" / "objects.json",
                    R"({"objects": [{"class": "sofa", "center": [0, 0, 0.4], "size": [2, 1, 0.8], "yaw": 0}]})");
  const std::vector<eval::GroundTruth> own = eval::read_sequence_ground_truth(Sequence(c.dir())).value();
  ASSERT_EQ(own.size(), 1u);
  EXPECT_EQ(own[0].class_id, 4);
}

TEST_F(ArkitCaptureReader, FrameTakesTheTrajectorySampleLessThan5MsAway) {
  const TinyCapture c = capture();
  // Samples at 10.0, 10.1 and 10.2 s with the camera at x = 1, 2 and 3 (identity rotation, so
  // t = -C), written out of order.
  c.traj("10.200 0 0 0 -3 0 0\n10.000 0 0 0 -1 0 0\n\n10.100 0 0 0 -2 0 0\n");
  for (const char* t : {"10.004", "10.050", "10.095", "10.097", "10.200"}) c.frame(t, 64, 48, "64 48 50 50 32 24");
  // The released loader also finds a frame's .pincam 1 ms off its name.
  std::filesystem::rename(c.pincam_path("10.004"), c.pincam_path("10.003"));
  const Sequence seq(c.dir());
  EXPECT_EQ(seq.total_frames(), 5u);
  EXPECT_EQ(seq.skipped_unmatched(), 2u);  // 10.050 (50 ms from both) and 10.095 (5 ms)
  ASSERT_EQ(seq.size(), 3u);
  const uint32_t ids[] = {0, 3, 4};
  const double x[] = {1, 2, 3};
  for (size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(seq.frames()[k].id, ids[k]);
    EXPECT_NEAR(seq.frames()[k].t_wc(0, 3), x[k], 1e-12) << k;
  }
  EXPECT_EQ(seq.frames()[0].stem, std::string(kVideo) + "_10.004");
  EXPECT_EQ(seq.frames()[2].color, c.frame_path("10.200"));
  EXPECT_EQ(seq.load_rgb(1).width, 64u);
}

TEST_F(ArkitCaptureReader, SkipsUnmatchedFramesThenStrideThenMaxFrames) {
  const TinyCapture c = with_frames({"1.000", "1.100", "1.200", "1.300", "1.400", "1.500"});
  c.frame("1.150", 64, 48, "64 48 50 50 32 24");  // frame 2: no sample
  SequenceOptions o;
  o.stride = 2;
  const Sequence strided(c.dir(), o);
  EXPECT_EQ(strided.total_frames(), 7u);
  EXPECT_EQ(strided.skipped_unmatched(), 1u);
  ASSERT_EQ(strided.size(), 3u);  // of frames 0 1 3 4 5 6, every second
  EXPECT_EQ(strided.frames()[0].id, 0u);
  EXPECT_EQ(strided.frames()[1].id, 3u);
  EXPECT_EQ(strided.frames()[2].id, 5u);
  o.max_frames = 2;
  EXPECT_EQ(Sequence(c.dir(), o).size(), 2u);
}

TEST_F(ArkitCaptureReader, FramesFolderAndRawLayoutReadAsTheCapture) {
  const TinyCapture c = capture();
  c.frame("100.000", 256, 192, kIntrinsics);
  c.traj(kLevelCameraLine);
  c.annotation(nlohmann::json::array());
  const Sequence frames_folder(c.frames_dir());
  EXPECT_EQ(frames_folder.name(), kVideo);
  EXPECT_EQ(frames_folder.arkit_annotation(), c.annotation_path());
  EXPECT_EQ(frames_folder.gt_objects_path(), c.dir() / "gt" / "objects.json");
  EXPECT_EQ(frames_folder.size(), 1u);

  // The raw dataset keeps the assets and the annotation in one folder.
  const std::filesystem::path raw = dir() / "raw" / kVideo;
  std::filesystem::create_directories(raw);
  for (const char* part : {"lowres_wide", "lowres_wide_intrinsics", "lowres_wide.traj"})
    std::filesystem::rename(c.frames_dir() / part, raw / part);
  std::filesystem::rename(c.annotation_path(), raw / c.annotation_path().filename());
  const Sequence flat(raw);
  EXPECT_EQ(flat.name(), kVideo);
  EXPECT_EQ(flat.arkit_annotation(), raw / c.annotation_path().filename());
  EXPECT_TRUE((flat.frames()[0].t_wc.block<3, 1>(0, 3).isApprox(Eigen::Vector3d(1, -2, 1.5), 1e-12)));
}

TEST_F(ArkitCaptureReader, OneKWithinTwoPixelsElseRefusedNamingThePincam) {
  const TinyCapture c = with_frames({"1.000", "1.100", "1.200"});
  TinyCapture::text(c.pincam_path("1.100"), "64 48 51.5 50 32 23.2\n");
  EXPECT_EQ(Sequence(c.dir()).k()(0, 0), 50);  // the first frame's

  TinyCapture::text(c.pincam_path("1.200"), "64 48 50 50 35 24\n");
  const std::string spread = error_of([&] { Sequence{c.dir()}; });
  EXPECT_NE(spread.find(c.pincam_path("1.200").string() + ": fx fy cx cy differ from the first frame's by 3 px"),
            std::string::npos)
      << spread;
  SequenceOptions first_two;
  first_two.max_frames = 2;  // only the selected frames' intrinsics count
  EXPECT_EQ(Sequence(c.dir(), first_two).size(), 2u);

  TinyCapture::text(c.pincam_path("1.200"), "128 96 100 100 64 48\n");
  const std::string size = error_of([&] { Sequence{c.dir()}; });
  EXPECT_NE(size.find(c.pincam_path("1.200").string() + ": intrinsics of a 128x96 image, the frames are 64x48"),
            std::string::npos)
      << size;
}

// Each class of malformed capture: one line naming the file (and line) and what was expected.
TEST_F(ArkitCaptureReader, MalformedTrajectoryNamesTheFileAndLine) {
  const TinyCapture c = with_frames({"1.000", "1.100"});
  const std::string traj = c.traj_path().string();
  const auto error = [&](const std::string& lines) {
    c.traj(lines);
    return error_of([&] { Sequence{c.dir()}; });
  };
  EXPECT_EQ(error("1.000 0 0 0 0 0 0\n1.100 0 0 0 0 0\n"),
            traj + ": line 2: 6 numbers, expected 7 (timestamp, axis-angle rotation, translation)");
  EXPECT_EQ(error("1.000 0 0 0 nan 0 0\n"),
            traj + ": line 1: expected finite numbers (timestamp, axis-angle rotation, translation)");
  EXPECT_EQ(error("1.000 0 0 0 0 0 0\n1.100 0 x 0 0 0 0\n"), traj + ": line 2: 'x' is not a number");
  EXPECT_EQ(error("1.000 0 0 0 0 0 0\n1e12 0 0 0 0 0 0\n").find(traj + ": line 2: timestamp"), 0u);
  EXPECT_EQ(error("1.000 0 0 5000 0 0 0\n"), traj + ": line 1: a rotation of 5000.000000 rad, expected at most 1000");
  EXPECT_EQ(error("1.000 0 0 0 0 0 0\n1.0001 0 0 0 1 0 0\n"),
            traj + ": lines 1 and 2 have one timestamp, expected one sample per frame");
  EXPECT_EQ(error("\n"), traj + ": no samples (expected lines of 7 numbers)");
  EXPECT_EQ(error("50 0 0 0 0 0 0\n"),
            traj + ": no sample within 5 ms of any of the 2 lowres_wide frames (expected these frames' trajectory)");
  std::filesystem::remove(c.traj_path());
  EXPECT_EQ(error_of([&] { Sequence{c.dir()}; }), traj + ": no such file (expected the capture's trajectory)");
}

TEST_F(ArkitCaptureReader, MissingOrMalformedPincamNamesTheFile) {
  const TinyCapture c = with_frames({"1.000", "1.100"});
  const auto error = [&] { return error_of([&] { Sequence{c.dir()}; }); };
  const std::string pincam = c.pincam_path("1.100").string();
  TinyCapture::text(pincam, "64 48 50 50 32\n");
  EXPECT_EQ(error(), pincam + ": 5 numbers, expected 6 (width height fx fy cx cy)");
  TinyCapture::text(pincam, "64 48 50 inf 32 24\n");
  EXPECT_EQ(error(), pincam + ": expected finite numbers (width height fx fy cx cy)");
  TinyCapture::text(pincam, "64.5 48 50 50 32 24\n");
  EXPECT_EQ(error().find(pincam + ": image size 64.5"), 0u) << error();
  TinyCapture::text(pincam, "64 48 50 50 32 24\n");
  TinyCapture::text(c.pincam_path("1.000"), "64 48 0 50 32 24\n");  // the first selected frame's K
  EXPECT_EQ(error(), c.pincam_path("1.000").string() + ": fx is 0, expected 1 to 1e6 pixels");
  std::filesystem::remove(c.pincam_path("1.000"));
  EXPECT_EQ(error(),
            c.pincam_path("1.000").string() +
                ": no such file (every lowres_wide frame needs its intrinsics, named by its timestamp to 1 ms)");
}

TEST_F(ArkitCaptureReader, MalformedFramesFoldersNameTheFolder) {
  const TinyCapture c = with_frames({"1.000", "1.100"});
  const auto error = [&] { return error_of([&] { Sequence{c.dir()}; }); };
  c.frame("1.1001", 64, 48, "64 48 50 50 32 24");  // the same millisecond as 1.100
  std::filesystem::remove(c.pincam_path("1.1001"));
  EXPECT_NE(error().find((c.frames_dir() / "lowres_wide").string() + ": "), std::string::npos) << error();
  EXPECT_NE(error().find("have one timestamp, expected one file per frame"), std::string::npos) << error();
  std::filesystem::remove(c.frame_path("1.1001"));
  TinyCapture::text(c.frame_path("1.100"), "not a png");
  EXPECT_EQ(error().find(c.frame_path("1.100").string()), 0u) << error();
  std::filesystem::remove_all(c.frames_dir() / "lowres_wide_intrinsics");
  EXPECT_EQ(error(), (c.frames_dir() / "lowres_wide_intrinsics").string() +
                         ": no such directory (expected the frames' .pincam files)");
  std::filesystem::create_directories(c.dir() / "second_frames" / "lowres_wide");
  EXPECT_EQ(error().find(c.dir().string() + ": two capture folders"), 0u) << error();
}

}  // namespace
}  // namespace odam::io
