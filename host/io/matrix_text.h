#pragma once
// 4x4 matrices in text files (ScanNet's pose/<i>.txt, axis_alignment.txt): four lines of four
// whitespace-separated numbers, row-major. Errors name the file and the line.
#include <Eigen/Core>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace odam::io {

// The numbers of one line; "inf", "-inf" and "nan" read as such (ScanNet writes lost poses as
// -inf). Throws Error "<file>: line <n>: 'x' is not a number".
std::vector<double> parse_numbers(std::string_view text, const std::string& file, size_t line);

// Every number of a small text file, line after line (intrinsics, .pincam). Throws Error
// "<file>: cannot open the <what>" when it cannot be read, and parse_numbers' error on a word
// that is not a number.
std::vector<double> read_numbers(const std::filesystem::path& path, const std::string& what);

// Four non-blank lines of four numbers each; blank lines are ignored. Non-finite entries are
// returned as they are (the caller decides whether to skip the frame).
Eigen::Matrix4d read_matrix_rows(const std::filesystem::path& path);

// A rotation (orthonormal to 1e-3, determinant +1) and translation with last row 0 0 0 1.
bool is_rigid(const Eigen::Matrix4d& m);

}  // namespace odam::io
