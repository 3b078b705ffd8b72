// ParticleStore::permute moves every field of every particle, in place.
#include "sph/particle_store.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>

namespace landslide::sph {
namespace {

TEST(ParticleStore, PermuteMovesEveryFieldOfEveryParticle) {
  constexpr std::size_t n = 1000;
  ParticleStore<2> store(n);
  for (std::size_t i = 0; i < n; ++i) {
    store.vec(Field::Position)[i] = Vec<2>(static_cast<double>(i), -static_cast<double>(i));
    store.f64(Field::Density)[i] = 1000.0 + static_cast<double>(i);
    store.i32(Field::Id)[i] = static_cast<std::int32_t>(i);
    store.u8(Field::Phase)[i] = static_cast<std::uint8_t>(i % 7);
  }
  std::vector<std::int32_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::mt19937 rng(12345);
  std::shuffle(order.begin(), order.end(), rng);
  std::swap(order[3], order[order[3]]);  // some fixed points and 2-cycles among longer cycles
  for (int pass = 0; pass < 2; ++pass) {  // the second pass checks the moved-marks are reset
    std::vector<std::int32_t> before(store.i32(Field::Id), store.i32(Field::Id) + n);
    store.permute(order);
    for (std::size_t k = 0; k < n; ++k) {
      const auto old = static_cast<std::size_t>(before[static_cast<std::size_t>(order[k])]);
      ASSERT_EQ(store.i32(Field::Id)[k], static_cast<std::int32_t>(old)) << k;
      EXPECT_EQ(store.vec(Field::Position)[k], Vec<2>(static_cast<double>(old), -static_cast<double>(old)));
      EXPECT_EQ(store.f64(Field::Density)[k], 1000.0 + static_cast<double>(old));
      EXPECT_EQ(store.u8(Field::Phase)[k], old % 7);
    }
  }
}

TEST(ParticleStore, OptionalGroupsAreAllocatedOnlyWhenAsked) {
  const ParticleStore<2> plain(10);
  EXPECT_TRUE(plain.has(Field::Position));
  EXPECT_FALSE(plain.has(Field::Stress));
  EXPECT_FALSE(plain.has(Field::XsphVelocity));
  const ParticleStore<2> smoothed(10, {.soil = false, .xsph = true});
  EXPECT_TRUE(smoothed.has(Field::XsphVelocity));
  EXPECT_FALSE(smoothed.has(Field::Stress));
  EXPECT_NE(smoothed.vecf(Field::XsphVelocity), nullptr);
  EXPECT_EQ(ParticleStore<2>::bytes_per_particle(FieldGroup::Xsph), 8u);
}

}  // namespace
}  // namespace landslide::sph
