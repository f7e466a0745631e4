// Association matching accuracy on a constructed assignment.
#include "host/eval/association.h"

#include <gtest/gtest.h>

#include <vector>

namespace odam::eval {
namespace {

TEST(Association, FractionOfDetectionsOnTheirInstancesTrack) {
  const std::vector<AssignedDetection> d = {
      {1, 10},          {1, 10}, {1, 11},  // track 1 is instance 10: 2 right
      {2, 11},          {2, 11},           // track 2 is instance 11 as well: 2 right
      {3, 13},          {3, 12},           // a tie goes to the smaller id, 12: 1 right
      {2, kNoInstance},                    // spurious: not counted
  };
  const AssociationScore s = association_accuracy(d);
  EXPECT_EQ(s.correct, 5);
  EXPECT_EQ(s.counted, 7);
  EXPECT_DOUBLE_EQ(s.accuracy(), 5.0 / 7);
  EXPECT_EQ(s.track_instance, (std::map<int, int>{{1, 10}, {2, 11}, {3, 12}}));
}

TEST(Association, UnassignedDetectionsAreWrong) {
  const std::vector<AssignedDetection> d = {{0, 4}, {0, 4}, {-1, 4}, {-1, 5}};
  const AssociationScore s = association_accuracy(d);
  EXPECT_EQ(s.correct, 2);
  EXPECT_EQ(s.counted, 4);
  EXPECT_DOUBLE_EQ(s.accuracy(), 0.5);
}

TEST(Association, PerfectAndEmpty) {
  EXPECT_EQ(association_accuracy(std::vector<AssignedDetection>{{7, 1}, {8, 2}, {7, 1}}).accuracy(), 1.0);
  EXPECT_EQ(association_accuracy({}).accuracy(), 0.0);
}

}  // namespace
}  // namespace odam::eval
