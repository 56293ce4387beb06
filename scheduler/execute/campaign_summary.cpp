#include "scheduler/execute/campaign_summary.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "engine/core/errors.hpp"
#include "io/campaign_index.hpp"
#include "scheduler/campaign/case_id.hpp"

namespace floatsweep::scheduler {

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
  const io::IndexTable index = io::read_index_file(path);
  const auto& ids = index.ids;
  const auto& statuses = index.statuses;
  const auto& errors = index.errors;
  const auto& wall = index.wall_time_s;

  std::vector<Column> parameters;
  for (const auto& p : index.parameters) {
    // Headed by the dataset's name, as a reader of /campaign sees it.
    Column c{io::parameter_dataset_name(p.name), {}};
    if (p.numeric) {
      for (double x : p.numbers) c.cells.push_back(canonical_number(x));
    } else {
      c.cells = p.texts;
    }
    parameters.push_back(std::move(c));
  }

  const auto& channels = index.channels;
  const auto& units = index.channel_units;
  std::vector<std::string> statistic_names(io::kTableStatistics.begin(),
                                           io::kTableStatistics.end());
  for (const auto& s : statistic_filter)
    if (std::find(statistic_names.begin(), statistic_names.end(), s) == statistic_names.end())
      unknown("--statistic", s, statistic_names);
  for (const auto& c : channel_filter)
    if (std::find(channels.begin(), channels.end(), c) == channels.end())
      unknown("--channel", c, channels);
  const auto& chosen_statistics = statistic_filter.empty() ? statistic_names : statistic_filter;

  std::size_t failed = 0;
  for (const auto& s : statuses) failed += s != "done";
  char head[256];
  std::snprintf(head, sizeof head, "campaign %s: %zu of %zu cases finished, %zu failed\n",
                index.campaign_name.c_str(), ids.size(), index.cases_total, failed);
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

  std::vector<const std::vector<double>*> values;
  for (const auto& s : chosen_statistics) {
    const auto k = std::find(statistic_names.begin(), statistic_names.end(), s);
    values.push_back(&index.statistics[k - statistic_names.begin()]);
  }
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
      for (const auto* v : values) row.push_back(number((*v)[i * nc + c]));
      t.push_back(std::move(row));
    }
    out += format_table(t);
  }
  return out;
}

}  // namespace floatsweep::scheduler
