#include "host/io/axis_alignment.h"

#include <fstream>
#include <string>

#include "host/core/error.h"
#include "host/io/matrix_text.h"

namespace odam::io {
namespace {

std::string trimmed(const std::string& s) {
  const auto first = s.find_first_not_of(" \t\r");
  if (first == std::string::npos) return "";
  return s.substr(first, s.find_last_not_of(" \t\r") - first + 1);
}

Eigen::Matrix4d checked_rigid(const Eigen::Matrix4d& a, const std::string& where) {
  if (!is_rigid(a))
    throw Error(where +
                ": axisAlignment is not a rigid transform (expected a rotation and a translation, "
                "last row 0 0 0 1)");
  return a;
}

}  // namespace

std::optional<Eigen::Matrix4d> read_axis_alignment(const std::filesystem::path& path) {
  const std::string file = path.string();
  std::ifstream in(path);
  if (!in) throw Error(file + ": cannot open the axis alignment file");
  bool meta = false;
  std::string text;
  for (size_t line = 1; std::getline(in, text); ++line) {
    const auto eq = text.find('=');
    if (eq == std::string::npos) continue;
    meta = true;
    if (trimmed(text.substr(0, eq)) != "axisAlignment") continue;
    const std::vector<double> v = parse_numbers(text.substr(eq + 1), file, line);
    if (v.size() != 16)
      throw Error(file + ": line " + std::to_string(line) + ": axisAlignment has " + std::to_string(v.size()) +
                  " numbers, expected 16 (a 4x4 matrix, row-major)");
    Eigen::Matrix4d a;
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) a(r, c) = v[size_t(r * 4 + c)];
    return checked_rigid(a, file + ": line " + std::to_string(line));
  }
  if (meta) return std::nullopt;
  return checked_rigid(read_matrix_rows(path), file);
}

std::filesystem::path find_axis_alignment(const std::filesystem::path& dir, const std::string& scene,
                                          Eigen::Matrix4d& a) {
  for (const std::filesystem::path& p : {dir / "axis_alignment.txt", dir / (scene + ".txt")}) {
    if (!std::filesystem::is_regular_file(p)) continue;
    if (const auto found = read_axis_alignment(p)) {
      a = *found;
      return p;
    }
  }
  return {};
}

}  // namespace odam::io
