#include "screening/heller_hager.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace landslide::screening {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

SlideImpact fritz_like() {
  SlideImpact in;
  in.slide_speed = 5.0;
  in.slide_thickness = 0.15;
  in.slide_volume = 0.06;  // VAW flume: b = 0.5 m
  in.slide_density = 1620.0;
  in.water_depth = 0.3;
  in.slope_angle = 45.0 * kDeg;
  in.channel_width = 0.5;
  in.porosity = 0.39;
  return in;
}

TEST(HellerHager, ImpulseProductByHand) {
  const auto s = screen(fritz_like());
  const double f = 5.0 / std::sqrt(9.81 * 0.3);
  const double sr = 0.5;
  const double m = 1620.0 * 0.06 / (1000.0 * 0.5 * 0.09);
  const double p = f * std::sqrt(sr) * std::pow(m, 0.25) * std::sqrt(std::cos(6.0 / 7.0 * 45.0 * kDeg));
  EXPECT_NEAR(s.froude, f, 1e-12);
  EXPECT_NEAR(f, 2.91457, 1e-5);
  EXPECT_NEAR(s.relative_mass, 2.16, 1e-12);
  EXPECT_NEAR(s.impulse_product, p, 1e-12);
  EXPECT_NEAR(s.max_amplitude, 0.3 * 4.0 / 9.0 * std::pow(p, 0.8), 1e-12);
  EXPECT_NEAR(s.max_height / s.max_amplitude, 5.0 / 4.0, 1e-12);
  EXPECT_NEAR(s.max_location, 0.3 * 5.5 * std::sqrt(p), 1e-12);
  EXPECT_NEAR(s.max_period, 9.0 * std::sqrt(p) * std::sqrt(0.3 / 9.81), 1e-12);
  EXPECT_TRUE(s.inside_validity);
}

TEST(HellerHager, NearAndFarFieldDoNotJoinAtTheMaximum) {
  // VAW manual caveat: H(x_M)/H_M = 1.125, 0.959, 0.857, 0.777 at P = 0.13, 0.43, 1.0, 2.08.
  for (const auto& [p, ratio] : {std::pair{0.13, 1.125}, {0.43, 0.959}, {1.0, 0.857}, {2.08, 0.777}}) {
    const double xm = 5.5 * std::sqrt(p);
    const double far = 0.75 * std::pow(p * std::pow(xm, -1.0 / 3.0), 0.8);
    const double peak = 5.0 / 9.0 * std::pow(p, 0.8);
    EXPECT_NEAR(far / peak, ratio, 0.0015) << "P = " << p;
  }
}

TEST(HellerHager, DecayLawHalvesAmplitudeOver1550mAt100mDepth) {
  // Manual Example 2 §5.2.2: 2.2 m decays to 1.1 m over 1550 m at h = 100 m, i.e. the far
  // field decays as a ∝ x^(-4/15): the amplitude halves from x to 2^(15/4) x.
  SlideImpact in = fritz_like();
  in.water_depth = 100.0;
  in.slide_thickness = 30.0;
  in.slide_volume = 3e4;
  in.slide_speed = 40.0;
  in.channel_width = 100.0;
  const double x1 = 600.0;
  in.distances = {x1, x1 * std::pow(2.0, 15.0 / 4.0)};
  const auto s = screen(in);
  ASSERT_TRUE(s.at_distances[0].beyond_peak);
  EXPECT_NEAR(s.at_distances[0].amplitude / s.at_distances[1].amplitude, 2.0, 1e-9);
  EXPECT_NEAR(s.at_distances[0].amplitude, 0.8 * s.at_distances[0].height, 1e-12);
}

TEST(HellerHager, NearFieldReportsTheMaxima) {
  SlideImpact in = fritz_like();
  in.distances = {0.1};
  const auto s = screen(in);
  EXPECT_FALSE(s.at_distances[0].beyond_peak);
  EXPECT_DOUBLE_EQ(s.at_distances[0].amplitude, s.max_amplitude);
}

TEST(HellerHager, FlagsInputsOutsideTheExperiments) {
  SlideImpact in = fritz_like();
  in.slide_speed = 20.0;  // F ≈ 11.7 > 6.83
  const auto s = screen(in);
  EXPECT_FALSE(s.inside_validity);
  bool f_flagged = false;
  for (const auto& r : s.ranges) {
    if (r.parameter == "F") f_flagged = !r.inside;
  }
  EXPECT_TRUE(f_flagged);
}

TEST(HellerHager, RejectsImpossibleInputsByName) {
  SlideImpact in = fritz_like();
  in.water_depth = -1.0;
  in.slide_speed = std::nan("");
  const auto problems = check_inputs(in);
  ASSERT_EQ(problems.size(), 2u);
  EXPECT_EQ(problems[0].rfind("slide_speed:", 0), 0u);
  EXPECT_EQ(problems[1].rfind("water_depth:", 0), 0u);
}

}  // namespace
}  // namespace landslide::screening
