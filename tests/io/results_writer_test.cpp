// Results files: round trip through read_summaries, the raw HDF5 layout, crash safety and
// the reader's refusal of files that are not FloatSweep results.

#include "io/results_writer.hpp"

#include <gtest/gtest.h>
#include <hdf5.h>
#include <hdf5_hl.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "engine/core/errors.hpp"
#include "engine/core/results.hpp"
#include "io/results_reader.hpp"

namespace fs = std::filesystem;
namespace core = floatsweep::core;
namespace io = floatsweep::io;

namespace {

constexpr std::size_t kLongSamples = 1500;  // above the compression threshold
constexpr std::size_t kShortSamples = 32;   // the failed case's partial record

/// A fresh directory per test, removed afterwards.
class ResultsFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("floatsweep_results_" + std::to_string(::getpid()) + "_" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string file(const std::string& name) const { return (dir_ / name).string(); }
  /// Entries of the test directory whose names contain `.tmp-` (left-over temp files).
  std::vector<std::string> temp_files() const {
    std::vector<std::string> found;
    for (const auto& entry : fs::directory_iterator(dir_)) {
      if (entry.path().filename().string().find(".tmp-") != std::string::npos) {
        found.push_back(entry.path().string());
      }
    }
    return found;
  }
  fs::path dir_;
};

core::Dataset make_motion(std::size_t nt) {
  core::Dataset motion;
  motion.path = "bodies/fpso/motion";
  motion.column_names = {"surge", "sway", "heave", "roll", "pitch", "yaw"};
  motion.column_units = {"m", "m", "m", "deg", "deg", "deg"};
  for (std::size_t i = 0; i < nt; ++i) {
    for (std::size_t c = 0; c < 6; ++c) motion.values.push_back(std::sin(0.01 * i * (c + 1)));
  }
  return motion;
}

core::ChannelSummary make_channel(std::string name, std::string units, double scale) {
  core::ChannelSummary channel;
  channel.name = std::move(name);
  channel.units = std::move(units);
  // Values without short decimal forms, so an inexact round trip would show.
  channel.statistics = {scale / 3.0, scale * 0.1, -scale * std::sqrt(2.0), scale * M_PI,
                        -1.0 / 7.0,  3.0 + 1e-12, 9.87654321012,           kLongSamples};
  return channel;
}

/// Two cases: one done with full data, one failed with a message and a partial record.
std::vector<core::CaseResults> make_cases() {
  core::CaseResults done;
  done.id = "hs2.0_tp8";
  done.wall_time_s = 12.625;
  done.parameters = {{"hs", "2.0"}, {"tp", "8"}};
  done.input_yaml = "name: fpso\nbodies:\n  - name: fpso\n";
  for (std::size_t i = 0; i < kLongSamples; ++i) done.time_s.push_back(0.1 * i);
  done.datasets.push_back(make_motion(kLongSamples));
  core::Dataset tension;
  tension.path = "connections/hawser/tension";
  tension.column_names = {"tension"};
  tension.column_units = {"kN"};
  for (std::size_t i = 0; i < kLongSamples; ++i) tension.values.push_back(1000.0 + i);
  done.datasets.push_back(tension);
  // Deliberately not alphabetical: the reader must keep this order.
  done.channels.push_back(make_channel("bodies/fpso/surge", "m", 1.0));
  done.channels.push_back(make_channel("bodies/fpso/heave", "m", 0.5));
  done.channels.push_back(make_channel("bodies/fpso/pitch", "deg", 2.0));
  done.channels.push_back(make_channel("connections/hawser/tension", "kN", 1234.5));
  done.channels.push_back(make_channel("bodies_extra/ratio", "", 1.0));
  done.channels[0].spectrum.omega_rad_s = {0.1, 0.2, 0.3};
  done.channels[0].spectrum.density = {1.5, 2.5, 0.25};
  done.channels[3].spectrum.omega_rad_s = {0.1, 0.2};
  done.channels[3].spectrum.density = {1e3, 2e3};
  done.channels[4].spectrum.omega_rad_s = {0.5};
  done.channels[4].spectrum.density = {0.125};

  core::CaseResults failed;
  failed.id = "hs4.0_tp10";
  failed.status = core::CaseStatus::failed;
  failed.error = "numerical failure at t = 3.2 s in fpso: Newton did not converge";
  failed.wall_time_s = 0.75;
  failed.parameters = {{"hs", "4.0"}, {"tp", "10"}};
  failed.input_yaml = "name: fpso\n";
  for (std::size_t i = 0; i < kShortSamples; ++i) failed.time_s.push_back(0.1 * i);
  failed.datasets.push_back(make_motion(kShortSamples));
  failed.channels.push_back(make_channel("bodies/fpso/surge", "m", 3.0));
  failed.channels[0].statistics.zero_upcrossing_period_s = std::numeric_limits<double>::quiet_NaN();
  failed.channels[0].statistics.samples = kShortSamples;
  return {done, failed};
}

const io::ProgramInfo kInfo{"0.1.0-test"};

void expect_same_statistics(const core::Statistics& a, const core::Statistics& b) {
  EXPECT_EQ(a.mean, b.mean);
  EXPECT_EQ(a.std, b.std);
  EXPECT_EQ(a.min, b.min);
  EXPECT_EQ(a.max, b.max);
  EXPECT_EQ(a.skewness, b.skewness);
  EXPECT_EQ(a.kurtosis, b.kurtosis);
  if (std::isnan(a.zero_upcrossing_period_s)) {
    EXPECT_TRUE(std::isnan(b.zero_upcrossing_period_s));
  } else {
    EXPECT_EQ(a.zero_upcrossing_period_s, b.zero_upcrossing_period_s);
  }
  EXPECT_EQ(a.samples, b.samples);
}

// --- Raw HDF5 helpers (the test reads the file as any other program would) -----------------

std::string string_attribute(hid_t object, const char* name) {
  const hid_t attr = H5Aopen(object, name, H5P_DEFAULT);
  EXPECT_GE(attr, 0) << name;
  const hid_t type = H5Aget_type(attr);
  EXPECT_GT(H5Tis_variable_str(type), 0) << name;
  char* text = nullptr;
  EXPECT_GE(H5Aread(attr, type, &text), 0);
  std::string value = text ? text : "";
  H5free_memory(text);
  H5Tclose(type);
  H5Aclose(attr);
  return value;
}

std::vector<hsize_t> shape(hid_t dataset) {
  const hid_t space = H5Dget_space(dataset);
  std::vector<hsize_t> dims(H5Sget_simple_extent_ndims(space));
  H5Sget_simple_extent_dims(space, dims.data(), nullptr);
  H5Sclose(space);
  return dims;
}

std::vector<double> read_doubles(hid_t dataset) {
  std::size_t n = 1;
  for (hsize_t d : shape(dataset)) n *= d;
  std::vector<double> values(n);
  EXPECT_GE(H5Dread(dataset, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()), 0);
  return values;
}

std::vector<std::string> read_strings(hid_t dataset) {
  const hid_t type = H5Dget_type(dataset);
  std::size_t n = 1;
  for (hsize_t d : shape(dataset)) n *= d;
  std::vector<char*> pointers(n);
  EXPECT_GE(H5Dread(dataset, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, pointers.data()), 0);
  std::vector<std::string> values(pointers.begin(), pointers.end());
  for (char* p : pointers) H5free_memory(p);
  H5Tclose(type);
  return values;
}

// --- Round trip --------------------------------------------------------------------------------

TEST_F(ResultsFileTest, SummariesRoundTripExactly) {
  const auto cases = make_cases();
  const std::string path = file("out.h5");
  io::write_results_file(path, cases, kInfo);
  if (const char* keep = std::getenv("FLOATSWEEP_KEEP_H5"))
    fs::copy_file(path, keep, fs::copy_options::overwrite_existing);
  EXPECT_TRUE(temp_files().empty());

  const auto summaries = io::read_summaries(path);
  ASSERT_EQ(summaries.size(), 2u);
  for (std::size_t k = 0; k < cases.size(); ++k) {
    SCOPED_TRACE(cases[k].id);
    const io::CaseSummary& s = summaries[k];
    EXPECT_EQ(s.id, cases[k].id);
    EXPECT_EQ(s.wall_time_s, cases[k].wall_time_s);
    ASSERT_EQ(s.channels.size(), cases[k].channels.size());
    for (std::size_t c = 0; c < s.channels.size(); ++c) {
      EXPECT_EQ(s.channels[c].name, cases[k].channels[c].name);
      EXPECT_EQ(s.channels[c].units, cases[k].channels[c].units);
      expect_same_statistics(cases[k].channels[c].statistics, s.channels[c].statistics);
    }
  }
  EXPECT_EQ(summaries[0].status, "done");
  EXPECT_EQ(summaries[0].error, "");
  EXPECT_EQ(summaries[0].parameters_json, R"({"hs": "2.0", "tp": "8"})");
  EXPECT_EQ(summaries[1].status, "failed");
  EXPECT_EQ(summaries[1].error, cases[1].error);
  EXPECT_EQ(summaries[1].parameters_json, R"({"hs": "4.0", "tp": "10"})");
}

TEST_F(ResultsFileTest, RawLayoutShapesUnitsAndDimensionScales) {
  const auto cases = make_cases();
  const std::string path = file("out.h5");
  io::write_results_file(path, cases, kInfo);

  const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  EXPECT_EQ(string_attribute(f, "format"), "floatsweep-results");
  EXPECT_EQ(string_attribute(f, "program_version"), "0.1.0-test");
  EXPECT_EQ(string_attribute(f, "created").size(), std::string("2024-01-01T00:00:00Z").size());
  int version = 0;
  const hid_t version_attr = H5Aopen(f, "version", H5P_DEFAULT);
  H5Aread(version_attr, H5T_NATIVE_INT, &version);
  H5Aclose(version_attr);
  EXPECT_EQ(version, 1);

  const hid_t g = H5Gopen2(f, "/cases/hs2.0_tp8", H5P_DEFAULT);
  ASSERT_GE(g, 0);
  EXPECT_EQ(string_attribute(g, "status"), "done");
  EXPECT_EQ(string_attribute(g, "error"), "");

  const hid_t input = H5Dopen2(g, "input", H5P_DEFAULT);
  EXPECT_TRUE(shape(input).empty());
  EXPECT_EQ(read_strings(input), std::vector<std::string>{cases[0].input_yaml});
  EXPECT_EQ(string_attribute(input, "units"), "");
  H5Dclose(input);

  const hid_t time = H5Dopen2(g, "time", H5P_DEFAULT);
  EXPECT_EQ(shape(time), std::vector<hsize_t>{kLongSamples});
  EXPECT_EQ(string_attribute(time, "units"), "s");
  EXPECT_GT(H5DSis_scale(time), 0);
  EXPECT_EQ(read_doubles(time), cases[0].time_s);

  const hid_t motion = H5Dopen2(g, "bodies/fpso/motion", H5P_DEFAULT);
  EXPECT_EQ(shape(motion), (std::vector<hsize_t>{kLongSamples, 6}));
  EXPECT_EQ(string_attribute(motion, "units"), "m, m, m, deg, deg, deg");
  EXPECT_EQ(string_attribute(motion, "columns"), "surge, sway, heave, roll, pitch, yaw");
  EXPECT_GT(H5DSis_attached(motion, time, 0), 0);
  EXPECT_EQ(read_doubles(motion), cases[0].datasets[0].values);
  const hid_t dcpl = H5Dget_create_plist(motion);
  EXPECT_EQ(H5Pget_layout(dcpl), H5D_CHUNKED);
  unsigned flags = 0, level = 0;
  size_t count = 1;
  EXPECT_GE(
      H5Pget_filter_by_id2(dcpl, H5Z_FILTER_DEFLATE, &flags, &count, &level, 0, nullptr, nullptr),
      0);
  EXPECT_EQ(level, 4u);
  H5Pclose(dcpl);
  H5Dclose(motion);

  const hid_t tension = H5Dopen2(g, "connections/hawser/tension", H5P_DEFAULT);
  EXPECT_EQ(shape(tension), std::vector<hsize_t>{kLongSamples});
  EXPECT_EQ(string_attribute(tension, "units"), "kN");
  EXPECT_EQ(string_attribute(tension, "columns"), "tension");
  EXPECT_GT(H5DSis_attached(tension, time, 0), 0);
  H5Dclose(tension);
  H5Dclose(time);

  const hid_t surge = H5Gopen2(g, "statistics/bodies/fpso/surge", H5P_DEFAULT);
  ASSERT_GE(surge, 0);
  EXPECT_EQ(string_attribute(surge, "units"), "m");
  const std::vector<std::pair<const char*, const char*>> units = {{"mean", "m"},
                                                                  {"std", "m"},
                                                                  {"min", "m"},
                                                                  {"max", "m"},
                                                                  {"skewness", "1"},
                                                                  {"kurtosis", "1"},
                                                                  {"zero_upcrossing_period", "s"},
                                                                  {"samples", "1"}};
  for (const auto& [name, unit] : units) {
    const hid_t d = H5Dopen2(surge, name, H5P_DEFAULT);
    ASSERT_GE(d, 0) << name;
    EXPECT_TRUE(shape(d).empty()) << name;
    EXPECT_EQ(string_attribute(d, "units"), unit) << name;
    const hid_t type = H5Dget_type(d);
    EXPECT_EQ(H5Tget_class(type), std::string(name) == "samples" ? H5T_INTEGER : H5T_FLOAT);
    H5Tclose(type);
    H5Dclose(d);
  }
  H5Gclose(surge);

  const std::vector<std::pair<const char*, const char*>> spectra = {
      {"spectra/bodies/fpso/surge", "m^2 s/rad"},
      {"spectra/connections/hawser/tension", "kN^2 s/rad"},
      {"spectra/bodies_extra/ratio", "s/rad"}};
  for (const auto& [group_path, unit] : spectra) {
    const hid_t s = H5Gopen2(g, group_path, H5P_DEFAULT);
    ASSERT_GE(s, 0) << group_path;
    const hid_t frequency = H5Dopen2(s, "frequency", H5P_DEFAULT);
    const hid_t density = H5Dopen2(s, "density", H5P_DEFAULT);
    EXPECT_EQ(string_attribute(frequency, "units"), "rad/s");
    EXPECT_EQ(string_attribute(density, "units"), unit);
    EXPECT_EQ(shape(frequency), shape(density));
    H5Dclose(frequency);
    H5Dclose(density);
    H5Gclose(s);
  }
  EXPECT_EQ(H5Lexists(g, "spectra/bodies/fpso/heave", H5P_DEFAULT), 0);  // it had no spectrum
  H5Gclose(g);

  // The failed case keeps its partial record, on its own (shorter) time scale.
  const hid_t partial = H5Dopen2(f, "/cases/hs4.0_tp10/bodies/fpso/motion", H5P_DEFAULT);
  EXPECT_EQ(shape(partial), (std::vector<hsize_t>{kShortSamples, 6}));
  H5Dclose(partial);

  const hid_t ids = H5Dopen2(f, "/campaign/id", H5P_DEFAULT);
  const hid_t statuses = H5Dopen2(f, "/campaign/status", H5P_DEFAULT);
  EXPECT_EQ(read_strings(ids), (std::vector<std::string>{"hs2.0_tp8", "hs4.0_tp10"}));
  EXPECT_EQ(read_strings(statuses), (std::vector<std::string>{"done", "failed"}));
  EXPECT_EQ(string_attribute(ids, "units"), "");
  EXPECT_EQ(string_attribute(statuses, "units"), "");
  H5Dclose(ids);
  H5Dclose(statuses);
  EXPECT_GE(H5Fclose(f), 0);
}

TEST_F(ResultsFileTest, FailedCaseWithoutAnyDataIsWritten) {
  core::CaseResults nothing;
  nothing.id = "early";
  nothing.status = core::CaseStatus::failed;
  nothing.error = "input: bad mooring";
  nothing.datasets.push_back(make_motion(0));
  const std::string path = file("out.h5");
  io::write_results_file(path, {nothing}, kInfo);
  const auto summaries = io::read_summaries(path);
  ASSERT_EQ(summaries.size(), 1u);
  EXPECT_EQ(summaries[0].status, "failed");
  EXPECT_EQ(summaries[0].error, "input: bad mooring");
  EXPECT_TRUE(summaries[0].channels.empty());
  const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  EXPECT_EQ(H5Lexists(f, "/cases/early/time", H5P_DEFAULT), 0);
  EXPECT_GT(H5Lexists(f, "/cases/early/input", H5P_DEFAULT), 0);
  H5Fclose(f);
}

TEST_F(ResultsFileTest, SpectralDensityUnits) {
  EXPECT_EQ(io::spectral_density_units("m"), "m^2 s/rad");
  EXPECT_EQ(io::spectral_density_units("kN"), "kN^2 s/rad");
  EXPECT_EQ(io::spectral_density_units("m/s"), "(m/s)^2 s/rad");
  EXPECT_EQ(io::spectral_density_units(""), "s/rad");
  EXPECT_EQ(io::spectral_density_units("1"), "s/rad");
}

// --- Crash safety ------------------------------------------------------------------------------

TEST_F(ResultsFileTest, MissingDirectoryThrowsAndLeavesNoTempFile) {
  const std::string path = file("no/such/dir/out.h5");
  try {
    io::write_results_file(path, make_cases(), kInfo);
    FAIL() << "expected FileError";
  } catch (const core::FileError& e) {
    EXPECT_EQ(e.path(), path);
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos);
  }
  EXPECT_TRUE(temp_files().empty());
  EXPECT_TRUE(fs::is_empty(dir_));
}

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

TEST_F(ResultsFileTest, FailedWriteLeavesExistingFileUntouched) {
  const std::string path = file("out.h5");
  io::write_results_file(path, make_cases(), kInfo);
  const std::string before = slurp(path);

  auto wrong_size = make_cases();
  wrong_size[1].datasets[0].values.pop_back();  // fails after the temp file holds case 1
  auto bad_path = make_cases();
  bad_path[0].datasets[1].path = "connections//tension";
  auto bad_channel = make_cases();
  bad_channel[1].channels[0].name = "bodies/./surge";
  auto duplicate = make_cases();
  duplicate[1].id = duplicate[0].id;
  auto slash_id = make_cases();
  slash_id[0].id = "a/b";
  for (const auto& cases : {wrong_size, bad_path, bad_channel, duplicate, slash_id}) {
    EXPECT_THROW(io::write_results_file(path, cases, kInfo), core::FileError);
    EXPECT_EQ(slurp(path), before);
    EXPECT_TRUE(temp_files().empty());
  }
  EXPECT_EQ(io::read_summaries(path).size(), 2u);
}

// --- The reader refuses what is not a results file ---------------------------------------------

void expect_file_error_naming(const std::string& path) {
  try {
    io::read_summaries(path);
    FAIL() << "expected FileError for " << path;
  } catch (const core::FileError& e) {
    EXPECT_EQ(e.path(), path);
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}

TEST_F(ResultsFileTest, ReaderRejectsNonHdf5File) {
  const std::string path = file("notes.h5");
  std::ofstream(path) << "this is not HDF5\n";
  expect_file_error_naming(path);
}

TEST_F(ResultsFileTest, ReaderRejectsHdf5FileWithoutFormatAttribute) {
  const std::string path = file("other.h5");
  const hid_t f = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  const hid_t g = H5Gcreate2(f, "cases", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  H5Gclose(g);
  H5Fclose(f);
  expect_file_error_naming(path);
}

TEST_F(ResultsFileTest, ReaderRejectsMissingFile) {
  expect_file_error_naming(file("absent.h5"));
}

}  // namespace
