#include "host/io/scene_list.h"

#include <algorithm>
#include <cctype>
#include <optional>
#include <set>
#include <stdexcept>

#include "host/core/error.h"
#include "host/io/file.h"
#include "host/io/number_text.h"

namespace odam::io {

namespace {

bool valid_id(const std::string& id) {
  return !id.empty() && id.size() <= 200 &&
         std::all_of(id.begin(), id.end(), [](unsigned char c) { return std::isalnum(c) || c == '_' || c == '-'; });
}

std::string trimmed(const std::string& s) {
  const auto first = s.find_first_not_of(" \t\r");
  if (first == std::string::npos) return "";
  return s.substr(first, s.find_last_not_of(" \t\r") - first + 1);
}

}  // namespace

std::vector<std::string> read_scene_list(const std::filesystem::path& path) {
  // Ids of at most 200 characters: a list of kMaxScenes of them is under 21 MB.
  if (std::error_code ec; std::filesystem::file_size(path, ec) > (kMaxScenes + 1) * 202 && !ec)
    throw Error(path.string() + ": larger than a list of " + std::to_string(kMaxScenes) + " scene ids can be");
  const std::vector<uint8_t> bytes = read_file(path);
  std::vector<std::string> scenes;
  std::set<std::string> seen;
  size_t line = 0;
  for (size_t at = 0; at < bytes.size();) {
    size_t end = at;
    while (end < bytes.size() && bytes[end] != '\n') ++end;
    ++line;
    const std::string id = trimmed(std::string(bytes.begin() + long(at), bytes.begin() + long(end)));
    at = end + 1;
    if (id.empty() || id[0] == '#') continue;
    const std::string where = path.string() + ":" + std::to_string(line) + ": ";
    if (!valid_id(id))
      throw Error(where + "expected a scene id of letters, digits, '_' and '-' (at most 200), got '" +
                  id.substr(0, 60) + "'");
    if (!seen.insert(id).second) throw Error(where + "scene '" + id + "' is listed twice");
    if (scenes.size() == kMaxScenes)
      throw Error(path.string() + ": more than " + std::to_string(kMaxScenes) + " scenes");
    scenes.push_back(id);
  }
  if (scenes.empty()) throw Error(path.string() + ": no scene ids (expected one per line, as scannetv2_val.txt)");
  return scenes;
}

Shard parse_shard(const std::string& spec) {
  const auto slash = spec.find('/');
  const auto k = slash == std::string::npos ? std::nullopt : parse_number(spec.substr(0, slash));
  const auto n = slash == std::string::npos ? std::nullopt : parse_number(spec.substr(slash + 1));
  const auto whole = [](const std::optional<double>& x) {
    return x && *x >= 1 && *x <= double(kMaxScenes) && *x == size_t(*x);
  };
  if (!whole(k) || !whole(n) || *k > *n)
    throw std::invalid_argument("--shard expects K/N with 1 <= K <= N (the K-th of N parts), got '" + spec + "'");
  return {size_t(*k), size_t(*n)};
}

std::vector<std::string> shard_of(const std::vector<std::string>& scenes, const Shard& shard) {
  std::vector<std::string> part;
  for (size_t i = shard.k - 1; i < scenes.size(); i += shard.n) part.push_back(scenes[i]);
  return part;
}

}  // namespace odam::io
