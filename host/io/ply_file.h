#pragma once
// Triangle meshes in PLY files. Reading: ascii or binary little-endian; vertex x, y, z, optional
// red, green, blue (uchar 0..255, or float 0..1) and an optional integer `instance`; faces as
// vertex index lists, polygons split into fans; other elements and properties are skipped.
// Writing: x, y, z as float, the colours as uchar and the labels as int under the name given,
// faces as uchar-counted int lists, to a temporary name and renamed.
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace odam::io {

struct PlyMesh {
  std::vector<Eigen::Vector3d> positions;
  std::vector<Eigen::Vector3f> colours;  // sRGB in [0, 1], one per vertex; empty when there are none
  std::vector<int32_t> labels;           // one per vertex (`instance` when read); empty when there are none
  std::vector<std::array<uint32_t, 3>> triangles;
};

// Throws Error naming the file (and the header line or element) on anything malformed.
PlyMesh read_ply(const std::filesystem::path& path);

enum class PlyEncoding { Binary, Ascii };

// `label` names the labels' vertex property; `comment` (one line) may be empty.
std::string ply_contents(const PlyMesh& mesh, PlyEncoding encoding, std::string_view comment, std::string_view label);
void write_ply(const std::filesystem::path& path, const PlyMesh& mesh, PlyEncoding encoding, std::string_view comment,
               std::string_view label);

}  // namespace odam::io
