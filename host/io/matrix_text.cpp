#include "host/io/matrix_text.h"

#include <Eigen/LU>
#include <fstream>

#include "host/core/error.h"
#include "host/io/number_text.h"

namespace odam::io {

std::vector<double> parse_numbers(std::string_view text, const std::string& file, size_t line) {
  std::vector<double> out;
  size_t i = 0;
  while (true) {
    while (i < text.size() && (text[i] == ' ' || text[i] == '\t' || text[i] == '\r')) ++i;
    if (i == text.size()) return out;
    size_t end = i;
    while (end < text.size() && text[end] != ' ' && text[end] != '\t' && text[end] != '\r') ++end;
    const std::string_view word = text.substr(i, end - i);
    const std::optional<double> v = parse_number(word);
    if (!v) throw Error(file + ": line " + std::to_string(line) + ": '" + std::string(word) + "' is not a number");
    out.push_back(*v);
    i = end;
  }
}

std::vector<double> read_numbers(const std::filesystem::path& path, const std::string& what) {
  std::ifstream in(path);
  if (!in) throw Error(path.string() + ": cannot open the " + what);
  std::vector<double> v;
  std::string text;
  for (size_t line = 1; std::getline(in, text); ++line)
    for (const double x : parse_numbers(text, path.string(), line)) v.push_back(x);
  return v;
}

Eigen::Matrix4d read_matrix_rows(const std::filesystem::path& path) {
  const std::string file = path.string();
  std::ifstream in(path);
  if (!in) throw Error(file + ": cannot open (expected a 4x4 matrix, 4 lines of 4 numbers)");
  Eigen::Matrix4d m;
  int rows = 0;
  std::string text;
  for (size_t line = 1; std::getline(in, text); ++line) {
    const std::vector<double> v = parse_numbers(text, file, line);
    if (v.empty()) continue;
    if (rows == 4) throw Error(file + ": line " + std::to_string(line) + ": more than 4 rows (expected a 4x4 matrix)");
    if (v.size() != 4)
      throw Error(file + ": line " + std::to_string(line) + ": " + std::to_string(v.size()) +
                  " numbers, expected 4 (a row of a 4x4 matrix)");
    for (int c = 0; c < 4; ++c) m(rows, c) = v[size_t(c)];
    ++rows;
  }
  if (rows != 4) throw Error(file + ": " + std::to_string(rows) + " rows, expected 4 (a 4x4 matrix)");
  return m;
}

bool is_rigid(const Eigen::Matrix4d& m) {
  constexpr double kTolerance = 1e-3;  // poses are stored in float precision, often rounded
  if (!m.allFinite() || (m.row(3) - Eigen::RowVector4d(0, 0, 0, 1)).cwiseAbs().maxCoeff() > kTolerance) return false;
  const Eigen::Matrix3d r = m.block<3, 3>(0, 0);
  return (r.transpose() * r - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() < kTolerance && r.determinant() > 0;
}

}  // namespace odam::io
