#include "io/summary_format.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

#include "engine/core/statistics_fields.hpp"
#include "io/json_writer.hpp"

namespace floatsweep::io {

namespace {

/// The statistics shown in the table: the fields with a summary heading.
constexpr std::size_t kShownStatistics = [] {
  std::size_t n = 0;
  for (const core::StatisticField& field : core::kStatisticFields)
    n += !field.summary_heading.empty();
  return n;
}();
constexpr std::size_t kColumns = 2 + kShownStatistics;  // channel, units, the statistics
using Row = std::array<std::string, kColumns>;

Row header_row() {
  Row row{"channel", "units"};
  std::size_t c = 2;
  for (const core::StatisticField& field : core::kStatisticFields) {
    if (!field.summary_heading.empty()) row[c++] = field.summary_heading;
  }
  return row;
}

std::string format_number(double value) {
  // glibc prints "-nan" for a NaN with its sign bit set; the sign of a NaN means nothing.
  if (std::isnan(value)) return "nan";
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.5g", value);
  return buffer;
}

Row channel_row(const ChannelStats& channel) {
  Row row{channel.name, channel.units};
  std::size_t c = 2;
  for (const core::StatisticField& field : core::kStatisticFields) {
    if (!field.summary_heading.empty()) {
      row[c++] = format_number(core::value_of(channel.statistics, field));
    }
  }
  return row;
}

/// Text columns (channel, units) align left, numbers right; two spaces between columns.
std::string format_row(const Row& row, const std::array<std::size_t, kColumns>& widths) {
  std::string line = "  ";
  for (std::size_t c = 0; c < kColumns; ++c) {
    const std::string pad(widths[c] - row[c].size(), ' ');
    if (c > 0) line += "  ";
    line += c < 2 ? row[c] + pad : pad + row[c];
  }
  line.erase(line.find_last_not_of(' ') + 1);
  return line + "\n";
}

/// An error message, each of its lines indented under "  error: ".
std::string format_error(const std::string& error) {
  std::string out = "  error: ";
  for (char c : error) {
    out += c;
    if (c == '\n') out += "    ";
  }
  return out + "\n";
}

}  // namespace

/// A table's scalars on one line, then its columns, one row per index value (the offset
/// test's restoring curve; a decay's cycles are in the file, its fit is the line).
std::string format_table(const core::Table& t) {
  std::string out = "  " + t.path + ":";
  for (const core::TableColumn& s : t.scalars) {
    out += " " + s.name + " " + format_number(s.values.front()) +
           (s.units.empty() ? std::string() : " " + s.units) + ";";
  }
  if (!t.scalars.empty()) {
    out.back() = '\n';
    return out + "    (" + std::to_string(t.index.values.size()) + " " + t.index.name + "s in " +
           t.path + "/)\n";
  }
  out += "\n";
  std::vector<std::string> heads{t.index.name + " [" + t.index.units + "]"};
  for (const core::TableColumn& c : t.columns) heads.push_back(c.name + " [" + c.units + "]");
  std::vector<std::size_t> widths;
  for (const auto& h : heads) widths.push_back(h.size());
  std::vector<std::vector<std::string>> rows;
  for (std::size_t i = 0; i < t.index.values.size(); ++i) {
    std::vector<std::string> row{format_number(t.index.values[i])};
    for (const core::TableColumn& c : t.columns) row.push_back(format_number(c.values[i]));
    for (std::size_t k = 0; k < row.size(); ++k) widths[k] = std::max(widths[k], row[k].size());
    rows.push_back(std::move(row));
  }
  auto line = [&](const std::vector<std::string>& cells) {
    std::string l = "   ";
    for (std::size_t k = 0; k < cells.size(); ++k) {
      l.append(1 + widths[k] - cells[k].size(), ' ');  // right-aligned numbers
      l.append(cells[k]);
    }
    l.push_back('\n');
    return l;
  };
  out += line(heads);
  for (const auto& r : rows) out += line(r);
  return out;
}

std::string format_summary_table(const std::vector<CaseSummary>& cases) {
  if (cases.empty()) return "no cases\n";
  std::array<std::size_t, kColumns> widths{};
  const auto widen = [&](const Row& row) {
    for (std::size_t c = 0; c < kColumns; ++c) widths[c] = std::max(widths[c], row[c].size());
  };
  const Row header = header_row();
  widen(header);
  for (const CaseSummary& summary : cases) {
    for (const ChannelStats& channel : summary.channels) widen(channel_row(channel));
  }

  std::string out;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const CaseSummary& summary = cases[i];
    if (i > 0) out += "\n";
    out += "case " + summary.id + ": " + summary.status + " (" +
           format_number(summary.wall_time_s) + " s)\n";
    if (!summary.error.empty()) out += format_error(summary.error);
    if (summary.channels.empty()) {
      out += "  (no statistics)\n";
      continue;
    }
    out += format_row(header, widths);
    for (const ChannelStats& channel : summary.channels) {
      out += format_row(channel_row(channel), widths);
    }
    for (const core::Table& t : summary.tables) out += format_table(t);
  }
  return out;
}

std::string format_summary_json(const std::vector<CaseSummary>& cases) {
  JsonWriter json;
  json.begin_object().key("cases").begin_object();
  for (const CaseSummary& summary : cases) {
    json.key(summary.id).begin_object();
    json.key("status").string(summary.status);
    if (summary.status != "done") json.key("error").string(summary.error);
    json.key("channels").begin_object();
    for (const ChannelStats& channel : summary.channels) {
      json.key(channel.name).begin_object();
      for (const core::StatisticField& field : core::kStatisticFields) {
        if (field.in_summary_json) {
          json.key(field.name).number(core::value_of(channel.statistics, field));
        }
      }
      json.end_object();
    }
    json.end_object();
    // tables by their path: scalars as numbers, the index and columns as arrays
    for (const core::Table& t : summary.tables) {
      json.key(t.path).begin_object();
      for (const core::TableColumn& s : t.scalars) json.key(s.name).number(s.values.front());
      for (const core::TableColumn* c : {&t.index}) {
        json.key(c->name).begin_array();
        for (const double v : c->values) json.number(v);
        json.end_array();
      }
      for (const core::TableColumn& c : t.columns) {
        json.key(c.name).begin_array();
        for (const double v : c.values) json.number(v);
        json.end_array();
      }
      json.end_object();
    }
    json.end_object();
  }
  json.end_object().end_object();
  return json.str();
}

}  // namespace floatsweep::io
