#include "io/results_reader.hpp"

#include <hdf5.h>

#include <cstdint>
#include <variant>
#include <vector>

#include "engine/core/errors.hpp"
#include "engine/core/statistics_fields.hpp"
#include "io/h5_handle.hpp"
#include "io/h5_util.hpp"
#include "io/results_format.hpp"

namespace floatsweep::io {

namespace {

void read_field(const std::string& path, hid_t group, const std::string& name,
                const std::string& where, double& value) {
  value = h5::read_scalar_double(path, group, name, where);
}

void read_field(const std::string& path, hid_t group, const std::string& name,
                const std::string& where, std::size_t& value) {
  const std::int64_t count = h5::read_scalar_int64(path, group, name, where);
  value = count > 0 ? static_cast<std::size_t>(count) : 0;
}

ChannelStats read_channel(const std::string& path, hid_t group, const std::string& where,
                          const std::string& name) {
  ChannelStats channel;
  channel.name = name;
  channel.units = h5::read_string_attribute(path, group, where, "units");
  core::Statistics& s = channel.statistics;
  for (const core::StatisticField& field : core::kStatisticFields) {
    const std::string field_name(field.name);
    std::visit(
        [&](auto member) {
          read_field(path, group, field_name, where + "/" + field_name, s.*member);
        },
        field.member);
  }
  return channel;
}

/// Depth-first walk of a statistics tree: a group holding a `mean` dataset is a channel
/// named by its path relative to statistics/ (`prefix`).
void collect_channels(const std::string& path, hid_t group, const std::string& where,
                      const std::string& prefix, std::vector<ChannelStats>& out) {
  if (!prefix.empty() && h5::object_type(path, group, "mean", where + "/mean") == H5I_DATASET) {
    out.push_back(read_channel(path, group, where, prefix));
  }
  for (const std::string& name : h5::link_names(path, group, where)) {
    const std::string child_where = where + "/" + name;
    if (h5::object_type(path, group, name, child_where) != H5I_GROUP) continue;
    h5::Group child = h5::open_group(path, group, name, child_where);
    collect_channels(path, child.get(), child_where, prefix.empty() ? name : prefix + "/" + name,
                     out);
  }
}

/// The datasets below a table's group: 1-D ones are columns (named by their path below it),
/// 0-d ones scalars; the index itself is skipped.
void collect_table(const std::string& path, hid_t group, const std::string& where,
                   const std::string& prefix, core::Table& table) {
  for (const std::string& name : h5::link_names(path, group, where)) {
    const std::string child_where = where + "/" + name;
    const std::string column = prefix.empty() ? name : prefix + "/" + name;
    const H5I_type_t type = h5::object_type(path, group, name, child_where);
    if (type == H5I_GROUP) {
      h5::Group child = h5::open_group(path, group, name, child_where);
      collect_table(path, child.get(), child_where, column, table);
      continue;
    }
    if (type != H5I_DATASET || column == table.index.name) continue;
    // the index linked into a group below the table's (offset/lines/<line>/offset)
    if (h5::is_dimension_scale(path, group, name, child_where)) continue;
    std::vector<hsize_t> dims;
    core::TableColumn c;
    c.name = column;
    c.values = h5::read_doubles(path, group, name, child_where, &dims);
    h5::Dataset d{h5::check_id(H5Dopen2(group, name.c_str(), H5P_DEFAULT), path,
                               "cannot open " + child_where)};
    c.units = h5::read_string_attribute(path, d.get(), child_where, "units");
    (dims.empty() ? table.scalars : table.columns).push_back(std::move(c));
  }
}

/// Every group of the case marked as a table (attribute table_index).
void collect_tables(const std::string& path, hid_t group, const std::string& where,
                    std::vector<core::Table>& out) {
  for (const std::string& name : h5::link_names(path, group, where)) {
    const std::string child_where = where + "/" + name;
    if (h5::object_type(path, group, name, child_where) != H5I_GROUP) continue;
    h5::Group child = h5::open_group(path, group, name, child_where);
    if (!h5::check_tri(H5Aexists(child.get(), "table_index"), path,
                       "cannot read the attributes of " + child_where)) {
      continue;
    }
    core::Table table;
    table.path = name;
    table.index.name = h5::read_string_attribute(path, child.get(), child_where, "table_index");
    const std::string index_where = child_where + "/" + table.index.name;
    table.index.values = h5::read_doubles(path, child.get(), table.index.name, index_where);
    h5::Dataset index{h5::check_id(H5Dopen2(child.get(), table.index.name.c_str(), H5P_DEFAULT),
                                   path, "cannot open " + index_where)};
    table.index.units = h5::read_string_attribute(path, index.get(), index_where, "units");
    collect_table(path, child.get(), child_where, "", table);
    out.push_back(std::move(table));
  }
}

CaseSummary read_case(const std::string& path, hid_t cases, const std::string& id) {
  const std::string where = "/cases/" + id;
  h5::Group group = h5::open_group(path, cases, id, where);
  CaseSummary summary;
  summary.id = id;
  summary.status = h5::read_string_attribute(path, group.get(), where, "status");
  summary.error = h5::read_string_attribute(path, group.get(), where, "error");
  summary.wall_time_s = h5::read_double_attribute(path, group.get(), where, "wall_time_s");
  summary.parameters_json = h5::read_string_attribute(path, group.get(), where, "parameters");
  const std::string statistics_where = where + "/statistics";
  if (h5::object_type(path, group.get(), "statistics", statistics_where) == H5I_GROUP) {
    h5::Group statistics = h5::open_group(path, group.get(), "statistics", statistics_where);
    collect_channels(path, statistics.get(), statistics_where, "", summary.channels);
  }
  collect_tables(path, group.get(), where, summary.tables);
  return summary;
}

}  // namespace

std::vector<CaseSummary> read_summaries(const std::string& path) {
  h5::silence_error_printing();
  h5::File file = open_results_file(path);
  if (h5::object_type(path, file.get(), "cases", "/cases") != H5I_GROUP) {
    throw core::FileError(path, "missing group /cases");
  }
  h5::Group cases = h5::open_group(path, file.get(), "cases", "/cases");
  std::vector<CaseSummary> summaries;
  for (const std::string& id : h5::link_names(path, cases.get(), "/cases")) {
    summaries.push_back(read_case(path, cases.get(), id));
  }
  return summaries;
}

CaseInput read_case_input(const std::string& path, const std::string& id) {
  h5::silence_error_printing();
  h5::File file = open_results_file(path);
  const std::string where = "/cases/" + id;
  h5::Group group = h5::open_group(path, file.get(), where, where);
  CaseInput input;
  input.yaml = h5::read_string(path, group.get(), "input", where + "/input");
  if (h5::object_type(path, group.get(), "time", where + "/time") == H5I_DATASET) {
    input.time_s = h5::read_doubles(path, group.get(), "time", where + "/time");
  }
  return input;
}

}  // namespace floatsweep::io
