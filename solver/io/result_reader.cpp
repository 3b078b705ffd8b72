#include "io/result_reader.hpp"

#include "io/result_layout.hpp"

namespace landslide::io {
namespace {

namespace layout = result_layout;

std::string group_of(SeriesKind kind, const std::string& name) {
  return std::string(kind == SeriesKind::Gauge ? layout::kGroupGauges : layout::kGroupProbes) + "/" + name;
}

}  // namespace

ResultReader::ResultReader(std::string path) : path_(std::move(path)) {
  std::string format;
  try {
    file_ = open_file_read(path_);
    if (has_attr(file_.get(), layout::kAttrFormatVersion)) format = get_attr_str(file_.get(), layout::kAttrFormatVersion);
  } catch (const std::runtime_error& e) {
    throw ResultError(path_, e.what());
  }
  if (format != layout::kResultFormat) {
    throw ResultError(path_, std::string("not a landslide result (no attribute ") + layout::kAttrFormatVersion +
                                 " = " + layout::kResultFormat + ")");
  }
}

bool ResultReader::has(SeriesKind kind, const std::string& name) const {
  return exists(file_.get(), group_of(kind, name));
}

StoredSeries ResultReader::series(SeriesKind kind, const std::string& name) const {
  const std::string group = group_of(kind, name);
  const auto dataset = [&](const char* which) {
    const std::string path = group + "/" + which;
    if (!exists(file_.get(), path)) throw ResultError(path_, "no dataset " + path);
    try {
      return read_f64(file_.get(), path);
    } catch (const std::runtime_error& e) {
      throw ResultError(path_, e.what());
    }
  };
  StoredSeries s;
  s.t = dataset(layout::kDatasetTime);
  s.values = dataset(kind == SeriesKind::Gauge ? layout::kDatasetEta : layout::kDatasetValue);
  if (!s.t.empty()) s.columns = s.values.size() / s.t.size();
  // A gauge has one η per time, a probe one row of columns per time.
  const bool shaped = s.columns >= 1 && s.values.size() == s.t.size() * s.columns &&
                      (kind == SeriesKind::Probe || s.columns == 1);
  if (!shaped) {
    throw ResultError(path_, group + " holds " + std::to_string(s.values.size()) + " values for " +
                                 std::to_string(s.t.size()) + " times");
  }
  return s;
}

}  // namespace landslide::io
