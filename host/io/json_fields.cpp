#include "host/io/json_fields.h"

#include "host/core/error.h"
#include "host/core/limits.h"
#include "host/io/file.h"

namespace odam::io {

using nlohmann::json;

namespace {

// The deepest nesting of arrays and objects, counted outside strings, stopping early once it
// passes kMaxJsonDepth. Malformed text is left to the parser.
bool nests_too_deep(std::string_view text) {
  int depth = 0;
  bool in_string = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      if (c == '\\')
        ++i;
      else if (c == '"')
        in_string = false;
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > kMaxJsonDepth) return true;
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
  return false;
}

template <class Json>
Json parse_checked(std::string_view text, const std::string& what) {
  if (nests_too_deep(text)) throw Error(what + ": JSON nests deeper than " + std::to_string(kMaxJsonDepth) + " levels");
  try {
    return Json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    // Drop nlohmann's "[json.exception.parse_error.101] " prefix.
    const std::string why = e.what();
    const auto cut = why.find("] ");
    throw Error(what + ": not valid JSON: " + (cut == std::string::npos ? why : why.substr(cut + 2)));
  }
}

}  // namespace

json parse_json(std::string_view text, const std::string& what) { return parse_checked<json>(text, what); }

nlohmann::ordered_json parse_ordered_json(std::string_view text, const std::string& what) {
  return parse_checked<nlohmann::ordered_json>(text, what);
}

json parse_json_file(const std::filesystem::path& path) {
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (!ec && size > kMaxJsonBytes)
    throw Error(path.string() + ": " + std::to_string(size >> 20) + " MiB, more than the limit of " +
                std::to_string(kMaxJsonBytes >> 20) + " MiB for a JSON input (parsed, it would take ten times that)");
  const auto bytes = read_file(path);
  return parse_json({reinterpret_cast<const char*>(bytes.data()), bytes.size()}, path.string());
}

JsonWhere JsonWhere::operator/(const std::string& member) const {
  return {file, key.empty() ? member : key + "." + member};
}

JsonWhere JsonWhere::operator[](size_t index) const { return {file, key + "[" + std::to_string(index) + "]"}; }

void JsonWhere::fail(const std::string& what) const {
  throw Error(file + ": " + (key.empty() ? "" : key + ": ") + what);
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

double json_angle(const json& v, const JsonWhere& w) {
  const double a = json_number(v, w);
  if (std::abs(a) > kMaxAngle) w.fail("expected an angle within +-1000 rad, got " + v.dump());
  return a;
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
