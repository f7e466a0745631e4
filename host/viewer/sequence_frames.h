#pragma once
// A sequence's camera path for map.html: each frame's pose and the picture the page shows for
// it, referenced by a relative URL so that the page, its overlays/ and the sequence can be
// moved together (docs/viewer.md).
#include <filesystem>
#include <string>
#include <vector>

#include "host/io/sequence.h"
#include "host/viewer/viewer_data.h"

namespace odam::viewer {

// At most this many frames are drawn as frustums; the rest only make up the path.
inline constexpr size_t kMaxFrustums = 60;

// Frame k's picture is overlays_dir/<stem>.jpg when that file exists (odam run's overlay, the
// map drawn into the frame), else the sequence's colour image. The frustums are the frames
// with an overlay, or every frame when none has one, thinned evenly to kMaxFrustums.
std::vector<ViewerFrame> sequence_frames(const io::Sequence& sequence, const std::filesystem::path& page_dir,
                                         const std::filesystem::path& overlays_dir);

ViewerCamera sequence_camera(const io::Sequence& sequence);

// `target` as a URL relative to the folder `base_dir`, with every byte outside A-Z a-z 0-9
// - . _ ~ / percent-encoded.
std::string relative_url(const std::filesystem::path& target, const std::filesystem::path& base_dir);

}  // namespace odam::viewer
