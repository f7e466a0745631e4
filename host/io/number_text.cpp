#include "host/io/number_text.h"

#include <charconv>
#include <system_error>

namespace odam::io {

std::optional<double> parse_number(std::string_view word) {
  // from_chars takes no leading '+', which some writers emit; "+-1" stays refused.
  if (!word.empty() && word.front() == '+') {
    word.remove_prefix(1);
    if (!word.empty() && word.front() == '-') return std::nullopt;
  }
  double v = 0;
  const auto [ptr, ec] = std::from_chars(word.data(), word.data() + word.size(), v);
  if (word.empty() || ec != std::errc() || ptr != word.data() + word.size()) return std::nullopt;
  return v;
}

}  // namespace odam::io
