// The strict number reading every text format and the command line share.
#include <gtest/gtest.h>

#include <cmath>

#include "host/io/number_text.h"

namespace odam::io {
namespace {

TEST(NumberText, WholeDecimalWordsOnly) {
  EXPECT_EQ(parse_number("1.5"), 1.5);
  EXPECT_EQ(parse_number("+2"), 2.0);
  EXPECT_EQ(parse_number("-3e2"), -300.0);
  EXPECT_EQ(parse_number(".25"), 0.25);
  EXPECT_EQ(parse_number("-inf"), -INFINITY);  // ScanNet's lost poses
  EXPECT_TRUE(std::isnan(parse_number("nan").value()));
  for (const char* bad : {"", "+", "-", "+-1", "1.5x", " 1", "1 ", "0x10", "1e999", "1,5", "e3"})
    EXPECT_FALSE(parse_number(bad).has_value()) << "'" << bad << "'";
}

}  // namespace
}  // namespace odam::io
