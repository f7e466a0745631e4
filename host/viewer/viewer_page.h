#pragma once
// map.html: one self-contained page that opens from disk with no server and no network
// (docs/viewer.md). viewer/page.html with three.js, its orbit controls, the viewer's own script
// and style and the data of host/viewer/viewer_data.h filled into its slots.
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

namespace odam::viewer {

std::string viewer_page(const nlohmann::ordered_json& data);

// Written to a temporary name and renamed (host/io/atomic_file.h).
void write_viewer_page(const std::filesystem::path& path, const nlohmann::ordered_json& data);

}  // namespace odam::viewer
