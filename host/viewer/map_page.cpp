#include "host/viewer/map_page.h"

#include "host/viewer/sequence_frames.h"
#include "host/viewer/viewer_page.h"

namespace odam::viewer {

void write_map_page(const std::filesystem::path& path, ViewerInput input, const io::Sequence* sequence,
                    const std::filesystem::path& overlays_dir) {
  if (sequence) {
    const std::filesystem::path page_dir = path.parent_path().empty() ? std::filesystem::path(".") : path.parent_path();
    input.frames = sequence_frames(*sequence, page_dir, overlays_dir);
    input.camera = sequence_camera(*sequence);
  }
  write_viewer_page(path, viewer_data(input));
}

}  // namespace odam::viewer
