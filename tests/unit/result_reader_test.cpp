// io::ResultReader on hand-made files: what it refuses, it refuses naming the file and the
// missing or misshapen object (the daemon passes the words on in its DATA_LOSS).
#include "io/result_reader.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <functional>

#include "io/result_layout.hpp"

namespace landslide::io {
namespace {

namespace fs = std::filesystem;
namespace layout = result_layout;

// A result file with one gauge g1 (t and η of 3 samples) that `damage` may then change.
std::string result_file(const std::string& tag, const std::function<void(hid_t file, hid_t g1)>& damage = {}) {
  const auto path = (fs::temp_directory_path() / ("landslide_reader_" + tag + "_" + std::to_string(::getpid()) + ".h5"))
                        .string();
  H5Handle file = create_file(path);
  set_attr(file.get(), layout::kAttrFormatVersion, std::string(layout::kResultFormat));
  H5Handle gauges = create_group(file.get(), layout::kGroupGauges);
  H5Handle g1 = create_group(gauges.get(), "g1");
  const double t[] = {0.0, 0.1, 0.2}, eta[] = {0.0, 0.01, 0.02};
  write_f64(g1.get(), layout::kDatasetTime, t, 3);
  if (damage) {
    damage(file.get(), g1.get());
  } else {
    write_f64(g1.get(), layout::kDatasetEta, eta, 3);
  }
  return path;
}

// The error's text, or "" when `read` did not throw one.
std::string refusal(const std::function<void()>& read) {
  try {
    read();
  } catch (const ResultError& e) {
    return e.what();
  }
  return "";
}

TEST(ResultReader, ReadsAGaugeOfAWellFormedFile) {
  const auto path = result_file("good");
  const ResultReader reader(path);
  ASSERT_TRUE(reader.has(SeriesKind::Gauge, "g1"));
  EXPECT_FALSE(reader.has(SeriesKind::Probe, "g1"));
  const auto g1 = reader.series(SeriesKind::Gauge, "g1");
  EXPECT_EQ(g1.t, (std::vector<double>{0.0, 0.1, 0.2}));
  EXPECT_EQ(g1.values, (std::vector<double>{0.0, 0.01, 0.02}));
  EXPECT_EQ(g1.columns, 1u);
  fs::remove(path);
}

TEST(ResultReader, AMissingDatasetIsNamed) {
  const auto path = result_file("no_eta", [](hid_t, hid_t) {});
  const ResultReader reader(path);
  const auto why = refusal([&] { reader.series(SeriesKind::Gauge, "g1"); });
  EXPECT_NE(why.find(path), std::string::npos) << why;
  EXPECT_NE(why.find("no dataset gauges/g1/eta"), std::string::npos) << why;
  fs::remove(path);
}

TEST(ResultReader, AGaugeWithMoreValuesThanTimesIsRefused) {
  const auto path = result_file("long_eta", [](hid_t, hid_t g1) {
    const double eta[] = {0.0, 0.01, 0.02, 0.03, 0.04, 0.05};
    write_f64(g1, layout::kDatasetEta, eta, 3, 2);
  });
  const ResultReader reader(path);
  const auto why = refusal([&] { reader.series(SeriesKind::Gauge, "g1"); });
  EXPECT_NE(why.find("gauges/g1 holds 6 values for 3 times"), std::string::npos) << why;
  fs::remove(path);
}

TEST(ResultReader, AFileThatIsNotAResultIsRefused) {
  const auto path = result_file("other_format", [](hid_t file, hid_t) {
    set_attr(file, layout::kAttrFormatVersion, std::string("landslide-checkpoint/1"));
  });
  auto why = refusal([&] { ResultReader{path}; });
  EXPECT_NE(why.find("not a landslide result"), std::string::npos) << why;
  fs::remove(path);
  why = refusal([&] { ResultReader{path}; });
  EXPECT_NE(why.find(path), std::string::npos) << "a missing file: " << why;
}

}  // namespace
}  // namespace landslide::io
