#include "scheduler/execute/case_row.hpp"

#include <cmath>
#include <filesystem>
#include <limits>

#include "engine/core/errors.hpp"
#include "engine/post/statistics.hpp"
#include "io/json_writer.hpp"
#include "io/results_reader.hpp"
#include "scheduler/execute/h5_util.hpp"

namespace floatsweep::scheduler {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

TableValues table_values(const core::Statistics& s, double duration_s) {
  const double tz = s.zero_upcrossing_period_s;
  // rayleigh_mpm gives 0 when undefined; a table holds NaN there, which plots as a gap.
  const bool defined =
      std::isfinite(tz) && tz > 0.0 && std::isfinite(duration_s) && duration_s >= tz;
  return {s.mean, s.std, s.min, s.max, defined ? engine::post::rayleigh_mpm(s, duration_s) : kNaN};
}

double duration_of(const std::vector<double>& time_s) {
  return time_s.size() < 2 ? 0.0 : time_s.back() - time_s.front();
}

}  // namespace

std::string parameters_json(const std::map<std::string, std::string>& parameters) {
  io::JsonWriter json;
  json.begin_object();
  for (const auto& [name, value] : parameters) json.key(name).string(value);
  json.end_object();
  return json.str();
}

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

    io::h5::silence_error_printing();
    io::h5::File f{
        io::h5::check_id(H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), file, "cannot open")};
    const std::string where = "/cases/" + id;
    io::h5::Group g{io::h5::check_id(H5Gopen2(f.get(), where.c_str(), H5P_DEFAULT), file,
                                     "cannot open " + where)};
    out.input = h5util::read_string(file, g.get(), "input");
    if (out.row.done) {
      const std::vector<double> time = h5util::exists(file, g.get(), "time")
                                           ? h5util::read_doubles(file, g.get(), "time")
                                           : std::vector<double>{};
      const double duration = duration_of(time);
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
