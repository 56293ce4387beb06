#include "scheduler/execute/campaign_summary.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "engine/core/errors.hpp"
#include "scheduler/campaign/case_id.hpp"
#include "scheduler/execute/case_row.hpp"
#include "scheduler/execute/h5_util.hpp"

namespace floatsweep::scheduler {
namespace h5 = io::h5;

namespace {

using Table = std::vector<std::vector<std::string>>;

std::string number(double value) {
  if (std::isnan(value)) return "-";
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.5g", value);
  return buffer;
}

bool is_number(const std::string& text) {
  if (text == "-") return true;
  char* end = nullptr;
  std::strtod(text.c_str(), &end);
  return !text.empty() && end == text.c_str() + text.size();
}

/// Columns separated by two spaces: numbers right-aligned, text left-aligned.
std::string format_table(const Table& rows) {
  std::vector<std::size_t> width;
  std::vector<bool> numeric;
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const auto& row = rows[r];
    width.resize(std::max(width.size(), row.size()), 0);
    numeric.resize(width.size(), true);
    for (std::size_t i = 0; i < row.size(); ++i) {
      width[i] = std::max(width[i], row[i].size());
      if (r > 0 && !row[i].empty() && !is_number(row[i])) numeric[i] = false;
    }
  }
  std::string out;
  for (const auto& row : rows) {
    std::string line = " ";
    for (std::size_t i = 0; i < row.size(); ++i) {
      const std::string pad(width[i] - row[i].size(), ' ');
      line += (i ? "  " : " ") + (numeric[i] ? pad + row[i] : row[i] + pad);
    }
    line.erase(line.find_last_not_of(' ') + 1);
    out += line + "\n";
  }
  return out;
}

[[noreturn]] void unknown(const std::string& option, const std::string& value,
                          const std::vector<std::string>& known) {
  std::string list;
  for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
  throw core::InputError({"", 0, 0, option}, "one of: " + list, "'" + value + "'");
}

struct Column {
  std::string name;
  std::vector<std::string> cells;
};

}  // namespace

std::string format_campaign_summary(const std::string& path,
                                    const std::vector<std::string>& channel_filter,
                                    const std::vector<std::string>& statistic_filter) {
  h5::silence_error_printing();
  h5::File file{
      h5::check_id(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), path, "cannot open")};
  h5::Group campaign{
      h5::check_id(H5Gopen2(file.get(), "campaign", H5P_DEFAULT), path, "cannot open /campaign")};
  const hid_t g = campaign.get();
  const auto ids = h5util::read_strings(path, g, "id");
  const auto statuses = h5util::read_strings(path, g, "status");
  const auto errors = h5util::read_strings(path, g, "error");
  const auto wall = h5util::read_doubles(path, g, "wall_time_s");
  const std::string name = h5util::read_string_attribute(path, g, "name");

  std::vector<Column> parameters;
  for (const auto& p : h5util::read_strings(path, g, "parameters")) {
    Column c{p, {}};
    h5::Dataset ds{h5::check_id(H5Dopen2(g, p.c_str(), H5P_DEFAULT), path, "cannot open " + p)};
    h5::Type type{H5Dget_type(ds.get())};
    if (H5Tget_class(type.get()) == H5T_STRING) {
      c.cells = h5util::read_strings(path, g, p.c_str());
    } else {
      for (double x : h5util::read_doubles(path, g, p.c_str()))
        c.cells.push_back(canonical_number(x));
    }
    parameters.push_back(std::move(c));
  }

  h5::Group stats{h5::check_id(H5Gopen2(g, "statistics", H5P_DEFAULT), path,
                               "cannot open /campaign/statistics")};
  const auto channels = h5util::read_strings(path, stats.get(), "channels");
  const auto units = h5util::read_strings(path, stats.get(), "units");
  std::vector<std::string> statistic_names(kTableStatistics.begin(), kTableStatistics.end());
  for (const auto& s : statistic_filter)
    if (std::find(statistic_names.begin(), statistic_names.end(), s) == statistic_names.end())
      unknown("--statistic", s, statistic_names);
  for (const auto& c : channel_filter)
    if (std::find(channels.begin(), channels.end(), c) == channels.end())
      unknown("--channel", c, channels);
  const auto& chosen_statistics = statistic_filter.empty() ? statistic_names : statistic_filter;

  std::size_t failed = 0;
  for (const auto& s : statuses) failed += s != "done";
  long long total = 0;
  {
    h5::Attribute a{h5::check_id(H5Aopen(g, "cases_total", H5P_DEFAULT), path, "cases_total")};
    h5::check(H5Aread(a.get(), H5T_NATIVE_LLONG, &total), path, "cannot read cases_total");
  }
  char head[256];
  std::snprintf(head, sizeof head, "campaign %s: %zu of %lld cases finished, %zu failed\n",
                name.c_str(), ids.size(), total, failed);
  std::string out = head;

  Table cases{{"id", "status"}};
  for (const auto& p : parameters) cases.front().push_back(p.name);
  cases.front().push_back("wall [s]");
  cases.front().push_back("error");
  for (std::size_t i = 0; i < ids.size(); ++i) {
    std::vector<std::string> row{ids[i], statuses[i]};
    for (const auto& p : parameters) row.push_back(p.cells[i]);
    row.push_back(number(wall[i]));
    // The first line of the error: the whole message is in the case's `error` attribute.
    row.push_back(errors[i].substr(0, errors[i].find('\n')));
    cases.push_back(std::move(row));
  }
  out += "\n" + format_table(cases);

  std::vector<std::vector<double>> values;
  for (const auto& s : chosen_statistics)
    values.push_back(h5util::read_doubles(path, stats.get(), s.c_str()));
  const std::size_t nc = channels.size();
  for (std::size_t c = 0; c < nc; ++c) {
    if (!channel_filter.empty() && std::find(channel_filter.begin(), channel_filter.end(),
                                             channels[c]) == channel_filter.end())
      continue;
    out += "\nchannel " + channels[c] + " [" + units[c] + "]\n";
    Table t{{"id"}};
    for (const auto& p : parameters) t.front().push_back(p.name);
    for (const auto& s : chosen_statistics) t.front().push_back(s);
    for (std::size_t i = 0; i < ids.size(); ++i) {
      std::vector<std::string> row{ids[i]};
      for (const auto& p : parameters) row.push_back(p.cells[i]);
      for (const auto& v : values) row.push_back(number(v[i * nc + c]));
      t.push_back(std::move(row));
    }
    out += format_table(t);
  }
  return out;
}

}  // namespace floatsweep::scheduler
