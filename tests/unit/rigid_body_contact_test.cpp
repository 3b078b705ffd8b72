// physics/rigid_body_contact.hpp by hand: a block on a 30° ramp (normal n = (sin 30°, cos 30°)),
// g = 9.81 m/s² down. Pressed against the ramp by N/M = g cos 30° = 8.4957 m/s², it slides at
// g (sin 30° − μ cos 30°) when μ < tan 30°, and friction holds it when μ ≥ tan 30°.
#include "physics/rigid_body_contact.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace landslide::physics {
namespace {

using V = sph::Vec<2>;
const double kS = std::sin(M_PI / 6), kC = std::cos(M_PI / 6);
const V kG(0.0, -9.81), kNormal(kS, kC), kDownSlope(kC, -kS);

TEST(RigidContact, TouchesOnlyAFirstLayerWallParticleInFrontWithinOneSpacing) {
  const double dx = 0.01;
  const V n(0.0, 1.0);
  EXPECT_TRUE(RigidContact<2>::touches(V(0.0, 0.012), n, dx));    // 0.7Δx above the surface
  EXPECT_TRUE(RigidContact<2>::touches(V(0.007, 0.012), n, dx));   // 0.7Δx to the side
  EXPECT_FALSE(RigidContact<2>::touches(V(0.008, 0.012), n, dx));  // beside, not in front
  EXPECT_FALSE(RigidContact<2>::touches(V(0.0, 0.016), n, dx));    // over Δx off the surface
  EXPECT_FALSE(RigidContact<2>::touches(V(0.0, 0.004), n, dx));    // a deeper layer's particle
  EXPECT_FALSE(RigidContact<2>::touches(V(0.0, -0.012), n, dx));   // behind the wall
}

TEST(RigidContact, ABodyOnARampSlidesAtGTimesSinMinusMuCos) {
  RigidContact<2> c;
  c.add(kNormal, std::tan(20.0 * M_PI / 180));
  const V v = 0.5 * kDownSlope;
  const V a = c.constrain(kG, v, 1e-3);
  const double expected = 9.81 * (kS - std::tan(20.0 * M_PI / 180) * kC);  // 1.8128 m/s²
  EXPECT_NEAR(a.dot(kDownSlope), expected, 1e-12);
  EXPECT_NEAR(a.dot(kNormal), 0.0, 1e-12);
  EXPECT_NEAR(expected, 1.8128, 1e-4);
}

TEST(RigidContact, FrictionHoldsABodyAtRestAndNeverReversesASlip) {
  RigidContact<2> c;
  c.add(kNormal, std::tan(35.0 * M_PI / 180));
  EXPECT_NEAR(c.constrain(kG, V::Zero(), 1e-3).norm(), 0.0, 1e-12);  // held: tan 35° > tan 30°
  EXPECT_NEAR(c.constrain(kG, V::Zero(), 0.0).norm(), 0.0, 1e-12);   // also before the first step
  // Sliding up the ramp at 1 mm/s, gravity alone would turn the body round within the step;
  // friction takes only what brings it to rest (3.9 m/s², not the μ g cos 30° = 5.95 it could).
  const double dt = 1e-3;
  const V a = c.constrain(kG, -1e-3 * kDownSlope, dt);
  EXPECT_NEAR(((-1e-3 * kDownSlope) + dt * a).norm(), 0.0, 1e-12);
}

TEST(RigidContact, ACornerOfTwoWallsStopsTheBodyAndLetsItLeaveAlongTheFloor) {
  RigidContact<2> c;
  c.add(V(1.0, 1.0).normalized(), 0.0);  // a 45° ramp
  c.add(V(0.0, 1.0), 0.0);               // the floor at its toe
  c.add(V(0.0, 1.0), 0.0);               // the floor's next particle: the same face
  EXPECT_EQ(c.count, 2);
  EXPECT_NEAR(c.constrain(kG, V::Zero(), 1e-3).norm(), 0.0, 1e-12);
  // Arriving down the ramp at 5 m/s, the body keeps the floor-parallel part, 5/√2 m/s (a
  // plastic impact on the floor).
  const V v = c.project(5.0 * V(1.0, -1.0).normalized());
  EXPECT_NEAR(v.x(), 5.0 / std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(v.y(), 0.0, 1e-12);
  // Leaving a wall is free.
  EXPECT_NEAR((c.project(V(0.0, 2.0)) - V(0.0, 2.0)).norm(), 0.0, 1e-12);
}

TEST(RigidContact, NoWallNoConstraint) {
  const RigidContact<2> c;
  EXPECT_NEAR((c.constrain(kG, V(1.0, 0.0), 1e-3) - kG).norm(), 0.0, 0.0);
  EXPECT_NEAR((c.project(V(1.0, -3.0)) - V(1.0, -3.0)).norm(), 0.0, 0.0);
}

}  // namespace
}  // namespace landslide::physics
