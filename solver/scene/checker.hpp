#pragma once
// Small helpers that turn "this number must be in that range" into an Issue with the
// field's path and a message a person can act on. Every comparison is written so that NaN
// fails it: `!(v > lo)` rather than `v <= lo`.
#include <cmath>
#include <string>
#include <vector>

#include "scene/validate.hpp"

namespace landslide::scene {

std::string format_number(double v);
std::string index_path(const std::string& base, std::size_t i);  // base[i]

enum class Bound { Open, Closed, None };

class Checker {
 public:
  explicit Checker(std::vector<Issue>& issues) : issues_(issues) {}

  void error(const std::string& path, const std::string& message);
  void warning(const std::string& path, const std::string& message);
  std::size_t errors() const { return errors_; }

  // v must lie in the interval with the given bound kinds; `unit` is printed after numbers.
  bool range(const std::string& path, double v, double lo, Bound lo_kind, double hi, Bound hi_kind,
             const std::string& unit);
  bool positive(const std::string& path, double v, const std::string& unit) {
    return range(path, v, 0.0, Bound::Open, 0.0, Bound::None, unit);
  }
  bool non_negative(const std::string& path, double v, const std::string& unit) {
    return range(path, v, 0.0, Bound::Closed, 0.0, Bound::None, unit);
  }
  bool finite(const std::string& path, double v);

 private:
  std::vector<Issue>& issues_;
  std::size_t errors_ = 0;
};

}  // namespace landslide::scene
