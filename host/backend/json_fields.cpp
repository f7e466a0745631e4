#include "host/backend/json_fields.h"

#include <cmath>

#include "host/io/file.h"
#include "runtime/error.h"

namespace odam::backend::json_fields {

void Where::fail(const std::string& what) const {
  throw rt::Error(file + ": " + (key.empty() ? "" : key + ": ") + what);
}

json parse_file(const std::filesystem::path& path) {
  const auto bytes = io::read_file(path);
  try {
    return json::parse(bytes.begin(), bytes.end());
  } catch (const json::parse_error& e) {
    const std::string what = e.what();  // "[json.exception.parse_error.101] parse error at line ..."
    const auto cut = what.find("] ");
    throw rt::Error(path.string() + ": not valid JSON: " + (cut == std::string::npos ? what : what.substr(cut + 2)));
  }
}

const json& member(const json& object, const std::string& key, const Where& w) {
  const json* v = optional_member(object, key, w);
  if (!v) w.fail("missing \"" + key + "\"");
  return *v;
}

const json* optional_member(const json& object, const std::string& key, const Where& w) {
  if (!object.is_object()) w.fail("expected a JSON object");
  const auto it = object.find(key);
  return it == object.end() ? nullptr : &*it;
}

double number(const json& v, const Where& w) {
  if (!v.is_number()) w.fail("expected a number");
  const double d = v.get<double>();
  if (!std::isfinite(d)) w.fail("expected a finite number");
  return d;
}

std::string text(const json& v, const Where& w) {
  if (!v.is_string()) w.fail("expected a string");
  return v.get<std::string>();
}

int64_t integer(const json& v, const Where& w) {
  if (!v.is_number_integer()) w.fail("expected an integer");
  return v.get<int64_t>();
}

const json& array(const json& v, const Where& w) {
  if (!v.is_array()) w.fail("expected an array");
  return v;
}

Eigen::MatrixXd matrix(const json& v, int rows, int cols, const Where& w) {
  const std::string shape = rows == 1 ? std::to_string(cols) + " numbers"
                                      : "a " + std::to_string(rows) + "x" + std::to_string(cols) + " array of numbers";
  auto bad = [&] { w.fail("expected " + shape); };
  const bool flat = rows == 1 && v.is_array() && v.size() == size_t(cols) && (cols == 0 || !v[0].is_array());
  if (!flat && (!v.is_array() || v.size() != size_t(rows))) bad();
  Eigen::MatrixXd m(rows, cols);
  for (int r = 0; r < rows; ++r) {
    const json& row = flat ? v : v[size_t(r)];
    if (!row.is_array() || row.size() != size_t(cols)) bad();
    for (int c = 0; c < cols; ++c) {
      if (!row[size_t(c)].is_number()) bad();
      m(r, c) = row[size_t(c)].get<double>();
      if (!std::isfinite(m(r, c))) w.fail("expected " + shape + ", all finite");
    }
  }
  return m;
}

}  // namespace odam::backend::json_fields
