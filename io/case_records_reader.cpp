#include <hdf5.h>

#include "engine/core/errors.hpp"
#include "io/case_records.hpp"
#include "io/h5_util.hpp"
#include "io/results_format.hpp"

namespace floatsweep::io {

namespace {

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

bool starts_with(const std::string& s, const std::string& head) {
  return s.rfind(head, 0) == 0;
}

std::vector<std::string> split_columns(const std::string& joined) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = joined.find(", ", start);
    out.push_back(joined.substr(start, comma == std::string::npos ? comma : comma - start));
    if (comma == std::string::npos) break;
    start = comma + 2;
  }
  return out;
}

/// Every dataset below `group` (at `where`, named `prefix` relative to the case) whose
/// first dimension is the time's, split into columns.
void collect(const std::string& path, hid_t group, const std::string& where,
             const std::string& prefix, std::size_t nt, ChannelSelection selection,
             std::vector<RecordedChannel>& out) {
  for (const std::string& name : h5::link_names(path, group, where)) {
    const std::string child_where = where + "/" + name;
    const std::string rel = prefix + "/" + name;
    const H5I_type_t type = h5::object_type(path, group, name, child_where);
    if (type == H5I_GROUP) {
      h5::Group child = h5::open_group(path, group, name, child_where);
      collect(path, child.get(), child_where, rel, nt, selection, out);
      continue;
    }
    if (type != H5I_DATASET || ends_with(rel, "/shape")) continue;
    if (h5::is_string_dataset(path, group, name, child_where)) continue;
    // coordinates (time linked into each group, dof, node) are not recorded series
    if (h5::is_dimension_scale(path, group, name, child_where)) continue;
    h5::Dataset d = h5::open_dataset(path, group, name, child_where);
    h5::Space space{h5::check_id(H5Dget_space(d.get()), path, "cannot inspect " + child_where)};
    const int rank = H5Sget_simple_extent_ndims(space.get());
    if (rank < 1 || rank > 2) continue;
    hsize_t dims[2] = {0, 1};
    H5Sget_simple_extent_dims(space.get(), dims, nullptr);
    if (dims[0] != nt) continue;
    const std::size_t nc = rank == 2 ? dims[1] : 1;
    std::vector<std::string> names;
    if (nc == 1) {
      names = {rel};
    } else {
      const auto cols =
          split_columns(h5::read_string_attribute(path, d.get(), child_where, "columns"));
      if (cols.size() != nc) throw core::FileError(path, child_where + ": columns do not fit");
      const std::string dir = rel.substr(0, rel.rfind('/') + 1);
      for (const auto& c : cols) names.push_back(dir + c);
    }
    const bool wanted_any = [&] {
      for (const auto& n : names) {
        if (selection == ChannelSelection::tensions ? is_tension_channel(n)
                                                    : n.find("/utilisation_") == std::string::npos)
          return true;
      }
      return false;
    }();
    if (!wanted_any) continue;
    const std::string units_all = h5::read_string_attribute(path, d.get(), child_where, "units");
    std::vector<std::string> units =
        nc == 1 ? std::vector<std::string>{units_all} : split_columns(units_all);
    if (units.size() != nc) units.assign(nc, units_all);
    const std::vector<double> values = h5::read_doubles(path, group, name, child_where);
    for (std::size_t c = 0; c < nc; ++c) {
      const bool wanted = selection == ChannelSelection::tensions
                              ? is_tension_channel(names[c])
                              : names[c].find("/utilisation_") == std::string::npos;
      if (!wanted) continue;
      RecordedChannel ch;
      ch.name = names[c];
      ch.units = units[c];
      ch.values.resize(nt);
      for (std::size_t i = 0; i < nt; ++i) ch.values[i] = values[i * nc + c];
      out.push_back(std::move(ch));
    }
  }
}

}  // namespace

bool is_tension_channel(const std::string& name) {
  if (starts_with(name, "connections/")) return ends_with(name, "/tension");
  if (!starts_with(name, "lines/")) return false;
  return ends_with(name, "/tension_a") || ends_with(name, "/tension_b") ||
         name.find("/tension_node_") != std::string::npos;
}

std::vector<std::string> case_ids(const std::string& path) {
  h5::silence_error_printing();
  h5::File file = open_results_file(path);
  if (h5::object_type(path, file.get(), "cases", "/cases") != H5I_GROUP)
    throw core::FileError(path, "missing group /cases");
  h5::Group cases = h5::open_group(path, file.get(), "cases", "/cases");
  return h5::link_names(path, cases.get(), "/cases");
}

CaseRecords read_case_records(const std::string& path, const std::string& id,
                              ChannelSelection selection) {
  h5::silence_error_printing();
  h5::File file = open_results_file(path);
  const std::string where = "/cases/" + id;
  if (h5::object_type(path, file.get(), where, where) != H5I_GROUP)
    throw core::FileError(path, "no case " + id + " (missing " + where + ")");
  h5::Group group = h5::open_group(path, file.get(), where, where);
  CaseRecords r;
  r.id = id;
  r.status = h5::read_string_attribute(path, group.get(), where, "status");
  r.parameters_json = h5::read_string_attribute(path, group.get(), where, "parameters");
  r.input = h5::read_string(path, group.get(), "input", where + "/input");
  if (h5::object_type(path, group.get(), "time", where + "/time") != H5I_DATASET) return r;
  r.time_s = h5::read_doubles(path, group.get(), "time", where + "/time");
  for (const char* top : {"bodies", "lines", "connections", "environment"}) {
    const std::string top_where = where + "/" + top;
    if (h5::object_type(path, group.get(), top, top_where) != H5I_GROUP) continue;
    h5::Group g = h5::open_group(path, group.get(), top, top_where);
    collect(path, g.get(), top_where, top, r.time_s.size(), selection, r.channels);
  }
  return r;
}

}  // namespace floatsweep::io
