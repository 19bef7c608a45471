// Moving average and Savitzky-Golay on known sequences, edges included.
#include <gtest/gtest.h>

#include "golden/filters.hpp"

using namespace mppi;

namespace {
ControlSeq column(std::initializer_list<double> v) {
  ControlSeq s(static_cast<int>(v.size()), 2);
  int i = 0;
  for (double x : v) {
    s(i, 0) = x;
    s(i, 1) = -2 * x;
    ++i;
  }
  return s;
}
}  // namespace

TEST(Filters, MovingAverageWindow3) {
  // Window 3 = offsets -1..+1; edges average 2 samples.
  const ControlSeq out = moving_average(column({1, 2, 3, 4, 10}), 3);
  EXPECT_DOUBLE_EQ(out(0, 0), 1.5);
  EXPECT_DOUBLE_EQ(out(1, 0), 2.0);
  EXPECT_DOUBLE_EQ(out(2, 0), 3.0);
  EXPECT_DOUBLE_EQ(out(3, 0), 17.0 / 3.0);
  EXPECT_DOUBLE_EQ(out(4, 0), 7.0);
  EXPECT_DOUBLE_EQ(out(4, 1), -14.0);
}

TEST(Filters, MovingAverageWindow10EvenOffsets) {
  // Window 10 = offsets -5..+4. On 0..15: t = 0 averages 0..4 (2.0), t = 7 averages 2..11 (6.5),
  // t = 15 averages 10..15 (12.5).
  ControlSeq s(16, 2);
  for (int t = 0; t < 16; ++t) s.row(t) << t, 1.0;
  const ControlSeq out = moving_average(s, 10);
  EXPECT_DOUBLE_EQ(out(0, 0), 2.0);
  EXPECT_DOUBLE_EQ(out(7, 0), 6.5);
  EXPECT_DOUBLE_EQ(out(15, 0), 12.5);
  for (int t = 0; t < 16; ++t) EXPECT_DOUBLE_EQ(out(t, 1), 1.0);  // constants pass unchanged
}

TEST(Filters, MovingAverageWindowLongerThanSequence) {
  const ControlSeq out = moving_average(column({1, 2, 3}), 10);
  for (int t = 0; t < 3; ++t) EXPECT_DOUBLE_EQ(out(t, 0), 2.0);
}

TEST(Filters, SavitzkyGolayPreservesQuadraticsInside) {
  ControlSeq s(9, 2);
  for (int t = 0; t < 9; ++t) s.row(t) << t * t - 3.0 * t, 4.0;
  const ControlSeq out = savitzky_golay5(s);
  for (int t = 2; t < 7; ++t) EXPECT_NEAR(out(t, 0), s(t, 0), 1e-12);
  for (int t = 0; t < 9; ++t) EXPECT_NEAR(out(t, 1), 4.0, 1e-12);
}

TEST(Filters, SavitzkyGolayEdgesReplicate) {
  // t = 0 sees (x0, x0, x0, x1, x2) = (1, 1, 1, 2, 3): (-3 + 12 + 17 + 24 - 9) / 35.
  const ControlSeq out = savitzky_golay5(column({1, 2, 3, 4, 5}));
  EXPECT_NEAR(out(0, 0), 41.0 / 35.0, 1e-15);
  // t = 4 sees (3, 4, 5, 5, 5): (-9 + 48 + 85 + 60 - 15) / 35.
  EXPECT_NEAR(out(4, 0), 169.0 / 35.0, 1e-15);
  EXPECT_NEAR(out(2, 0), 3.0, 1e-15);
}

TEST(Filters, SmoothDispatch) {
  Params p = profile("ci");
  const ControlSeq in = column({0, 0, 0, 8, 0, 0, 0, 0});
  p.smoothing = Smoothing::kNone;
  EXPECT_EQ(smooth(in, p), in);
  p.smoothing = Smoothing::kMovingAverage;
  p.smoothing_window = 3;
  EXPECT_EQ(smooth(in, p), moving_average(in, 3));
  p.smoothing = Smoothing::kSavitzkyGolay;
  EXPECT_EQ(smooth(in, p), savitzky_golay5(in));
}
