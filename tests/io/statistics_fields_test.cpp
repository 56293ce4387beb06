// The field table of core::Statistics (engine/core/statistics_fields.hpp) against the struct
// and the results file: every row names its own member, and every member goes through the
// results writer and reader unchanged, bit for bit, under the name and units of its row.

#include "engine/core/statistics_fields.hpp"

#include <gtest/gtest.h>
#include <hdf5.h>
#include <unistd.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>
#include <map>
#include <string>

#include "io/results_reader.hpp"
#include "io/results_writer.hpp"

namespace fs = std::filesystem;
namespace core = floatsweep::core;
namespace io = floatsweep::io;

namespace {

bool same_bits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

/// Every member a different value, none of them round, set member by member.
core::Statistics distinct_statistics() {
  core::Statistics s;
  s.mean = 0.1 + 0.2;
  s.std = 1.0 / 3.0;
  s.min = -1e-300;
  s.max = 2.5e300;
  s.skewness = -0.0;
  s.kurtosis = 3.0000000000000004;
  s.zero_upcrossing_period_s = std::numeric_limits<double>::quiet_NaN();
  s.samples = (std::size_t{1} << 40) + 7;  // needs the 64 bits the file and the wire give it
  return s;
}

TEST(StatisticsFields, EveryRowNamesItsOwnMember) {
  const core::Statistics s = distinct_statistics();
  // The independent reference: the results file's names of the members, written out here.
  const std::map<std::string, double> by_name = {
      {"mean", s.mean},
      {"std", s.std},
      {"min", s.min},
      {"max", s.max},
      {"skewness", s.skewness},
      {"kurtosis", s.kurtosis},
      {"zero_upcrossing_period", s.zero_upcrossing_period_s},
      {"samples", static_cast<double>(s.samples)}};
  EXPECT_EQ(core::kStatisticFields.size(), by_name.size());
  for (const core::StatisticField& field : core::kStatisticFields) {
    const auto it = by_name.find(std::string(field.name));
    ASSERT_NE(it, by_name.end()) << field.name;
    EXPECT_TRUE(same_bits(core::value_of(s, field), it->second)) << field.name;
    EXPECT_EQ(core::find_statistic_field(field.name), &field) << field.name;
  }
  EXPECT_EQ(core::find_statistic_field("median"), nullptr);
}

std::string string_attribute(hid_t object, const char* name) {
  const hid_t attr = H5Aopen(object, name, H5P_DEFAULT);
  EXPECT_GE(attr, 0) << name;
  const hid_t type = H5Aget_type(attr);
  char* text = nullptr;
  EXPECT_GE(H5Aread(attr, type, &text), 0) << name;
  std::string value = text != nullptr ? text : "";
  H5free_memory(text);
  H5Tclose(type);
  H5Aclose(attr);
  return value;
}

TEST(StatisticsFields, EveryRowRoundTripsThroughTheResultsFile) {
  const fs::path dir =
      fs::temp_directory_path() / ("floatsweep_fields_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string path = (dir / "fields.h5").string();

  core::CaseResults result;
  result.id = "fields";
  core::ChannelSummary channel;
  channel.name = "connections/hawser/tension";
  channel.units = "kN";
  channel.statistics = distinct_statistics();
  result.channels.push_back(channel);
  io::write_results_file(path, {result}, io::ProgramInfo{"test"});

  const auto summaries = io::read_summaries(path);
  ASSERT_EQ(summaries.size(), 1u);
  ASSERT_EQ(summaries[0].channels.size(), 1u);
  const core::Statistics& in = channel.statistics;
  const core::Statistics& out = summaries[0].channels[0].statistics;
  EXPECT_TRUE(same_bits(out.mean, in.mean));
  EXPECT_TRUE(same_bits(out.std, in.std));
  EXPECT_TRUE(same_bits(out.min, in.min));
  EXPECT_TRUE(same_bits(out.max, in.max));
  EXPECT_TRUE(same_bits(out.skewness, in.skewness));
  EXPECT_TRUE(same_bits(out.kurtosis, in.kurtosis));
  EXPECT_TRUE(std::isnan(out.zero_upcrossing_period_s));
  EXPECT_EQ(out.samples, in.samples);

  // Each row is a scalar dataset of its name with its units, and nothing else is there.
  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(file, 0);
  const hid_t group =
      H5Gopen2(file, "/cases/fields/statistics/connections/hawser/tension", H5P_DEFAULT);
  ASSERT_GE(group, 0);
  H5G_info_t info;
  ASSERT_GE(H5Gget_info(group, &info), 0);
  EXPECT_EQ(info.nlinks, core::kStatisticFields.size());
  for (const core::StatisticField& field : core::kStatisticFields) {
    const std::string name(field.name);
    const hid_t dataset = H5Dopen2(group, name.c_str(), H5P_DEFAULT);
    ASSERT_GE(dataset, 0) << name;
    EXPECT_EQ(string_attribute(dataset, "units"),
              field.in_channel_units ? channel.units : std::string(field.units))
        << name;
    H5Dclose(dataset);
  }
  H5Gclose(group);
  H5Fclose(file);
  fs::remove_all(dir);
}

}  // namespace
