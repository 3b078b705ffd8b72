// A gauge's summary (probes/probe_set.hpp) on hand-made series: the sustained crest keeps a
// crest that lasts and drops splash that crosses the gauge for a sample or two.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "probes/probe_set.hpp"

namespace landslide::probes {
namespace {

Series gauge_of(const std::vector<double>& eta, double interval) {
  Series s;
  s.gauge = true;
  s.interval = interval;
  for (std::size_t k = 0; k < eta.size(); ++k) s.t.push_back(static_cast<double>(k) * interval);
  s.values = eta;
  s.taken = static_cast<std::int64_t>(eta.size());
  return s;
}

// 5 ms samples, so the 25 ms window is 5 samples. A two-sample spike of 0.9 m over a 0.05 m
// surface: the median of any 5-sample window holds at most two spike samples, so 0.05 m. A
// crest of 0.2 m lasting 25 ms (5 samples) and one of 0.3 m lasting 15 ms (3 samples, more than
// half the window): the median keeps 0.3 m at the middle of the longer-than-half crest.
TEST(GaugeSummary, SustainedCrestDropsSplashAndKeepsTheWave) {
  const auto splash = gauge_of({0.05, 0.05, 0.05, 0.9, 0.9, 0.05, 0.05, 0.05}, 0.005);
  EXPECT_DOUBLE_EQ(sustained_crest(splash), 0.05);
  const auto summary = ProbeSet<2>::summarise(splash, 0.01);
  EXPECT_DOUBLE_EQ(summary.max_crest, 0.9);
  EXPECT_DOUBLE_EQ(summary.sustained_crest, 0.05);

  const auto wave = gauge_of({0.0, 0.0, 0.2, 0.2, 0.2, 0.2, 0.2, 0.0, 0.0, 0.3, 0.3, 0.3, 0.0, 0.0}, 0.005);
  EXPECT_DOUBLE_EQ(sustained_crest(wave), 0.3);
}

// At the ends the window shrinks and may hold an even count: the mean of the middle two, as
// numpy's median (the Python client's sustained_crest) takes it. NaN samples (no water at the
// gauge) are left out, and a gauge with none finite has no crest.
TEST(GaugeSummary, SustainedCrestAtTheEndsAndWithoutWater) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  // First sample's window: {0.4, 0.2, 0.1} → 0.2; second: {0.4, 0.2, 0.1, 0.0} → 0.15.
  EXPECT_DOUBLE_EQ(sustained_crest(gauge_of({0.4, 0.2, 0.1, 0.0, 0.0, 0.0}, 0.005)), 0.2);
  EXPECT_DOUBLE_EQ(sustained_crest(gauge_of({nan, 0.1, nan, 0.1, 0.1, nan, nan}, 0.005)), 0.1);
  EXPECT_TRUE(std::isnan(sustained_crest(gauge_of({nan, nan, nan}, 0.005))));
}

}  // namespace
}  // namespace landslide::probes
