#include <algorithm>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "host/io/number_text.h"
#include "tools/odam/cli.h"

namespace odam::cli {

std::string Args::get(const std::string& k, const std::string& fallback) const {
  auto it = options.find(k);
  return it == options.end() ? fallback : it->second;
}

int Args::get_int(const std::string& k, int fallback) const {
  if (!has(k)) return fallback;
  const std::string& v = options.at(k);
  size_t used = 0;
  int n = 0;
  try {
    n = std::stoi(v, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != v.size() || v.empty()) throw std::invalid_argument("--" + k + " expects an integer, got '" + v + "'");
  return n;
}

uint32_t Args::get_positive(const std::string& k, uint32_t fallback) const {
  const int v = get_int(k, int(fallback));
  if (v < 1) throw std::invalid_argument("--" + k + " expects a positive integer");
  return uint32_t(v);
}

int Args::get_int_in(const std::string& k, int fallback, int lo, int hi) const {
  if (!has(k)) return fallback;
  const int v = get_int(k, fallback);
  if (v < lo || v > hi)
    throw std::invalid_argument("--" + k + " expects an integer from " + std::to_string(lo) + " to " +
                                std::to_string(hi) + ", got " + std::to_string(v));
  return v;
}

double Args::get_real(const std::string& k, double fallback, double lo, double hi, const char* range) const {
  if (!has(k)) return fallback;
  const std::string& v = options.at(k);
  const std::optional<double> x = io::parse_number(v);
  if (!x || !(*x >= lo && *x <= hi)) throw std::invalid_argument("--" + k + " expects " + range + ", got '" + v + "'");
  return *x;
}

std::vector<std::string> comma_list(const std::string& value) {
  std::vector<std::string> items;
  for (size_t start = 0;;) {
    const size_t comma = value.find(',', start);
    items.push_back(value.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    if (comma == std::string::npos) return items;
    start = comma + 1;
  }
}

std::string first_of(const std::vector<std::string>& names) {
  return names.size() > 1 ? names[0] + ", ..." : names.empty() ? "" : names[0];
}

Args parse(const std::vector<std::string>& argv, const std::vector<std::string>& flags,
           const std::vector<std::string>& valued) {
  Args a;
  auto known = [](const std::vector<std::string>& set, const std::string& k) {
    return std::find(set.begin(), set.end(), k) != set.end();
  };
  for (size_t i = 0; i < argv.size(); ++i) {
    const std::string& s = argv[i];
    if (s.rfind("--", 0) != 0 || s.size() == 2) {
      a.positional.push_back(s);
      continue;
    }
    std::string key = s.substr(2), value;
    const auto eq = key.find('=');
    const bool inline_value = eq != std::string::npos;
    if (inline_value) {
      value = key.substr(eq + 1);
      key = key.substr(0, eq);
    }
    if (known(flags, key) && !inline_value) {
      a.options[key] = "1";
    } else if (known(valued, key)) {
      if (!inline_value) {
        if (i + 1 >= argv.size()) throw std::invalid_argument("--" + key + " expects a value");
        value = argv[++i];
      }
      a.options[key] = value;
    } else {
      throw std::invalid_argument("unknown option --" + key + " (see --help)");
    }
  }
  return a;
}

}  // namespace odam::cli
