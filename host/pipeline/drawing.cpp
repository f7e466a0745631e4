#include "host/pipeline/drawing.h"

#include <Eigen/LU>
#include <algorithm>
#include <array>
#include <cmath>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <string>

#include "host/core/box_corners.h"
#include "host/core/class_colors.h"
#include "host/core/classes.h"
#include "host/core/error.h"
#include "host/io/atomic_file.h"
#include "host/io/image.h"

namespace odam::pipeline {

namespace {

constexpr double kNearPlane = 0.05;

cv::Scalar scalar(const Rgb& c) { return {double(c[0]), double(c[1]), double(c[2])}; }

cv::Mat as_mat(io::RgbImage& image) { return cv::Mat(int(image.height), int(image.width), CV_8UC3, image.rgb.data()); }

void label(cv::Mat& m, const std::string& text, cv::Point at, const cv::Scalar& color) {
  const double scale = std::max(0.35, m.cols / 900.0);
  cv::putText(m, text, at, cv::FONT_HERSHEY_SIMPLEX, scale, {0, 0, 0}, 3, cv::LINE_AA);
  cv::putText(m, text, at, cv::FONT_HERSHEY_SIMPLEX, scale, color, 1, cv::LINE_AA);
}

std::string class_label(int class_id) {
  return class_id >= 0 && class_id < kNumClasses ? std::string(kClassNames[size_t(class_id)])
                                                 : "class " + std::to_string(class_id);
}

}  // namespace

void draw_boxes(io::RgbImage& frame, std::span<const ObjectView> objects, const Eigen::Matrix3d& k,
                const Eigen::Matrix4d& t_wc) {
  cv::Mat m = as_mat(frame);
  const Eigen::Matrix4d t_cw = t_wc.inverse();
  const int thickness = std::max(1, int(frame.width) / 320);
  for (const ObjectView& o : objects) {
    std::array<Eigen::Vector3d, 8> cam;
    const auto world = odam::box_corners(o.box);
    for (size_t i = 0; i < 8; ++i) cam[i] = (t_cw * world[i].homogeneous()).head<3>();
    const cv::Scalar color = scalar(odam::class_color(o.class_id));
    bool any = false;
    cv::Point top(int(frame.width), int(frame.height));
    for (const auto& e : kBoxEdges) {
      Eigen::Vector3d a = cam[size_t(e[0])], b = cam[size_t(e[1])];
      if (a.z() < kNearPlane && b.z() < kNearPlane) continue;
      // Clip the edge at the near plane so a box around the camera never draws wild lines.
      if (a.z() < kNearPlane) a = b + (a - b) * ((b.z() - kNearPlane) / (b.z() - a.z()));
      if (b.z() < kNearPlane) b = a + (b - a) * ((a.z() - kNearPlane) / (a.z() - b.z()));
      const Eigen::Vector3d pa = k * (a / a.z()), pb = k * (b / b.z());
      const cv::Point p(int(std::lround(pa.x())), int(std::lround(pa.y())));
      const cv::Point q(int(std::lround(pb.x())), int(std::lround(pb.y())));
      cv::line(m, p, q, color, thickness, cv::LINE_8);
      if (p.y < top.y) top = p;
      if (q.y < top.y) top = q;
      any = true;
    }
    if (any) {
      top.x = std::clamp(top.x, 0, int(frame.width) - 40);
      top.y = std::clamp(top.y - 4, 12, int(frame.height) - 2);
      label(m, std::to_string(o.id) + " " + class_label(o.class_id), top, color);
    }
  }
}

io::RgbImage draw_topdown(const TopdownInput& in, int size) {
  // World extent of everything drawn, with a 0.5 m margin.
  Eigen::Vector2d lo(1e30, 1e30), hi(-1e30, -1e30);
  const auto grow = [&](double x, double y) {
    lo = lo.cwiseMin(Eigen::Vector2d(x, y));
    hi = hi.cwiseMax(Eigen::Vector2d(x, y));
  };
  for (auto set : {in.objects, in.ground_truth})
    for (const auto& o : set)
      for (const auto& c : odam::box_corners(o.box)) grow(c.x(), c.y());
  for (const auto& p : in.camera_path) grow(p.x(), p.y());
  if (lo.x() > hi.x()) lo = hi = Eigen::Vector2d::Zero();
  lo -= Eigen::Vector2d(0.5, 0.5);
  hi += Eigen::Vector2d(0.5, 0.5);
  const double extent = std::max({hi.x() - lo.x(), hi.y() - lo.y(), 1.0});
  const double scale = (size - 1) / extent;  // pixels per metre
  io::RgbImage image;
  image.width = uint32_t(std::max(1.0, std::ceil((hi.x() - lo.x()) * scale)));
  image.height = uint32_t(std::max(1.0, std::ceil((hi.y() - lo.y()) * scale))) + 24;  // + the legend
  image.rgb.assign(size_t(image.width) * image.height * 3, 255);
  cv::Mat m = as_mat(image);
  // x to the right, y up (north-up), legend strip at the bottom.
  // Clamped, so that no coordinate, however far, overflows an int.
  const auto to_px = [](double v) { return int(std::lround(std::clamp(v, -1e6, 1e6))); };
  const auto px = [&](double x, double y) {
    return cv::Point(to_px((x - lo.x()) * scale), to_px((hi.y() - y) * scale));
  };
  // A 1 m grid, coarser by powers of ten while its lines would fall closer than 8 px: the picture,
  // not the metres, bounds the count (a far object once made it 10^16 lines).
  double step = 1;
  while (step * scale < 8 && step < 1e300) step *= 10;
  const auto grid = [&](double from, double to, const auto& draw) {
    const double first = std::ceil(from / step);
    for (int i = 0; i <= size / 8 + 1 && (first + i) * step <= to; ++i) draw((first + i) * step);
  };
  grid(lo.x(), hi.x(), [&](double g) { cv::line(m, px(g, lo.y()), px(g, hi.y()), {225, 225, 225}); });
  grid(lo.y(), hi.y(), [&](double g) { cv::line(m, px(lo.x(), g), px(hi.x(), g), {225, 225, 225}); });
  const auto footprint = [&](const Box3D& b) {
    const auto c = odam::box_corners(b);
    return std::vector<cv::Point>{px(c[0].x(), c[0].y()), px(c[1].x(), c[1].y()), px(c[3].x(), c[3].y()),
                                  px(c[2].x(), c[2].y())};
  };
  for (const auto& o : in.objects) {
    const auto poly = footprint(o.box);
    cv::fillConvexPoly(m, poly, scalar(odam::class_color(o.class_id)), cv::LINE_AA);
    cv::polylines(m, poly, true, {40, 40, 40}, 1, cv::LINE_AA);
    // The facing direction (+x of the box) as a tick from the centre.
    const double c = std::cos(o.box.yaw), s = std::sin(o.box.yaw), r = o.box.size[0] / 2;
    cv::line(m, px(o.box.center[0], o.box.center[1]), px(o.box.center[0] + c * r, o.box.center[1] + s * r),
             {40, 40, 40}, 1, cv::LINE_AA);
    label(m, std::to_string(o.id), px(o.box.center[0], o.box.center[1]), {255, 255, 255});
  }
  for (const auto& g : in.ground_truth) cv::polylines(m, footprint(g.box), true, {90, 90, 90}, 2, cv::LINE_AA);
  std::vector<cv::Point> path;
  for (const auto& p : in.camera_path) path.push_back(px(p.x(), p.y()));
  if (path.size() > 1) cv::polylines(m, path, false, {0, 0, 0}, 1, cv::LINE_AA);
  // Legend: the class colours, then the ground truth's grey.
  int x = 4;
  const int y = int(image.height) - 8;
  for (int c = 0; c < kNumClasses && x < int(image.width) - 60; ++c) {
    cv::rectangle(m, {x, y - 9}, {x + 10, y + 1}, scalar(odam::class_color(c)), cv::FILLED);
    const std::string name(kClassNames[size_t(c)]);
    cv::putText(m, name, {x + 13, y}, cv::FONT_HERSHEY_SIMPLEX, 0.35, {0, 0, 0}, 1, cv::LINE_AA);
    x += 16 + int(name.size()) * 7;
  }
  if (!in.ground_truth.empty() && x < int(image.width) - 30)
    cv::putText(m, "gt", {x, y}, cv::FONT_HERSHEY_SIMPLEX, 0.35, {90, 90, 90}, 1, cv::LINE_AA);
  return image;
}

}  // namespace odam::pipeline
