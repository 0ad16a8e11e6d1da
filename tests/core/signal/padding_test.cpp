#include "core/signal/padding.h"

#include <gtest/gtest.h>

#include "core/error.h"

namespace kinesim::signal {
namespace {

TEST(Padding, ReflectsAndNegatesAboutBothEnds) {
  const std::vector<double> x = {1, 2, 4, 7, 11};
  const std::vector<double> s = padSignal(x, 2);
  // before: 2*1 - 4, 2*1 - 2; after: 2*11 - 7, 2*11 - 4.
  const std::vector<double> expected = {-2, 0, 1, 2, 4, 7, 11, 15, 18};
  EXPECT_EQ(s, expected);
}

TEST(Padding, KeepsAStraightLineStraight) {
  std::vector<double> x;
  for (int i = 0; i < 6; ++i) x.push_back(0.5 + 0.25 * i);
  const std::vector<double> s = padSignal(x, 3);
  ASSERT_EQ(s.size(), 12u);
  for (int i = 0; i < 12; ++i) EXPECT_DOUBLE_EQ(s[i], 0.5 + 0.25 * (i - 3)) << i;
}

TEST(Padding, ZeroPadCopies) {
  const std::vector<double> x = {3, 1};
  EXPECT_EQ(padSignal(x, 0), x);
}

TEST(Padding, PadLongerThanTheSignalGrowsInRounds) {
  // A line stays a line however many rounds it takes.
  const std::vector<double> x = {0, 1, 2};
  const std::vector<double> s = padSignal(x, 7);
  ASSERT_EQ(s.size(), 17u);
  for (int i = 0; i < 17; ++i) EXPECT_DOUBLE_EQ(s[i], i - 7.0) << i;
}

TEST(Padding, RejectsWhatCannotBeReflected) {
  EXPECT_THROW(padSignal(std::vector<double>{1}, 1), Error);
  EXPECT_THROW(padSignal(std::vector<double>{1, 2}, -1), Error);
}

}  // namespace
}  // namespace kinesim::signal
