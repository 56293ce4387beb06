// `floatsweep summary` output: the text table and the contract's JSON, checked exactly.

#include "io/summary_format.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace io = floatsweep::io;

namespace {

io::ChannelStats channel(std::string name, std::string units, double mean, double std_dev,
                         double min, double max, double tz) {
  io::ChannelStats c;
  c.name = std::move(name);
  c.units = std::move(units);
  c.statistics.mean = mean;
  c.statistics.std = std_dev;
  c.statistics.min = min;
  c.statistics.max = max;
  c.statistics.skewness = 0.25;
  c.statistics.kurtosis = 3;
  c.statistics.zero_upcrossing_period_s = tz;
  c.statistics.samples = 100;
  return c;
}

std::vector<io::CaseSummary> small_campaign() {
  io::CaseSummary done;
  done.id = "hs2_tp8";
  done.status = "done";
  done.wall_time_s = 12.5;
  done.channels.push_back(
      channel("bodies/fpso/surge", "m", -1.234567, 0.5, -3.25, 1.0 / 3.0, 98.76543));
  done.channels.push_back(channel("connections/hawser/tension", "kN", 1234567.0, 12.0, 1e-7, 2e6,
                                  std::numeric_limits<double>::quiet_NaN()));
  io::CaseSummary failed;
  failed.id = "hs4_tp10";
  failed.status = "failed";
  failed.error = "Newton did not converge\nat \"fpso\"";
  failed.wall_time_s = 0.75;
  return {done, failed};
}

TEST(SummaryTable, AlignedBlocksPerCase) {
  const std::string table = io::format_summary_table(small_campaign());
  EXPECT_EQ(table,
            "case hs2_tp8: done (12.5 s)\n"
            "  channel                     units        mean  std    min      max  Tz [s]\n"
            "  bodies/fpso/surge           m         -1.2346  0.5  -3.25  0.33333  98.765\n"
            "  connections/hawser/tension  kN     1.2346e+06   12  1e-07    2e+06     nan\n"
            "\n"
            "case hs4_tp10: failed (0.75 s)\n"
            "  error: Newton did not converge\n"
            "    at \"fpso\"\n"
            "  (no statistics)\n");
}

TEST(SummaryTable, NoCases) {
  EXPECT_EQ(io::format_summary_table({}), "no cases\n");
}

TEST(SummaryJson, ContractShape) {
  EXPECT_EQ(io::format_summary_json(small_campaign()),
            R"({"cases": {"hs2_tp8": {"status": "done", "channels": {)"
            R"("bodies/fpso/surge": {"mean": -1.234567, "std": 0.5, "min": -3.25, )"
            R"("max": 0.3333333333333333, "skewness": 0.25, "kurtosis": 3, )"
            R"("zero_upcrossing_period": 98.76543}, )"
            R"("connections/hawser/tension": {"mean": 1234567, "std": 12, "min": 1e-07, )"
            R"("max": 2e+06, "skewness": 0.25, "kurtosis": 3, "zero_upcrossing_period": null}}}, )"
            R"("hs4_tp10": {"status": "failed", "error": "Newton did not converge\nat \"fpso\"", )"
            R"("channels": {}}}})");
}

TEST(SummaryJson, NoCases) {
  EXPECT_EQ(io::format_summary_json({}), R"({"cases": {}})");
}

}  // namespace
