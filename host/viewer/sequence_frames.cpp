#include "host/viewer/sequence_frames.h"

#include <cctype>
#include <cstdio>

namespace odam::viewer {

std::string relative_url(const std::filesystem::path& target, const std::filesystem::path& base_dir) {
  namespace fs = std::filesystem;
  const std::string path =
      fs::weakly_canonical(target).lexically_relative(fs::weakly_canonical(base_dir)).generic_string();
  std::string out;
  for (const unsigned char c : path) {
    if (std::isalnum(c) || c == '-' || c == '.' || c == '_' || c == '~' || c == '/') {
      out += char(c);
    } else {
      char hex[4];
      std::snprintf(hex, sizeof hex, "%%%02X", c);
      out += hex;
    }
  }
  return out;
}

std::vector<ViewerFrame> sequence_frames(const io::Sequence& sequence, const std::filesystem::path& page_dir,
                                         const std::filesystem::path& overlays_dir) {
  std::vector<ViewerFrame> out;
  std::vector<size_t> with_overlay;
  for (const io::SequenceFrame& f : sequence.frames()) {
    const std::filesystem::path overlay = overlays_dir / (f.stem + ".jpg");
    const bool has_overlay = std::filesystem::is_regular_file(overlay);
    if (has_overlay) with_overlay.push_back(out.size());
    // A frame inside a .sens file has no picture of its own to point at.
    const bool own_picture = f.color.extension() != ".sens";
    out.push_back({f.id, f.stem, f.t_wc,
                   has_overlay   ? relative_url(overlay, page_dir)
                   : own_picture ? relative_url(f.color, page_dir)
                                 : "",
                   false});
  }
  if (with_overlay.empty())
    for (size_t k = 0; k < out.size(); ++k) with_overlay.push_back(k);
  const size_t step = (with_overlay.size() + kMaxFrustums - 1) / kMaxFrustums;
  for (size_t k = 0; k < with_overlay.size(); k += step) out[with_overlay[k]].frustum = true;
  return out;
}

ViewerCamera sequence_camera(const io::Sequence& sequence) {
  return {sequence.k(), sequence.width(), sequence.height()};
}

}  // namespace odam::viewer
