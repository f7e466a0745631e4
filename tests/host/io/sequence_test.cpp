// The ScanNet-layout sequence reader: frame order, pose skipping and frame selection, the axis
// alignment, images, and one-line errors naming the file and line.
#include "host/io/sequence.h"
#include "host/io/image.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <numbers>

#include "host/io/axis_alignment.h"
#include "tests/host/io/builders.h"
#include "tests/host/io/tiny_sequence.h"
#include "tests/support/scratch_dir.h"

namespace odam::io {
namespace {

using test::error_of;

Eigen::Matrix3d k_640() {
  Eigen::Matrix3d k;
  k << 500, 0, 320, 0, 510, 240, 0, 0, 1;
  return k;
}

// A camera-to-world pose: turned by `yaw` about z, at `t`.
Eigen::Matrix4d pose_at(double yaw, const Eigen::Vector3d& t) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<3, 3>(0, 0) = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  m.block<3, 1>(0, 3) = t;
  return m;
}

class SequenceReader : public test::ScratchDirTest {
 protected:
  // Frames with the given stems, each a 64x48 PNG with pose translation (id, 0, 0).
  test::TinySequence make(const std::string& name, std::initializer_list<std::string> stems) {
    test::TinySequence s(dir() / name);
    s.intrinsics(k_640());
    for (const std::string& stem : stems) {
      s.color(stem + ".png", 64, 48);
      s.pose(stem, pose_at(0, {std::stod(stem), 0, 0}));
    }
    return s;
  }
};

TEST_F(SequenceReader, FramesInNumericOrderWithPosesIntrinsicsAndSize) {
  const auto s = make("scene0001_00", {"10", "2", "0"});
  s.text("color/notes.txt", "not a frame");
  s.text("color/thumb.png.bak", "not a frame");
  const Sequence seq(s.dir());
  EXPECT_EQ(seq.name(), "scene0001_00");
  ASSERT_EQ(seq.size(), 3u);
  EXPECT_EQ(seq.frames()[0].id, 0u);
  EXPECT_EQ(seq.frames()[1].id, 2u);  // numerically, not "10" before "2"
  EXPECT_EQ(seq.frames()[2].id, 10u);
  EXPECT_EQ(seq.frames()[2].t_wc(0, 3), 10.0);
  EXPECT_TRUE(seq.frames()[1].t_wc.isApprox(pose_at(0, {2, 0, 0})));
  EXPECT_EQ(seq.k(), k_640());
  EXPECT_EQ(seq.width(), 64u);
  EXPECT_EQ(seq.height(), 48u);
  EXPECT_EQ(seq.total_frames(), 3u);
  EXPECT_EQ(seq.skipped_invalid(), 0u);
  EXPECT_TRUE(seq.axis_alignment().isIdentity());
  EXPECT_TRUE(seq.axis_alignment_file().empty());
  EXPECT_FALSE(seq.has_gt_objects());
  EXPECT_FALSE(seq.has_instances());
  EXPECT_EQ(Sequence(dir() / "scene0001_00/").name(), "scene0001_00");
}

TEST_F(SequenceReader, SkipsInfAndNanPosesThenStrideThenMaxFrames) {
  const auto s = make("seq", {"0", "1", "2", "3", "4", "5", "6", "7", "8", "9"});
  s.text("pose/3.txt", "-inf -inf -inf -inf\n-inf -inf -inf -inf\n-inf -inf -inf -inf\n-inf -inf -inf -inf\n");
  s.text("pose/5.txt", "1 0 0 nan\n0 1 0 0\n0 0 1 0\n0 0 0 1\n");
  const Sequence all(s.dir());
  EXPECT_EQ(all.size(), 8u);
  EXPECT_EQ(all.skipped_invalid(), 2u);
  EXPECT_EQ(all.total_frames(), 10u);
  // Valid: 0 1 2 4 6 7 8 9; every 2nd: 0 2 6 8; at most 3: 0 2 6.
  const Sequence picked(s.dir(), {.stride = 2, .max_frames = 3});
  ASSERT_EQ(picked.size(), 3u);
  EXPECT_EQ(picked.frames()[0].id, 0u);
  EXPECT_EQ(picked.frames()[1].id, 2u);
  EXPECT_EQ(picked.frames()[2].id, 6u);
  EXPECT_EQ(picked.skipped_invalid(), 2u);
}

// A camera 1e12 m away once reached the back-end; beyond 1e5 m (core/limits.h) a pose is dropped
// like a lost one, and named for the warning.
TEST_F(SequenceReader, SkipsPosesFartherThanTheLimitAndNamesTheFirst) {
  const auto s = make("seq", {"0", "1", "2", "3"});
  s.pose("1", pose_at(0.3, {1e12, 0, 0}));
  s.pose("3", pose_at(0, {0, 0, -100001}));
  s.pose("2", pose_at(0, {0, 99999, 0}));  // within the limit
  const Sequence seq(s.dir());
  ASSERT_EQ(seq.size(), 2u);
  EXPECT_EQ(seq.frames()[1].id, 2u);
  EXPECT_EQ(seq.skipped_far(), 2u);
  EXPECT_EQ(seq.skipped_invalid(), 0u);
  EXPECT_EQ(seq.first_far_pose(), (s.dir() / "pose" / "1.txt").string());

  const auto far = make("far", {"0"});
  far.pose("0", pose_at(0, {0, 2e5, 0}));
  EXPECT_NE(
      error_of([&] {
        Sequence{far.dir()};
      }).find("no frame with a finite pose (0 of 1 poses hold inf or NaN, 1 lie farther than 1e5 m from the origin)"),
      std::string::npos);
}

TEST_F(SequenceReader, WorldIsAxisAlignmentTimesPose) {
  // A: a quarter turn about z, then (10, 0, 0). Pose: at (1, 2, 3), turned by 0.3 about z.
  // World camera position: Rz(90) (1, 2, 3) + (10, 0, 0) = (-2 + 10, 1, 3); heading 0.3 + pi/2.
  const auto s = make("scene0002_00", {"0"});
  s.pose("0", pose_at(0.3, {1, 2, 3}));
  s.text("scene0002_00.txt",
         "colorHeight = 48\naxisAlignment = 0 -1 0 10 1 0 0 0 0 0 1 0 0 0 0 1\nsceneType = Kitchen\n");
  const Sequence seq(s.dir());
  EXPECT_EQ(seq.axis_alignment_file().filename(), "scene0002_00.txt");
  const Eigen::Matrix4d& t = seq.frames()[0].t_wc;
  EXPECT_NEAR(t(0, 3), 8, 1e-12);
  EXPECT_NEAR(t(1, 3), 1, 1e-12);
  EXPECT_NEAR(t(2, 3), 3, 1e-12);
  EXPECT_NEAR(std::atan2(t(1, 0), t(0, 0)), 0.3 + std::numbers::pi / 2, 1e-12);

  // axis_alignment.txt wins over the meta file.
  s.text("axis_alignment.txt", "1 0 0 0\n0 1 0 0\n0 0 1 -5\n0 0 0 1\n");
  const Sequence shifted(s.dir());
  EXPECT_EQ(shifted.axis_alignment_file().filename(), "axis_alignment.txt");
  EXPECT_NEAR(shifted.frames()[0].t_wc(2, 3), -2, 1e-12);

  // A meta file without the line (ScanNet's test scenes) is the identity.
  s.text("meta.txt", "colorHeight = 968\n");
  EXPECT_FALSE(read_axis_alignment(s.dir() / "meta.txt").has_value());
}

TEST_F(SequenceReader, LoadsRgbInRgbOrderAndInstanceIds) {
  const auto s = make("seq", {"0", "1"});
  s.color("0.png", 64, 48, {10, 20, 30});  // B, G, R on disk
  cv::Mat ids(48, 64, CV_16UC1, cv::Scalar(0));
  ids(cv::Rect(5, 6, 7, 8)).setTo(40000);  // beyond 8 bits
  s.instances("1", ids);
  s.text("gt/objects.json", R"({"objects": []})");
  const Sequence seq(s.dir());
  const io::RgbImage rgb = seq.load_rgb(0);
  ASSERT_EQ(rgb.rgb.size(), 64u * 48 * 3);
  EXPECT_EQ(rgb.rgb[0], 30);
  EXPECT_EQ(rgb.rgb[1], 20);
  EXPECT_EQ(rgb.rgb[2], 10);
  EXPECT_TRUE(seq.has_instances());
  EXPECT_TRUE(seq.has_gt_objects());
  const InstanceImage inst = seq.load_instances(1);
  EXPECT_EQ(inst.width, 64u);
  EXPECT_EQ(inst.ids[6 * 64 + 5], 40000);
  EXPECT_EQ(inst.ids[6 * 64 + 4], 0);
  EXPECT_EQ(inst.ids[13 * 64 + 11], 40000);
  EXPECT_NE(error_of([&] { seq.load_instances(0); }).find("gt/instances/0.png: no such instance image"),
            std::string::npos);
}

TEST_F(SequenceReader, JpegFramesAndTheirSizeCheck) {
  test::TinySequence s(dir() / "seq");
  s.intrinsics(k_640());
  s.color("0.jpg", 32, 24);
  s.color("1.jpg", 30, 24);
  s.pose("0", Eigen::Matrix4d::Identity());
  s.pose("1", Eigen::Matrix4d::Identity());
  // Every frame's header is read when the sequence opens, before any frame is processed.
  EXPECT_EQ(error_of([&] { Sequence seq(s.dir()); }),
            (s.dir() / "color/1.jpg").string() + ": 30x24, expected 32x24 like the first frame");
  s.color("1.jpg", 32, 24);
  const Sequence seq(s.dir());
  EXPECT_EQ(seq.width(), 32u);
  EXPECT_EQ(seq.load_rgb(0).width, 32u);
  s.color("1.jpg", 30, 24);  // changed after opening: still refused before decoding
  EXPECT_EQ(error_of([&] { seq.load_rgb(1); }),
            (s.dir() / "color/1.jpg").string() + ": 30x24, expected 32x24 like the first frame");
}

TEST_F(SequenceReader, MalformedInputNamesTheFileAndLine) {
  const std::string p = (dir() / "seq").string();
  const auto s = make("seq", {"0", "1"});
  const auto expect = [&](const std::string& want) {
    const std::string got = error_of([&] { Sequence seq(s.dir()); });
    EXPECT_EQ(got, want);
    EXPECT_EQ(got.find('\n'), std::string::npos);
  };
  s.text("pose/1.txt", "1 0 0 0\n0 1 0 0\n0 0 1 abc\n0 0 0 1\n");
  expect(p + "/pose/1.txt: line 3: 'abc' is not a number");
  s.text("pose/1.txt", "1 0 0 0\n0 1 0\n0 0 1 0\n0 0 0 1\n");
  expect(p + "/pose/1.txt: line 2: 3 numbers, expected 4 (a row of a 4x4 matrix)");
  s.text("pose/1.txt", "1 0 0 0\n0 1 0 0\n\n0 0 1 0\n");
  expect(p + "/pose/1.txt: 3 rows, expected 4 (a 4x4 matrix)");
  s.text("pose/1.txt", "1 0 0 0\n0 1 0 0\n0 0 1 0\n0 0 0 1\n1 1 1 1\n");
  expect(p + "/pose/1.txt: line 5: more than 4 rows (expected a 4x4 matrix)");
  s.text("pose/1.txt", "2 0 0 0\n0 1 0 0\n0 0 1 0\n0 0 0 1\n");
  expect(p +
         "/pose/1.txt: not a rigid transform (expected a rotation, a translation and a last row 0 0 0 1, or "
         "inf/NaN for a lost pose)");
  std::filesystem::remove(s.dir() / "pose/1.txt");
  expect(p + "/pose/1.txt: no such pose file (every color/<i> needs pose/<i>.txt)");
  s.pose("1", Eigen::Matrix4d::Identity());

  s.text("seq.txt", "axisAlignment = 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0\n");
  expect(p + "/seq.txt: line 1: axisAlignment has 15 numbers, expected 16 (a 4x4 matrix, row-major)");
  s.text("seq.txt", "a = b\naxisAlignment = 1 0 0 0 0 1 0 0 0 0 1 0 0 0 1 1\n");
  expect(p +
         "/seq.txt: line 2: axisAlignment is not a rigid transform (expected a rotation and a translation, "
         "last row 0 0 0 1)");
  std::filesystem::remove(s.dir() / "seq.txt");

  std::filesystem::remove(s.dir() / "intrinsic/intrinsic_color.txt");
  expect(p + "/intrinsic/intrinsic_color.txt: cannot open the intrinsics file");
  // Issue 26: intrinsics that cannot project (they once gave an empty map and null centres).
  const std::string k_file = p + "/intrinsic/intrinsic_color.txt: ";
  s.text("intrinsic/intrinsic_color.txt", "500 0 nan\n0 510 240\n0 0 1\n");
  expect(k_file + "K holds inf or NaN, expected finite intrinsics");
  s.text("intrinsic/intrinsic_color.txt", "500 0 320\n0 inf 240\n0 0 1\n");
  expect(k_file + "K holds inf or NaN, expected finite intrinsics");
  s.text("intrinsic/intrinsic_color.txt", "1e-300 0 320\n0 510 240\n0 0 1\n");
  expect(k_file + "fx is 1e-300, expected 1 to 1e6 pixels");
  s.text("intrinsic/intrinsic_color.txt", "500 0 320\n0 1e9 240\n0 0 1\n");
  expect(k_file + "fy is 1e+09, expected 1 to 1e6 pixels");
  s.text("intrinsic/intrinsic_color.txt", "500 0 320\n0 510 -1e300\n0 0 1\n");
  expect(k_file + "cy is -1e+300, expected at most 1e6 pixels");
  s.intrinsics(k_640());

  // A frame that is no image, or whose header gives another size, stops the sequence at once.
  s.text("color/1.png", "x\n");
  expect(p + "/color/1.png: not a PNG or JPEG image");
  s.color("1.png", 64, 40);
  expect(p + "/color/1.png: 64x40, expected 64x48 like the first frame");
  s.color("1.png", 64, 48);

  const std::string inf = "inf 0 0 0\n0 1 0 0\n0 0 1 0\n0 0 0 1\n";
  s.text("pose/0.txt", inf);
  s.text("pose/1.txt", inf);
  expect(p + ": no frame with a finite pose (2 of 2 poses hold inf or NaN)");

  s.color("1.jpg", 64, 48);
  expect(p + "/color: frame 1 twice (1.jpg and 1.png)");
  std::filesystem::remove_all(s.dir() / "color");
  expect(p + "/color: no such directory (expected the colour frames color/<i>.jpg|png)");
  std::filesystem::create_directories(s.dir() / "color");
  expect(p + "/color: no frames (expected files named <i>.jpg or <i>.png)");
  EXPECT_EQ(error_of([&] { Sequence seq(dir() / "nowhere"); }),
            (dir() / "nowhere").string() + ": no such sequence directory");
}

TEST_F(SequenceReader, InstanceImagesMustMatchTheFrames) {
  const auto s = make("seq", {"0"});
  s.instances("0", cv::Mat(48, 60, CV_16UC1, cv::Scalar(0)));
  const Sequence seq(s.dir());
  EXPECT_EQ(error_of([&] { seq.load_instances(0); }),
            (s.dir() / "gt/instances/0.png").string() + ": 60x48, expected 64x48 like the colour frames");
  s.instances("0", cv::Mat(48, 64, CV_8UC3, cv::Scalar(0)));
  EXPECT_EQ(error_of([&] { seq.load_instances(0); }),
            (s.dir() / "gt/instances/0.png").string() +
                ": expected a single-channel 16-bit (or 8-bit) image of instance ids");
}

}  // namespace
}  // namespace odam::io
