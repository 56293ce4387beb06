#include "io/results_writer.hpp"

#include <hdf5.h>
#include <hdf5_hl.h>

#include <algorithm>
#include <cstdint>
#include <set>
#include <string_view>
#include <variant>

#include "engine/core/errors.hpp"
#include "engine/core/statistics_fields.hpp"
#include "io/h5_handle.hpp"
#include "io/h5_util.hpp"
#include "io/json_writer.hpp"
#include "io/results_format.hpp"
#include "io/results_writer_names.hpp"

namespace floatsweep::io {

namespace {

/// The file being written: its user-facing path (for messages) and the open file.
struct Target {
  const std::string& path;
  hid_t file;
};

[[noreturn]] void reject(const Target& t, const std::string& what) {
  throw core::FileError(t.path, what);
}

std::string join(const std::vector<std::string>& parts, std::string_view separator) {
  std::string out;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    if (i > 0) out += separator;
    out += parts[i];
  }
  return out;
}

/// Splits a relative object path ("bodies/fpso/motion") into its components, rejecting
/// empty ones and "." or ".." (HDF5 would resolve or misplace them).
std::vector<std::string> split_path(const Target& t, const std::string& relative,
                                    const std::string& what) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (true) {
    const std::size_t slash = relative.find('/', start);
    const std::string part = relative.substr(start, slash - start);
    if (part.empty() || part == "." || part == "..") {
      reject(t, "invalid " + what + " '" + relative + "'");
    }
    parts.push_back(part);
    if (slash == std::string::npos) return parts;
    start = slash + 1;
  }
}

h5::Group open_or_create_group(const Target& t, hid_t parent, const std::string& name,
                               const std::string& where) {
  const bool exists = h5::check_tri(H5Lexists(parent, name.c_str(), H5P_DEFAULT), t.path,
                                    "cannot look up " + where);
  if (!exists) return h5::create_group(t.path, parent, name, where);
  return h5::Group{h5::check_id(H5Gopen2(parent, name.c_str(), H5P_DEFAULT), t.path,
                                "cannot open group " + where + " (is it a dataset?)")};
}

/// Opens or creates the groups parts[0..count) below `parent` (at `where`); returns the last
/// one and appends its path to `where`.
h5::Group ensure_groups(const Target& t, hid_t parent, const std::vector<std::string>& parts,
                        std::size_t count, std::string& where) {
  h5::Group current{
      h5::check_id(H5Gopen2(parent, ".", H5P_DEFAULT), t.path, "cannot open " + where)};
  for (std::size_t i = 0; i < count; ++i) {
    where += "/" + parts[i];
    current = open_or_create_group(t, current.get(), parts[i], where);
  }
  return current;
}

void write_long_name(const Target& t, hid_t object, const std::string& where,
                     const std::string& long_name) {
  h5::write_string_attribute(t.path, object, where, "long_name", long_name);
}

void write_scalar(const Target& t, hid_t parent, const std::string& name, const std::string& where,
                  double value, const std::string& units, const std::string& long_name) {
  const std::string at = where + "/" + name;
  h5::Dataset d = h5::write_doubles(t.path, parent, name, at, std::span(&value, 1), {}, units);
  write_long_name(t, d.get(), at, long_name);
}

void write_scalar(const Target& t, hid_t parent, const std::string& name, const std::string& where,
                  std::size_t value, const std::string& units, const std::string& long_name) {
  const std::string path_in_file = where + "/" + name;
  const std::string what = "cannot write dataset " + path_in_file;
  const auto count = static_cast<std::int64_t>(value);
  h5::Space space = h5::simple_space(t.path, {});
  h5::Dataset dataset{h5::check_id(H5Dcreate2(parent, name.c_str(), H5T_STD_I64LE, space.get(),
                                              H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                                   t.path, what)};
  h5::check(H5Dwrite(dataset.get(), H5T_NATIVE_INT64, H5S_ALL, H5S_ALL, H5P_DEFAULT, &count),
            t.path, what);
  h5::write_string_attribute(t.path, dataset.get(), path_in_file, "units", units);
  write_long_name(t, dataset.get(), path_in_file, long_name);
}

/// The coordinate along the columns of 2-D series `dataset` (at `where`) in `parent`: a
/// dimension scale beside it (e.g. bodies/<body>/dof), attached to its dimension 1.
void attach_column_dimension(const Target& t, hid_t parent, const std::string& parent_where,
                             hid_t dataset, const std::string& where, const core::Dataset& data) {
  const ColumnDimension dim = column_dimension(data);
  const std::string at = parent_where + "/" + dim.name;
  if (h5::check_tri(H5Lexists(parent, dim.name.c_str(), H5P_DEFAULT), t.path,
                    "cannot look up " + at)) {
    reject(t, "dataset " + where + " needs the coordinate " + at + ", which exists");
  }
  h5::Dataset scale = dim.numeric()
                          ? h5::write_int64s(t.path, parent, dim.name, at, dim.numbers, dim.units)
                          : h5::write_strings(t.path, parent, dim.name, at, dim.labels);
  write_long_name(t, scale.get(), at, dim.long_name);
  h5::make_scale(t.path, scale.get(), at, dim.name);
  h5::attach_scale(t.path, dataset, scale.get(), 1, where);
}

void write_time_series(const Target& t, hid_t case_group, const std::string& case_where, hid_t time,
                       std::size_t nt, const core::Dataset& data) {
  const std::string where = case_where + "/" + data.path;
  const std::size_t columns = data.columns();
  if (columns == 0) reject(t, "dataset " + where + " has no columns");
  if (data.column_units.size() != columns) {
    reject(t, "dataset " + where + " has " + std::to_string(columns) + " column names but " +
                  std::to_string(data.column_units.size()) + " units");
  }
  if (data.values.size() != nt * columns) {
    reject(t, "dataset " + where + " has " + std::to_string(data.values.size()) +
                  " values, expected " + std::to_string(nt) + " samples x " +
                  std::to_string(columns) + " columns");
  }
  if (nt == 0) return;  // a case that failed before its first sample: nothing to write

  const std::vector<std::string> parts = split_path(t, data.path, "dataset path");
  std::string parent_where = case_where;
  h5::Group parent = ensure_groups(t, case_group, parts, parts.size() - 1, parent_where);
  std::vector<hsize_t> dims{nt};
  if (columns > 1) dims.push_back(columns);
  h5::Dataset dataset =
      h5::write_doubles(t.path, parent.get(), parts.back(), where, data.values, dims,
                        joined_units(data.column_units), h5::Compression::when_large);
  h5::write_string_attribute(t.path, dataset.get(), where, "columns",
                             join(data.column_names, ", "));
  write_long_name(t, dataset.get(), where, series_long_name(data.path));
  h5::attach_scale(t.path, dataset.get(), time, 0, where);
  h5::link_scale(t.path, time, parent.get(), "time", parent_where);
  if (columns > 1) {
    attach_column_dimension(t, parent.get(), parent_where, dataset.get(), where, data);
  }
}

void write_statistics(const Target& t, hid_t statistics, const std::string& statistics_where,
                      const core::ChannelSummary& channel) {
  const std::vector<std::string> parts = split_path(t, channel.name, "channel name");
  std::string where = statistics_where;
  h5::Group group = ensure_groups(t, statistics, parts, parts.size(), where);
  const core::Statistics& s = channel.statistics;
  const hid_t g = group.get();
  h5::write_string_attribute(t.path, g, where, "units", channel.units);
  for (const core::StatisticField& field : core::kStatisticFields) {
    const std::string name(field.name);
    const std::string units = field.in_channel_units ? channel.units : std::string(field.units);
    const std::string long_name = statistic_long_name(name, channel.name);
    std::visit([&](auto member) { write_scalar(t, g, name, where, s.*member, units, long_name); },
               field.member);
  }
}

void write_spectrum(const Target& t, hid_t spectra, const std::string& spectra_where,
                    const core::ChannelSummary& channel) {
  const core::Spectrum& spectrum = channel.spectrum;
  const std::vector<std::string> parts = split_path(t, channel.name, "channel name");
  std::string where = spectra_where;
  h5::Group group = ensure_groups(t, spectra, parts, parts.size(), where);
  if (spectrum.omega_rad_s.size() != spectrum.density.size()) {
    reject(t, "spectrum " + where + " has " + std::to_string(spectrum.omega_rad_s.size()) +
                  " frequencies but " + std::to_string(spectrum.density.size()) + " densities");
  }
  const std::vector<hsize_t> dims{spectrum.omega_rad_s.size()};
  h5::Dataset frequency =
      h5::write_doubles(t.path, group.get(), "frequency", where + "/frequency",
                        spectrum.omega_rad_s, dims, "rad/s", h5::Compression::when_large);
  write_long_name(t, frequency.get(), where + "/frequency", "angular frequency");
  h5::make_scale(t.path, frequency.get(), where + "/frequency", "frequency");
  h5::Dataset density =
      h5::write_doubles(t.path, group.get(), "density", where + "/density", spectrum.density, dims,
                        spectral_density_units(channel.units), h5::Compression::when_large);
  write_long_name(t, density.get(), where + "/density",
                  "one-sided spectral density of " + channel.name);
  h5::attach_scale(t.path, density.get(), frequency.get(), 0, where + "/density");
}

// A table (core::Table) as group `path`: its index a dimension scale, every column a 1-D
// dataset on it (a column name with '/' in groups below), every scalar a 0-d dataset; each
// with its units.
void write_table(const Target& t, hid_t case_group, const std::string& case_where,
                 const core::Table& table) {
  const std::vector<std::string> parts = split_path(t, table.path, "table path");
  std::string where = case_where;
  h5::Group group = ensure_groups(t, case_group, parts, parts.size(), where);
  const hid_t g = group.get();
  const std::size_t n = table.index.values.size();
  const std::vector<hsize_t> dims{n};
  const std::string index_where = where + "/" + table.index.name;
  h5::Dataset index = h5::write_doubles(t.path, g, table.index.name, index_where,
                                        table.index.values, dims, table.index.units);
  write_long_name(t, index.get(), index_where, table_long_name(table.index.name));
  h5::make_scale(t.path, index.get(), index_where, table.index.name);
  // what a reader knows a table by: the name of its index
  h5::write_string_attribute(t.path, g, where, "table_index", table.index.name);
  for (const core::TableColumn& column : table.columns) {
    if (column.values.size() != n) {
      reject(t, "table column " + where + "/" + column.name + " has " +
                    std::to_string(column.values.size()) + " values, expected " +
                    std::to_string(n));
    }
    const std::vector<std::string> names = split_path(t, column.name, "column name");
    std::string column_where = where;
    h5::Group parent = ensure_groups(t, g, names, names.size() - 1, column_where);
    const std::string at = column_where + "/" + names.back();
    h5::Dataset d = h5::write_doubles(t.path, parent.get(), names.back(), at, column.values, dims,
                                      column.units);
    write_long_name(t, d.get(), at, table_long_name(column.name));
    h5::attach_scale(t.path, d.get(), index.get(), 0, at);
    // a column in a group below the table's (offset/lines/<line>/...) sees its index there
    h5::link_scale(t.path, index.get(), parent.get(), table.index.name, column_where);
  }
  for (const core::TableColumn& scalar : table.scalars) {
    if (scalar.values.size() != 1) reject(t, "table scalar " + where + "/" + scalar.name);
    write_scalar(t, g, scalar.name, where, scalar.values.front(), scalar.units,
                 table_long_name(scalar.name));
  }
}

void write_case(const Target& t, hid_t cases, const core::CaseResults& result) {
  if (result.id.empty() || result.id.find('/') != std::string::npos || result.id == "." ||
      result.id == "..") {
    reject(t, "invalid case id '" + result.id + "' (must be non-empty, without '/')");
  }
  const std::string where = "/cases/" + result.id;
  h5::Group group = h5::create_group(t.path, cases, result.id, where);
  const hid_t g = group.get();
  const bool done = result.status == core::CaseStatus::done;
  h5::write_string_attribute(t.path, g, where, "status", done ? "done" : "failed");
  h5::write_string_attribute(t.path, g, where, "error", done ? std::string() : result.error);
  h5::write_double_attribute(t.path, g, where, "wall_time_s", result.wall_time_s);
  h5::write_string_attribute(t.path, g, where, "parameters", parameters_json(result.parameters));
  h5::Dataset input =
      h5::write_strings(t.path, g, "input", where + "/input", {result.input_yaml}, /*scalar=*/true);
  write_long_name(t, input.get(), where + "/input", "the case file as it was run (YAML)");

  const std::size_t nt = result.time_s.size();
  h5::Dataset time;
  if (nt > 0) {
    time = h5::write_doubles(t.path, g, "time", where + "/time", result.time_s, {nt}, "s",
                             h5::Compression::when_large);
    write_long_name(t, time.get(), where + "/time", "time");
    h5::make_scale(t.path, time.get(), where + "/time", "time");
  }
  for (const core::Dataset& data : result.datasets) {
    write_time_series(t, g, where, time.get(), nt, data);
  }

  if (!result.channels.empty()) {
    const std::string statistics_where = where + "/statistics";
    h5::Group statistics = h5::create_group(t.path, g, "statistics", statistics_where);
    for (const core::ChannelSummary& channel : result.channels) {
      write_statistics(t, statistics.get(), statistics_where, channel);
    }
  }
  const bool any_spectrum =
      std::any_of(result.channels.begin(), result.channels.end(),
                  [](const core::ChannelSummary& c) { return !c.spectrum.omega_rad_s.empty(); });
  for (const core::Table& table : result.tables) write_table(t, g, where, table);
  if (any_spectrum) {
    const std::string spectra_where = where + "/spectra";
    h5::Group spectra = h5::create_group(t.path, g, "spectra", spectra_where);
    for (const core::ChannelSummary& channel : result.channels) {
      if (!channel.spectrum.omega_rad_s.empty() || !channel.spectrum.density.empty()) {
        write_spectrum(t, spectra.get(), spectra_where, channel);
      }
    }
  }
}

void write_campaign(const Target& t, const std::vector<core::CaseResults>& cases) {
  h5::Group campaign = h5::create_group(t.path, t.file, "campaign", "/campaign");
  std::vector<std::string> ids, statuses;
  for (const core::CaseResults& result : cases) {
    ids.push_back(result.id);
    statuses.push_back(result.status == core::CaseStatus::done ? "done" : "failed");
  }
  h5::Dataset id = h5::write_strings(t.path, campaign.get(), "id", "/campaign/id", ids);
  write_long_name(t, id.get(), "/campaign/id", "case id");
  h5::Dataset status =
      h5::write_strings(t.path, campaign.get(), "status", "/campaign/status", statuses);
  write_long_name(t, status.get(), "/campaign/status", "case status (done or failed)");
  // the case id as a dimension, as a campaign's index has it
  h5::make_scale(t.path, id.get(), "/campaign/id", "id");
  h5::attach_scale(t.path, status.get(), id.get(), 0, "/campaign/status");
}

}  // namespace

std::string parameters_json(const std::map<std::string, std::string>& parameters) {
  JsonWriter json;
  json.begin_object();
  for (const auto& [name, value] : parameters) json.key(name).string(value);
  json.end_object();
  return json.str();
}

std::string joined_units(const std::vector<std::string>& column_units) {
  const bool uniform = std::all_of(column_units.begin(), column_units.end(),
                                   [&](const std::string& u) { return u == column_units.front(); });
  return uniform && !column_units.empty() ? column_units.front() : join(column_units, ", ");
}

std::string spectral_density_units(const std::string& units) {
  if (units.empty() || units == "1") return "s/rad";
  // Compound units need parentheses: (m/s)^2, not m/s^2.
  const bool compound = units.find_first_of(" /*^.") != std::string::npos;
  return (compound ? "(" + units + ")" : units) + "^2 s/rad";
}

void write_results_file(const std::string& path, const std::vector<core::CaseResults>& cases,
                        const ProgramInfo& info) {
  std::set<std::string> seen;
  for (const core::CaseResults& result : cases) {
    if (!seen.insert(result.id).second) {
      throw core::FileError(path, "duplicate case id '" + result.id + "'");
    }
  }
  h5::write_file_atomically(path, [&](hid_t file) {
    const Target t{path, file};
    write_root_attributes(path, file, info.version);
    {
      h5::Group group = h5::create_group(path, file, "cases", "/cases");
      for (const core::CaseResults& result : cases) write_case(t, group.get(), result);
    }
    write_campaign(t, cases);
  });
}

}  // namespace floatsweep::io
