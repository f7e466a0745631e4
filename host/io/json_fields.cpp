#include "host/io/json_fields.h"

#include "host/io/file.h"
#include "runtime/error.h"

namespace odam::io {

using nlohmann::json;

json parse_json_file(const std::filesystem::path& path) {
  const auto bytes = read_file(path);
  try {
    return json::parse(bytes.begin(), bytes.end());
  } catch (const json::parse_error& e) {
    // Drop nlohmann's "[json.exception.parse_error.101] " prefix.
    const std::string what = e.what();
    const auto cut = what.find("] ");
    throw rt::Error(path.string() + ": not valid JSON: " + (cut == std::string::npos ? what : what.substr(cut + 2)));
  }
}

JsonWhere JsonWhere::operator/(const std::string& member) const {
  return {file, key.empty() ? member : key + "." + member};
}

JsonWhere JsonWhere::operator[](size_t index) const { return {file, key + "[" + std::to_string(index) + "]"}; }

void JsonWhere::fail(const std::string& what) const {
  throw rt::Error(file + ": " + (key.empty() ? "" : key + ": ") + what);
}

const json& json_object(const json& v, const JsonWhere& w) {
  if (!v.is_object()) w.fail("expected an object");
  return v;
}

const json& json_array(const json& v, const JsonWhere& w) {
  if (!v.is_array()) w.fail("expected an array");
  return v;
}

const json& json_member(const json& v, const std::string& key, const JsonWhere& w) {
  const auto it = json_object(v, w).find(key);
  if (it == v.end()) w.fail("missing \"" + key + "\"");
  return *it;
}

const json* json_optional(const json& v, const std::string& key) {
  if (!v.is_object()) return nullptr;
  const auto it = v.find(key);
  return it == v.end() ? nullptr : &*it;
}

double json_number(const json& v, const JsonWhere& w) {
  if (!v.is_number()) w.fail("expected a number");
  const double d = v.get<double>();
  if (!std::isfinite(d)) w.fail("expected a finite number");
  return d;
}

std::int64_t json_integer(const json& v, const JsonWhere& w) {
  if (!v.is_number_integer()) w.fail("expected an integer");
  return v.get<std::int64_t>();
}

std::string json_text(const json& v, const JsonWhere& w) {
  if (!v.is_string()) w.fail("expected a string");
  return v.get<std::string>();
}

}  // namespace odam::io
