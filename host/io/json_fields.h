#pragma once
// Typed access to the members of a parsed JSON file, for the readers under io/. Every failure
// throws Error as one line naming the file and the key path, e.g.
// "dets.json: frames[3].detections[0].box: expected 4 numbers".
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

namespace odam::io {

// Deep enough for every file odam reads; bounded because nlohmann's dump() and a reader's own
// walk recurse once per level, so a hostile file 100,000 levels deep would overflow the stack.
inline constexpr int kMaxJsonDepth = 100;
// The largest JSON file read: the longest ScanNet scene's detections take about 30 MB.
inline constexpr std::uintmax_t kMaxJsonBytes = std::uintmax_t(256) << 20;

// `text` parsed, after checking that its arrays and objects nest at most kMaxJsonDepth deep;
// "<what>: not valid JSON: <why>" or "<what>: JSON nests deeper than 100 levels" otherwise
// (a number out of double range is invalid JSON too).
nlohmann::json parse_json(std::string_view text, const std::string& what);
// The same, keeping the order of object members.
nlohmann::ordered_json parse_ordered_json(std::string_view text, const std::string& what);
// The whole file parsed by parse_json, `what` being the file's path.
nlohmann::json parse_json_file(const std::filesystem::path& path);

// Where a value sits: the file and the key path to it ("" for the top level).
struct JsonWhere {
  std::string file;
  std::string key;

  JsonWhere operator/(const std::string& member) const;  // key.member
  JsonWhere operator[](size_t index) const;              // key[index]
  [[noreturn]] void fail(const std::string& what) const;
};

const nlohmann::json& json_object(const nlohmann::json& v, const JsonWhere& w);
const nlohmann::json& json_array(const nlohmann::json& v, const JsonWhere& w);
// The member `key` of the object v; "missing \"key\"" when absent.
const nlohmann::json& json_member(const nlohmann::json& v, const std::string& key, const JsonWhere& w);
// The member `key`, or nullptr when v has none.
const nlohmann::json* json_optional(const nlohmann::json& v, const std::string& key);

double json_number(const nlohmann::json& v, const JsonWhere& w);  // finite
double json_angle(const nlohmann::json& v, const JsonWhere& w);   // finite, within +-kMaxAngle rad
std::int64_t json_integer(const nlohmann::json& v, const JsonWhere& w);
std::string json_text(const nlohmann::json& v, const JsonWhere& w);

// Exactly N finite numbers; "expected N numbers" otherwise.
template <size_t N>
std::array<double, N> json_numbers(const nlohmann::json& v, const JsonWhere& w) {
  if (!v.is_array() || v.size() != N) w.fail("expected " + std::to_string(N) + " numbers");
  std::array<double, N> out{};
  for (size_t i = 0; i < N; ++i) {
    if (!v[i].is_number()) w.fail("expected " + std::to_string(N) + " numbers");
    out[i] = v[i].get<double>();
    if (!std::isfinite(out[i])) w.fail("expected " + std::to_string(N) + " finite numbers");
  }
  return out;
}

// json_numbers, each at most `bound` in magnitude (the ranges of core/limits.h), else the field's
// "expected N numbers within +-bound unit".
template <size_t N>
std::array<double, N> json_bounded(const nlohmann::json& v, const JsonWhere& w, double bound, const char* unit) {
  const std::array<double, N> out = json_numbers<N>(v, w);
  for (const double x : out)
    if (std::abs(x) > bound) {
      char range[64];
      std::snprintf(range, sizeof range, "within +-%g %s", bound, unit);
      w.fail("expected " + std::to_string(N) + " numbers " + range + ", got " + v.dump());
    }
  return out;
}

}  // namespace odam::io
