#pragma once
// Structure-of-arrays particle storage, laid out by the field table (particle_fields.hpp).
// Capacity is fixed at construction: nothing here allocates once a run has started.
#include <cstring>
#include <vector>

#include "sph/particle_fields.hpp"
#include "sph/vec.hpp"

namespace landslide::sph {

template <int D>
class ParticleStore {
 public:
  explicit ParticleStore(std::size_t n) : n_(n) {
    for (const FieldSpec& s : kFieldTable) {
      auto& buf = data_[static_cast<std::size_t>(s.field)];
      buf.assign(n * components(s) * scalar_bytes(s.type), std::uint8_t{0});
    }
    scratch_.assign(n * max_field_bytes_per_particle(), std::uint8_t{0});
  }

  std::size_t size() const { return n_; }

  static int components(const FieldSpec& s) { return s.components == 0 ? D : s.components; }
  static std::size_t bytes_per_particle(const FieldSpec& s) {
    return static_cast<std::size_t>(components(s)) * scalar_bytes(s.type);
  }

  Vec<D>* vec(Field f) { return reinterpret_cast<Vec<D>*>(raw(f)); }
  const Vec<D>* vec(Field f) const { return reinterpret_cast<const Vec<D>*>(raw(f)); }
  double* f64(Field f) { return reinterpret_cast<double*>(raw(f)); }
  const double* f64(Field f) const { return reinterpret_cast<const double*>(raw(f)); }
  std::int32_t* i32(Field f) { return reinterpret_cast<std::int32_t*>(raw(f)); }
  const std::int32_t* i32(Field f) const { return reinterpret_cast<const std::int32_t*>(raw(f)); }
  std::uint8_t* u8(Field f) { return raw(f); }
  const std::uint8_t* u8(Field f) const { return raw(f); }

  std::uint8_t* raw(Field f) { return data_[static_cast<std::size_t>(f)].data(); }
  const std::uint8_t* raw(Field f) const { return data_[static_cast<std::size_t>(f)].data(); }

  // Reorders every field so that new particle k is old particle order[k].
  void permute(const std::vector<std::int32_t>& order) {
    for (const FieldSpec& s : kFieldTable) {
      const std::size_t b = bytes_per_particle(s);
      std::uint8_t* src = raw(s.field);
      for (std::size_t k = 0; k < n_; ++k) std::memcpy(&scratch_[k * b], &src[static_cast<std::size_t>(order[k]) * b], b);
      std::memcpy(src, scratch_.data(), n_ * b);
    }
  }

  // Resident bytes per particle, scratch included (the memory target counts it).
  static std::size_t total_bytes_per_particle() {
    std::size_t b = max_field_bytes_per_particle();
    for (const FieldSpec& s : kFieldTable) b += bytes_per_particle(s);
    return b;
  }

 private:
  static std::size_t max_field_bytes_per_particle() {
    std::size_t m = 0;
    for (const FieldSpec& s : kFieldTable) m = std::max(m, bytes_per_particle(s));
    return m;
  }

  std::size_t n_;
  std::array<std::vector<std::uint8_t>, kFieldCount> data_;
  std::vector<std::uint8_t> scratch_;
};

}  // namespace landslide::sph
