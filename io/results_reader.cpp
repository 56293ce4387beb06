#include "io/results_reader.hpp"

#include <hdf5.h>

#include <cstdint>
#include <filesystem>
#include <vector>

#include "engine/core/errors.hpp"
#include "io/h5_handle.hpp"

namespace floatsweep::io {

namespace {

constexpr int kNewestFormatVersion = 1;

/// Names of the links in `group`, in creation order when the group tracks it (all groups
/// FloatSweep writes do), else in name order. Collected first so that no exception ever
/// crosses HDF5's C iteration callback.
std::vector<std::string> link_names(const std::string& path, hid_t group,
                                    const std::string& where) {
  h5::PropertyList gcpl{h5::check_id(H5Gget_create_plist(group), path, "cannot inspect " + where)};
  unsigned flags = 0;
  h5::check(H5Pget_link_creation_order(gcpl.get(), &flags), path, "cannot inspect " + where);
  const H5_index_t index = (flags & H5P_CRT_ORDER_TRACKED) ? H5_INDEX_CRT_ORDER : H5_INDEX_NAME;

  std::vector<std::string> names;
  auto collect = [](hid_t, const char* name, const H5L_info_t*, void* data) -> herr_t {
    static_cast<std::vector<std::string>*>(data)->emplace_back(name);
    return 0;
  };
  h5::check(H5Literate(group, index, H5_ITER_INC, nullptr, collect, &names), path,
            "cannot list " + where);
  return names;
}

/// The type of object `name` in `group` (H5I_GROUP, H5I_DATASET ...), H5I_BADID if absent.
H5I_type_t object_type(const std::string& path, hid_t group, const std::string& name,
                       const std::string& where) {
  if (!h5::check_tri(H5Lexists(group, name.c_str(), H5P_DEFAULT), path,
                     "cannot look up " + where)) {
    return H5I_BADID;
  }
  // A dangling soft link exists as a link but cannot be opened: treat it as absent.
  if (!h5::check_tri(H5Oexists_by_name(group, name.c_str(), H5P_DEFAULT), path,
                     "cannot look up " + where)) {
    return H5I_BADID;
  }
  h5::Handle<H5Oclose> object{
      h5::check_id(H5Oopen(group, name.c_str(), H5P_DEFAULT), path, "cannot open " + where)};
  return H5Iget_type(object.get());
}

h5::Attribute open_attribute(const std::string& path, hid_t object, const std::string& where,
                             const char* name) {
  const bool exists =
      h5::check_tri(H5Aexists(object, name), path,
                    "cannot look up attribute '" + std::string(name) + "' of " + where);
  if (!exists) throw core::FileError(path, where + " has no attribute '" + name + "'");
  return h5::Attribute{
      h5::check_id(H5Aopen(object, name, H5P_DEFAULT), path,
                   "cannot open attribute '" + std::string(name) + "' of " + where)};
}

/// A scalar string attribute, variable-length (as FloatSweep writes) or fixed-length.
std::string read_string_attribute(const std::string& path, hid_t object, const std::string& where,
                                  const char* name) {
  const std::string what = "cannot read attribute '" + std::string(name) + "' of " + where;
  h5::Attribute attr = open_attribute(path, object, where, name);
  h5::Type type{h5::check_id(H5Aget_type(attr.get()), path, what)};
  h5::Space space{h5::check_id(H5Aget_space(attr.get()), path, what)};
  if (H5Tget_class(type.get()) != H5T_STRING || H5Sget_simple_extent_npoints(space.get()) != 1) {
    throw core::FileError(
        path, "attribute '" + std::string(name) + "' of " + where + " is not a single string");
  }
  if (h5::check_tri(H5Tis_variable_str(type.get()), path, what)) {
    char* text = nullptr;
    h5::check(H5Aread(attr.get(), type.get(), &text), path, what);
    std::string value = text != nullptr ? text : "";
    H5free_memory(text);
    return value;
  }
  const std::size_t size = H5Tget_size(type.get());
  if (size == 0) h5::fail(path, what);
  std::string value(size, '\0');
  h5::check(H5Aread(attr.get(), type.get(), value.data()), path, what);
  value.resize(value.find('\0') == std::string::npos ? size : value.find('\0'));
  if (H5Tget_strpad(type.get()) == H5T_STR_SPACEPAD) {
    value.erase(value.find_last_not_of(' ') + 1);
  }
  return value;
}

/// A scalar numeric attribute read as `memory_type` (HDF5 converts integer and float kinds).
template <typename T>
T read_number_attribute(const std::string& path, hid_t object, const std::string& where,
                        const char* name, hid_t memory_type) {
  const std::string what = "cannot read attribute '" + std::string(name) + "' of " + where;
  h5::Attribute attr = open_attribute(path, object, where, name);
  h5::Space space{h5::check_id(H5Aget_space(attr.get()), path, what)};
  if (H5Sget_simple_extent_npoints(space.get()) != 1) {
    throw core::FileError(
        path, "attribute '" + std::string(name) + "' of " + where + " is not a single number");
  }
  T value{};
  h5::check(H5Aread(attr.get(), memory_type, &value), path, what);
  return value;
}

/// The single value of scalar dataset `name` in `group`, converted to `memory_type`.
template <typename T>
T read_scalar_dataset(const std::string& path, hid_t group, const std::string& where,
                      const char* name, hid_t memory_type) {
  const std::string full = where + "/" + name;
  if (object_type(path, group, name, full) != H5I_DATASET) {
    throw core::FileError(path, "missing dataset " + full);
  }
  const std::string what = "cannot read " + full;
  h5::Dataset dataset{h5::check_id(H5Dopen2(group, name, H5P_DEFAULT), path, what)};
  h5::Space space{h5::check_id(H5Dget_space(dataset.get()), path, what)};
  if (H5Sget_simple_extent_npoints(space.get()) != 1) {
    throw core::FileError(path, full + " is not a single value");
  }
  T value{};
  h5::check(H5Dread(dataset.get(), memory_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, &value), path, what);
  return value;
}

ChannelStats read_channel(const std::string& path, hid_t group, const std::string& where,
                          const std::string& name) {
  ChannelStats channel;
  channel.name = name;
  channel.units = read_string_attribute(path, group, where, "units");
  core::Statistics& s = channel.statistics;
  const auto number = [&](const char* dataset) {
    return read_scalar_dataset<double>(path, group, where, dataset, H5T_NATIVE_DOUBLE);
  };
  s.mean = number("mean");
  s.std = number("std");
  s.min = number("min");
  s.max = number("max");
  s.skewness = number("skewness");
  s.kurtosis = number("kurtosis");
  s.zero_upcrossing_period_s = number("zero_upcrossing_period");
  const auto samples =
      read_scalar_dataset<std::int64_t>(path, group, where, "samples", H5T_NATIVE_INT64);
  s.samples = samples > 0 ? static_cast<std::size_t>(samples) : 0;
  return channel;
}

/// Depth-first walk of a statistics tree: a group holding a `mean` dataset is a channel
/// named by its path relative to statistics/ (`prefix`).
void collect_channels(const std::string& path, hid_t group, const std::string& where,
                      const std::string& prefix, std::vector<ChannelStats>& out) {
  if (!prefix.empty() && object_type(path, group, "mean", where + "/mean") == H5I_DATASET) {
    out.push_back(read_channel(path, group, where, prefix));
  }
  for (const std::string& name : link_names(path, group, where)) {
    const std::string child_where = where + "/" + name;
    if (object_type(path, group, name, child_where) != H5I_GROUP) continue;
    h5::Group child{h5::check_id(H5Gopen2(group, name.c_str(), H5P_DEFAULT), path,
                                 "cannot open " + child_where)};
    collect_channels(path, child.get(), child_where, prefix.empty() ? name : prefix + "/" + name,
                     out);
  }
}

CaseSummary read_case(const std::string& path, hid_t cases, const std::string& id) {
  const std::string where = "/cases/" + id;
  h5::Group group{
      h5::check_id(H5Gopen2(cases, id.c_str(), H5P_DEFAULT), path, "cannot open " + where)};
  CaseSummary summary;
  summary.id = id;
  summary.status = read_string_attribute(path, group.get(), where, "status");
  summary.error = read_string_attribute(path, group.get(), where, "error");
  summary.wall_time_s =
      read_number_attribute<double>(path, group.get(), where, "wall_time_s", H5T_NATIVE_DOUBLE);
  summary.parameters_json = read_string_attribute(path, group.get(), where, "parameters");
  const std::string statistics_where = where + "/statistics";
  if (object_type(path, group.get(), "statistics", statistics_where) == H5I_GROUP) {
    h5::Group statistics{h5::check_id(H5Gopen2(group.get(), "statistics", H5P_DEFAULT), path,
                                      "cannot open " + statistics_where)};
    collect_channels(path, statistics.get(), statistics_where, "", summary.channels);
  }
  return summary;
}

h5::File open_results_file(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw core::FileError(path, "no such file");
  if (!h5::check_tri(H5Fis_hdf5(path.c_str()), path, "cannot open")) {
    throw core::FileError(path, "not an HDF5 file, so not a FloatSweep results file");
  }
  h5::File file{
      h5::check_id(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), path, "cannot open")};
  if (!h5::check_tri(H5Aexists(file.get(), "format"), path, "cannot read the root attributes")) {
    throw core::FileError(path, "not a FloatSweep results file (no 'format' attribute)");
  }
  const std::string format = read_string_attribute(path, file.get(), "/", "format");
  if (format != "floatsweep-results") {
    throw core::FileError(path, "not a FloatSweep results file (format is '" + format + "')");
  }
  const int version = read_number_attribute<int>(path, file.get(), "/", "version", H5T_NATIVE_INT);
  if (version < 1 || version > kNewestFormatVersion) {
    throw core::FileError(path, "results format version " + std::to_string(version) +
                                    " is not supported (this program reads versions 1 to " +
                                    std::to_string(kNewestFormatVersion) + ")");
  }
  return file;
}

}  // namespace

std::vector<CaseSummary> read_summaries(const std::string& path) {
  h5::silence_error_printing();
  h5::File file = open_results_file(path);
  if (object_type(path, file.get(), "cases", "/cases") != H5I_GROUP) {
    throw core::FileError(path, "missing group /cases");
  }
  h5::Group cases{
      h5::check_id(H5Gopen2(file.get(), "cases", H5P_DEFAULT), path, "cannot open /cases")};
  std::vector<CaseSummary> summaries;
  for (const std::string& id : link_names(path, cases.get(), "/cases")) {
    summaries.push_back(read_case(path, cases.get(), id));
  }
  return summaries;
}

}  // namespace floatsweep::io
