#pragma once
// Reads a result file back (layout in result_layout.hpp): the daemon serves a finished job's
// gauges from it. Every failure is a ResultError that names the file and, where one is
// missing or unreadable, the object.
#include <stdexcept>
#include <string>
#include <vector>

#include "io/hdf5.hpp"

namespace landslide::io {

class ResultError : public std::runtime_error {
 public:
  ResultError(const std::string& path, std::string detail)
      : std::runtime_error(path + ": " + detail), detail_(std::move(detail)) {}
  // What is wrong, without the file's name (for a caller that names the file itself).
  const std::string& detail() const { return detail_; }

 private:
  std::string detail_;
};

enum class SeriesKind { Gauge, Probe };

// One gauge's or probe's samples as the file holds them.
struct StoredSeries {
  std::vector<double> t;
  std::vector<double> values;  // t.size() × columns, row-major: η for a gauge
  std::size_t columns = 1;
};

class ResultReader {
 public:
  // Opens `path`; a file that is not a landslide result (kResultFormat) is a ResultError.
  explicit ResultReader(std::string path);

  bool has(SeriesKind kind, const std::string& name) const;
  // Throws ResultError naming the series' missing or unreadable dataset.
  StoredSeries series(SeriesKind kind, const std::string& name) const;

 private:
  std::string path_;
  H5Handle file_;
};

}  // namespace landslide::io
