#include "host/associator/config.h"

#include <cmath>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "host/core/error.h"
#include "host/io/json_fields.h"
#include "host/io/number_text.h"

namespace odam::associator {

namespace {

// A value as read from either syntax: a scalar's text, or a list of scalars' texts.
struct RawValue {
  bool list = false;
  std::vector<std::string> items;  // one item for a scalar
};

const char* const kKeys[] = {"descriptor_dim",  "keypoint_encoder",    "GNN_layers",
                             "self_GNN_layers", "sinkhorn_iterations", "match_threshold"};

bool is_key(const std::string& k) {
  for (const char* key : kKeys)
    if (k == key) return true;
  return false;
}

std::string trim(std::string_view s) {
  const size_t b = s.find_first_not_of(" \t\r"), e = s.find_last_not_of(" \t\r");
  return b == std::string_view::npos ? std::string() : std::string(s.substr(b, e - b + 1));
}

std::string unquote(const std::string& s) {
  if (s.size() >= 2 && (s.front() == '\'' || s.front() == '"') && s.back() == s.front())
    return s.substr(1, s.size() - 2);
  return s;
}

// Drops a comment: '#' at the start or after a blank, outside quotes.
std::string strip_comment(const std::string& line) {
  char quote = 0;
  for (size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quote) {
      if (c == quote) quote = 0;
    } else if (c == '\'' || c == '"') {
      quote = c;
    } else if (c == '#' && (i == 0 || line[i - 1] == ' ' || line[i - 1] == '\t')) {
      return line.substr(0, i);
    }
  }
  return line;
}

RawValue yaml_value(const std::string& text, const std::string& where) {
  RawValue v;
  if (text.front() != '[') {
    v.items.push_back(unquote(text));
    return v;
  }
  if (text.back() != ']') throw Error(where + ": unterminated flow list '" + text + "'");
  v.list = true;
  std::stringstream inner(text.substr(1, text.size() - 2));
  for (std::string item; std::getline(inner, item, ',');) {
    item = trim(item);
    if (item.empty()) throw Error(where + ": empty item in list '" + text + "'");
    v.items.push_back(unquote(item));
  }
  return v;
}

std::map<std::string, RawValue> scan_yaml(std::string_view text, const std::string& origin) {
  std::vector<std::string> lines;
  std::stringstream in{std::string(text)};
  for (std::string line; std::getline(in, line);) lines.push_back(strip_comment(line));
  std::map<std::string, RawValue> found;
  for (size_t i = 0; i < lines.size(); ++i) {
    const std::string t = trim(lines[i]);
    if (t.empty() || t[0] == '-') continue;
    const size_t colon = t.find(':');
    if (colon == std::string::npos) continue;
    const std::string key = unquote(trim(t.substr(0, colon)));
    if (!is_key(key)) continue;
    const std::string where = origin + ":" + std::to_string(i + 1) + ": " + key;
    const std::string rest = trim(t.substr(colon + 1));
    if (!rest.empty()) {
      found[key] = yaml_value(rest, where);
      continue;
    }
    // A block list: the following "- item" lines indented at least as much as the key.
    const size_t indent = lines[i].find_first_not_of(" \t");
    RawValue v{true, {}};
    for (; i + 1 < lines.size(); ++i) {
      const std::string next = trim(lines[i + 1]);
      if (next.empty()) continue;
      if (next[0] != '-' || lines[i + 1].find_first_not_of(" \t") < indent) break;
      v.items.push_back(unquote(trim(next.substr(1))));
    }
    if (v.items.empty()) throw Error(where + ": has no value");
    found[key] = v;
  }
  return found;
}

void scan_json(const nlohmann::json& node, std::map<std::string, RawValue>& found) {
  if (!node.is_object()) return;
  for (const auto& [k, v] : node.items()) {
    if (!is_key(k)) {
      scan_json(v, found);
      continue;
    }
    RawValue raw;
    raw.list = v.is_array();
    for (const auto& item : raw.list ? v : nlohmann::json::array({v}))
      raw.items.push_back(item.is_string() ? item.get<std::string>() : item.dump());
    found[k] = raw;
  }
}

double number(const std::string& s, const std::string& where) {
  const std::optional<double> v = io::parse_number(s);
  if (!v || !std::isfinite(*v)) throw Error(where + ": expected a number, got '" + s + "'");
  return *v;
}

uint32_t positive(const std::string& s, const std::string& where) {
  const double v = number(s, where);
  if (v < 1 || v != std::floor(v) || v > 1e6) throw Error(where + ": expected a positive integer, got '" + s + "'");
  return uint32_t(v);
}

}  // namespace

AssociatorConfig parse_config(std::string_view text, const std::string& origin) {
  std::map<std::string, RawValue> found;
  const std::string t = trim(text);
  if (!t.empty() && t[0] == '{') {
    scan_json(io::parse_json(t, origin), found);  // depth-checked: scan_json recurses
  } else {
    found = scan_yaml(text, origin);
  }
  AssociatorConfig c;
  for (const auto& [key, v] : found) {
    const std::string where = origin + ": " + key;
    const bool want_list = key == "keypoint_encoder" || key == "GNN_layers" || key == "self_GNN_layers";
    if (v.list != want_list) throw Error(where + (want_list ? ": expected a list" : ": expected a single value"));
    if (key == "descriptor_dim") c.descriptor_dim = positive(v.items[0], where);
    if (key == "sinkhorn_iterations") c.sinkhorn_iterations = positive(v.items[0], where);
    if (key == "match_threshold") c.match_threshold = float(number(v.items[0], where));
    if (key == "keypoint_encoder") {
      c.keypoint_encoder.clear();
      for (const auto& item : v.items) c.keypoint_encoder.push_back(positive(item, where));
    }
    if (key == "GNN_layers" || key == "self_GNN_layers") {
      auto& names = key == "GNN_layers" ? c.gnn_layers : c.self_gnn_layers;
      names = v.items;
      for (const auto& n : names) {
        const bool ok = n == "self" || (n == "cross" && key == "GNN_layers");
        if (!ok)
          throw Error(where + ": unknown layer '" + n + "' (expected self" +
                      (key == "GNN_layers" ? " or cross)" : ")"));
      }
    }
  }
  if (c.sinkhorn_iterations > kMaxSinkhornIterations)
    throw Error(origin + ": sinkhorn_iterations " + std::to_string(c.sinkhorn_iterations) + " is more than " +
                std::to_string(kMaxSinkhornIterations) + " (the released config uses 100)");
  if (c.descriptor_dim % 4 != 0 || c.descriptor_dim / 4 > 128)
    throw Error(origin + ": descriptor_dim " + std::to_string(c.descriptor_dim) +
                " must be a multiple of 4 heads, at most 512");
  return c;
}

AssociatorConfig read_config(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw Error(path.string() + ": cannot open the associator config");
  std::stringstream s;
  s << in.rdbuf();
  return parse_config(s.str(), path.string());
}

}  // namespace odam::associator
