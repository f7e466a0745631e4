#pragma once
// ScanNet's axis alignment: the rigid transform A that makes the scan's world frame z-up and
// axis-aligned (world = A * pose). Read from odam's axis_alignment.txt (a 4x4 matrix as 4 lines
// of 4 numbers) or from ScanNet's <scene>.txt meta file ("axisAlignment = " and 16 numbers,
// row-major).
#include <Eigen/Core>
#include <filesystem>
#include <optional>
#include <string>

namespace odam::io {

// A meta file (any line starting with a key "name = ...") without an axisAlignment line gives
// nullopt: ScanNet's test scenes have none. Throws Error naming the file and line on
// malformed numbers, a count other than 16, or a matrix that is not rigid.
std::optional<Eigen::Matrix4d> read_axis_alignment(const std::filesystem::path& path);

// A scene folder's alignment: DIR/axis_alignment.txt, else DIR/<scene>.txt (ScanNet's meta file)
// with an axisAlignment line. Sets `a` and returns the file, or returns "" (and leaves `a`) when
// neither gives one.
std::filesystem::path find_axis_alignment(const std::filesystem::path& dir, const std::string& scene,
                                          Eigen::Matrix4d& a);

}  // namespace odam::io
