#include "scheduler/execute/case_row.hpp"

#include <cmath>
#include <filesystem>
#include <limits>

#include "engine/core/errors.hpp"
#include "engine/core/statistics_fields.hpp"
#include "engine/post/statistics.hpp"
#include "io/results_reader.hpp"

namespace floatsweep::scheduler {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

TableValues table_values(const core::Statistics& s, double duration_s) {
  TableValues values{};
  for (std::size_t k = 0; k < io::kTableStatistics.size(); ++k) {
    if (const core::StatisticField* field = core::find_statistic_field(io::kTableStatistics[k])) {
      values[k] = core::value_of(s, *field);
      continue;
    }
    // rayleigh_mpm, the one derived statistic: 0 from post when undefined; a table holds
    // NaN there, which plots as a gap.
    const double tz = s.zero_upcrossing_period_s;
    const bool defined =
        std::isfinite(tz) && tz > 0.0 && std::isfinite(duration_s) && duration_s >= tz;
    values[k] = defined ? engine::post::rayleigh_mpm(s, duration_s) : kNaN;
  }
  return values;
}

double duration_of(const std::vector<double>& time_s) {
  return time_s.size() < 2 ? 0.0 : time_s.back() - time_s.front();
}

}  // namespace

CaseRow row_from_results(const core::CaseResults& results) {
  CaseRow row;
  row.done = results.status == core::CaseStatus::done;
  row.error = results.error;
  row.wall_time_s = results.wall_time_s;
  if (!row.done) return row;
  const double duration = duration_of(results.time_s);
  for (const auto& c : results.channels)
    row.channels.push_back({c.name, c.units, table_values(c.statistics, duration)});
  return row;
}

std::optional<StoredCase> read_stored_case(const std::string& file, const std::string& id,
                                           std::string& why) {
  why.clear();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) return std::nullopt;
  try {
    const auto summaries = io::read_summaries(file);
    if (summaries.size() != 1 || summaries.front().id != id) {
      why = "does not hold exactly case " + id;
      return std::nullopt;
    }
    const io::CaseSummary& s = summaries.front();
    if (s.status != "done" && s.status != "failed") {
      why = "case status is '" + s.status + "'";
      return std::nullopt;
    }
    StoredCase out;
    out.parameters_json = s.parameters_json;
    out.row.done = s.status == "done";
    out.row.error = s.error;
    out.row.wall_time_s = s.wall_time_s;

    const io::CaseInput input = io::read_case_input(file, id);
    out.input = input.yaml;
    if (out.row.done) {
      const double duration = duration_of(input.time_s);
      for (const auto& c : s.channels)
        out.row.channels.push_back({c.name, c.units, table_values(c.statistics, duration)});
    }
    return out;
  } catch (const core::Error& e) {
    why = e.what();
    return std::nullopt;
  }
}

}  // namespace floatsweep::scheduler
