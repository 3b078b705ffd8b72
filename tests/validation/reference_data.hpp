#pragma once
// Reads the reference CSV files in tests/data (comment header "# ...", then a column-name
// line, then numbers).
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace landslide::testing {

struct Table {
  std::vector<std::vector<double>> columns;
};

inline Table read_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path);
  Table t;
  std::string line;
  bool header_seen = false;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (!header_seen) {
      header_seen = true;
      continue;
    }
    std::stringstream ss(line);
    std::string cell;
    std::size_t c = 0;
    while (std::getline(ss, cell, ',')) {
      if (t.columns.size() <= c) t.columns.emplace_back();
      t.columns[c++].push_back(std::stod(cell));
    }
  }
  return t;
}

// Linear interpolation of (x, y) samples at xq (clamped at the ends); NaN samples skipped.
inline double interpolate(const std::vector<double>& x, const std::vector<double>& y, double xq) {
  double x0 = 0, y0 = 0;
  bool have = false;
  for (std::size_t k = 0; k < x.size(); ++k) {
    if (!(y[k] == y[k])) continue;
    if (x[k] >= xq) {
      if (!have) return y[k];
      return y0 + (y[k] - y0) * (xq - x0) / (x[k] - x0);
    }
    x0 = x[k];
    y0 = y[k];
    have = true;
  }
  return y0;
}

}  // namespace landslide::testing
