#pragma once
// Why a run stopped early: the guard's findings, worded for the person who has to act.
#include <cstdint>
#include <string>

namespace landslide::sim {

struct Diagnostic {
  std::string quantity;   // "NaN in velocity", "runaway speed", "left the domain", ...
  std::int64_t particle = -1;  // stable particle id
  std::string phase;      // "water", "wall", ...
  double x = 0.0, y = 0.0, z = 0.0;
  double value = 0.0;     // the offending value where there is one (e.g. the speed)
  double time = 0.0;
  std::string advice;

  std::string message() const;
};

}  // namespace landslide::sim
