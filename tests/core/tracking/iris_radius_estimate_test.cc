#include "tracking/iris_radius_estimate.h"

#include <gtest/gtest.h>

namespace gazelab {
namespace {

IrisRadiusProbe read(std::initializer_list<double> radii) {
  IrisRadiusProbe p;
  p.radii = radii;
  return p;
}

// Until the readings are in the eyes are fitted at the human average; then at the readings'
// median, which stops taking readings at the limit and then stands.
TEST(IrisRadiusEstimate, TheAverageUntilEnoughReadingsThenTheirMedian) {
  IrisRadiusEstimateOptions o;
  o.min_readings = 5;
  o.max_readings = 9;
  o.interval_s = 0.1;
  IrisRadiusEstimate iris(0.006, o);
  TimestampNs t = fromSeconds(1.0);
  ASSERT_TRUE(iris.probe(t));
  iris.add(read({0.0052, 0.0054}), t);
  t += fromSeconds(0.1);
  iris.add(read({0.0070, 0.0053}), t);
  EXPECT_DOUBLE_EQ(iris.radius(t), 0.006) << "four readings are not enough";
  t += fromSeconds(0.1);
  iris.add(read({0.0055}), t);
  EXPECT_DOUBLE_EQ(iris.radius(t), 0.0054);  // the median of 5.2 5.3 5.4 5.5 7.0
  EXPECT_FALSE(iris.probe(t + fromSeconds(0.05))) << "a reading at most every 0.1 s";
  t += fromSeconds(0.1);
  ASSERT_TRUE(iris.probe(t));
  iris.add(read({0.0060, 0.0061, 0.0062, 0.0063, 0.0064}), t);  // four of them fit under the limit
  EXPECT_EQ(iris.readings(), 9);
  EXPECT_DOUBLE_EQ(iris.radius(t), 0.0060);
  EXPECT_FALSE(iris.probe(t + fromSeconds(1.0))) << "the limit reached: the median stands";
}

// Someone else may sit down: without eyes for reset_s the readings are dropped.
TEST(IrisRadiusEstimate, DroppedWhenNoEyesAreSeenForAWhile) {
  IrisRadiusEstimateOptions o;
  o.min_readings = 2;
  IrisRadiusEstimate iris(0.006, o);
  iris.add(read({0.0052, 0.0054}), fromSeconds(1.0));
  iris.eyesSeen(fromSeconds(5.0));
  EXPECT_DOUBLE_EQ(iris.radius(fromSeconds(9.9)), 0.0054);  // the upper median of two
  EXPECT_DOUBLE_EQ(iris.radius(fromSeconds(10.1)), 0.006);
  EXPECT_EQ(iris.readings(), 0);
  ASSERT_TRUE(iris.probe(fromSeconds(10.2)));
}

TEST(IrisRadiusEstimate, TakesNoReadingsWhenOff) {
  IrisRadiusEstimateOptions o;
  o.enabled = false;
  IrisRadiusEstimate iris(0.006, o);
  EXPECT_FALSE(iris.probe(fromSeconds(1.0)));
  EXPECT_DOUBLE_EQ(iris.radius(fromSeconds(1.0)), 0.006);
}

}  // namespace
}  // namespace gazelab
