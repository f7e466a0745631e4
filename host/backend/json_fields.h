#pragma once
// Reading the back-end's JSON inputs (OBS.json, the scale prior) with one-line errors that name
// the file and the key: "obs.json: objects[2].observations[7].box: expected 4 numbers".
#include <Eigen/Core>
#include <array>
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

namespace odam::backend::json_fields {

using nlohmann::json;

// Where a value sits in a file, for error messages.
struct Where {
  std::string file, key;
  Where operator/(const std::string& k) const { return {file, key.empty() ? k : key + "." + k}; }
  Where operator[](size_t i) const { return {file, key + "[" + std::to_string(i) + "]"}; }
  // Throws rt::Error "file: key: what".
  [[noreturn]] void fail(const std::string& what) const;
};

// The file parsed; rt::Error naming it when it cannot be read or is not JSON.
json parse_file(const std::filesystem::path& path);

const json& member(const json& object, const std::string& key, const Where& w);  // w: the object
const json* optional_member(const json& object, const std::string& key, const Where& w);
double number(const json& v, const Where& w);  // finite
std::string text(const json& v, const Where& w);
int64_t integer(const json& v, const Where& w);
const json& array(const json& v, const Where& w);

// rows x cols finite numbers as nested arrays ([[...], ...]), or a flat array for one row.
Eigen::MatrixXd matrix(const json& v, int rows, int cols, const Where& w);

template <size_t N>
std::array<double, N> numbers(const json& v, const Where& w) {
  const Eigen::MatrixXd m = matrix(v, 1, int(N), w);
  std::array<double, N> a{};
  for (size_t i = 0; i < N; ++i) a[i] = m(0, Eigen::Index(i));
  return a;
}

}  // namespace odam::backend::json_fields
