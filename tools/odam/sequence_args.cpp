#include "tools/odam/sequence_args.h"

#include <algorithm>
#include <cstdio>
#include <stdexcept>

#include "host/io/arkit_annotation.h"

namespace odam::cli {

io::SequenceOptions sequence_options(const Args& a) {
  const int stride = a.get_int("stride", 1), max_frames = a.get_int("max-frames", 0);
  if (stride < 1) throw std::invalid_argument("--stride expects an integer >= 1, got " + std::to_string(stride));
  if (max_frames < 0)
    throw std::invalid_argument("--max-frames expects an integer >= 0 (0: all), got " + std::to_string(max_frames));
  return {uint32_t(stride), uint32_t(max_frames)};
}

namespace {

// "ground truth from <file>: 9 boxes of the 8 classes, 12 of other labels skipped, largest tilt 0.4 deg"
std::string describe_annotation(const std::filesystem::path& file) {
  const io::ArkitAnnotation a = io::read_arkit_annotation(file);
  double tilt = 0;
  for (const io::ArkitBox& b : a.boxes) tilt = std::max(tilt, b.tilt_deg);
  char text[160];
  std::snprintf(text, sizeof text, ": %zu boxes of the 8 classes, %zu of other labels skipped, largest tilt %.1f deg",
                a.boxes.size(), a.other_labels, tilt);
  return "ground truth from " + file.filename().string() + text;
}

}  // namespace

std::string describe(const io::Sequence& s) {
  std::string out = s.name() + ": " + std::to_string(s.size()) + " of " + std::to_string(s.total_frames()) +
                    " frames (" + std::to_string(s.skipped_invalid()) + " skipped: inf/NaN pose), " +
                    std::to_string(s.width()) + "x" + std::to_string(s.height()) + ", axis alignment ";
  out +=
      s.axis_alignment_file().empty() ? "identity (none given)" : "from " + s.axis_alignment_file().filename().string();
  if (s.skipped_far())
    out += "; warning: skipped " + std::to_string(s.skipped_far()) +
           " pose(s) farther than 1e5 m from the origin, the first " + s.first_far_pose();
  if (s.skipped_unmatched())
    out += "; skipped " + std::to_string(s.skipped_unmatched()) + " frame(s) without a trajectory sample within 5 ms";
  if (!s.has_gt_objects() && !s.arkit_annotation().empty()) out += "; " + describe_annotation(s.arkit_annotation());
  return out;
}

}  // namespace odam::cli
