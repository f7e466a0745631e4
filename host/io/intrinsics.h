#pragma once
// The colour camera's 3x3 intrinsics K, in pixels of the original (not resized) image.
#include <Eigen/Core>
#include <cstdint>
#include <filesystem>

namespace odam::io {

// A text file of 16 numbers (ScanNet's intrinsic/intrinsic_color.txt, 4x4, of which the top-left
// 3x3 is K) or 9 numbers (K), row-major, whitespace-separated. Throws Error naming the file
// on anything else or when K is not an invertible pinhole matrix (fx, fy > 0, last row 0 0 1).
Eigen::Matrix3d read_intrinsics(const std::filesystem::path& path);

// Without a file: ScanNet's colour camera (fx = fy = 1170.19, cx = 647.75, cy = 483.75 for
// 1296x968), scaled to an image of width x height.
Eigen::Matrix3d default_intrinsics(uint32_t width, uint32_t height);

}  // namespace odam::io
