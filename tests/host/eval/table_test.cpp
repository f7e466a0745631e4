// The evaluation table prints the released protocol's precision above 100% as it is.
#include "host/eval/table.h"

#include <gtest/gtest.h>

namespace odam::eval {
namespace {

constexpr int kChair = 5;

TEST(Table, PrecisionAbove100PercentKeepsItsColumns) {
  Evaluation e;
  e.threshold = 0.25;
  // One prediction that took two overlapping chairs: P 200%, R 100%, F1 2*2/(1+2) = 133.3%.
  e.classes[kChair] = {2, 1, 2};
  e.average = e.classes[kChair];
  const std::string table = format_table(e, Protocol::Released);
  EXPECT_NE(table.find("\nchair       200.0  100.0  133.3      2      1      2\n"), std::string::npos) << table;
  EXPECT_NE(table.find("\naverage     200.0  100.0  133.3      2      1      2\n"), std::string::npos) << table;
  EXPECT_EQ(table.rfind("IoU > 0.25 (released protocol)\n", 0), 0u) << table;
}

TEST(Table, EndsWithTheFalsePositivesByKind) {
  Evaluation e;
  e.threshold = 0.5;
  e.false_positives = {3, 2, 1, 4};
  const std::string table = format_table(e, Protocol::Released);
  const std::string last =
      "predictions that took no box: 10 (3 duplicates, 2 mislocated, 1 of another class, 4 on nothing)\n";
  ASSERT_GE(table.size(), last.size());
  EXPECT_EQ(table.substr(table.size() - last.size()), last) << table;
}

}  // namespace
}  // namespace odam::eval
