// Peak, arrival and impulse of a gauge history, against hand-computed answers.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "diagnostics/gauge_summary.hpp"

namespace undex {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

TEST(GaugeSummary, PeakArrivalAndImpulseOfAPulse) {
  // Ambient 100, peak 1100 at t = 4: threshold 100 + 0.1 (1100 − 100) = 200, crossed
  // between t = 2 (100) and t = 3 (300): arrival 2 + (200 − 100)/(300 − 100) = 2.5.
  // Impulse of p − 100 = [0, 0, 200, 1000, 600, 0, 0] by trapezoids of width 1:
  // 0 + 100 + 600 + 800 + 300 + 0 = 1800.
  const std::vector<double> t{1, 2, 3, 4, 5, 6, 7};
  const std::vector<double> p{100, 100, 300, 1100, 700, 100, 100};
  const GaugeSummary s = summarizeGauge(t, p);
  EXPECT_EQ(s.ambient, 100.0);
  EXPECT_EQ(s.peak, 1100.0);
  EXPECT_EQ(s.peakTime, 4.0);
  EXPECT_DOUBLE_EQ(s.arrivalTime, 2.5);
  EXPECT_DOUBLE_EQ(s.impulse, 1800.0);
  // Another fraction: threshold 100 + 0.5 · 1000 = 600, between t = 3 (300) and 4 (1100).
  EXPECT_DOUBLE_EQ(summarizeGauge(t, p, 0.5).arrivalTime, 3.0 + 300.0 / 800.0);
}

TEST(GaugeSummary, SamplesWithoutFluidAreSkipped) {
  // Ambient is the first finite sample (100 at t = 1). The arrival interpolates across
  // the gap at t = 3, from t = 2 (100) to t = 4 (1100): 2 + 100/1000 · 2 = 2.2. Only the
  // pair (4, 5) has both ends finite and above ambient: (1000 + 0)/2 · 1 = 500.
  const std::vector<double> t{0, 1, 2, 3, 4, 5};
  const std::vector<double> p{kNaN, 100, 100, kNaN, 1100, 100};
  const GaugeSummary s = summarizeGauge(t, p);
  EXPECT_EQ(s.ambient, 100.0);
  EXPECT_EQ(s.peak, 1100.0);
  EXPECT_EQ(s.peakTime, 4.0);
  EXPECT_DOUBLE_EQ(s.arrivalTime, 2.2);
  EXPECT_DOUBLE_EQ(s.impulse, 500.0);
}

TEST(GaugeSummary, UnevenStepsNegativePhaseAndTies) {
  // p − p_a = [0, 50, 50, −20] over steps 0.5, 1.5, 2: 12.5 + 75 + 30 = 117.5. The peak
  // is reached twice; its time is the first. Threshold 105, between t = 0 and 0.5.
  const std::vector<double> t{0.0, 0.5, 2.0, 4.0};
  const std::vector<double> p{100, 150, 150, 80};
  const GaugeSummary s = summarizeGauge(t, p);
  EXPECT_EQ(s.peakTime, 0.5);
  EXPECT_DOUBLE_EQ(s.arrivalTime, 0.05);
  EXPECT_DOUBLE_EQ(s.impulse, 117.5);
}

TEST(GaugeSummary, NoSignalHasNoArrival) {
  const std::vector<double> t{0, 1, 2};
  const GaugeSummary flat = summarizeGauge(t, std::vector<double>{5, 5, 5});
  EXPECT_EQ(flat.peak, 5.0);
  EXPECT_EQ(flat.peakTime, 0.0);
  EXPECT_TRUE(std::isnan(flat.arrivalTime));
  EXPECT_EQ(flat.impulse, 0.0);
  const GaugeSummary falling = summarizeGauge(t, std::vector<double>{5, 4, 3});
  EXPECT_EQ(falling.peak, 5.0);
  EXPECT_TRUE(std::isnan(falling.arrivalTime));
  EXPECT_DOUBLE_EQ(falling.impulse, -0.5 - 1.5);
  const GaugeSummary none = summarizeGauge(t, std::vector<double>{kNaN, kNaN, kNaN});
  EXPECT_TRUE(std::isnan(none.ambient));
  EXPECT_TRUE(std::isnan(none.peak));
  EXPECT_TRUE(std::isnan(none.peakTime));
  EXPECT_TRUE(std::isnan(none.arrivalTime));
  EXPECT_TRUE(std::isnan(none.impulse));
  EXPECT_TRUE(std::isnan(summarizeGauge({}, {}).peak));
}

}  // namespace
}  // namespace undex
