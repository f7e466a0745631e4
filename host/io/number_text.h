#pragma once
// The one strict reading of a number in text (matrix files, PLY, configs, the command line): the
// whole word must be a decimal number (an optional sign, digits, point, exponent; "inf" and
// "nan" as such), nothing before or after it.
#include <optional>
#include <string_view>

namespace odam::io {

std::optional<double> parse_number(std::string_view word);

}  // namespace odam::io
