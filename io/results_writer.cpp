#include "io/results_writer.hpp"

#include <fcntl.h>
#include <hdf5.h>
#include <hdf5_hl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <set>
#include <string_view>

#include "engine/core/errors.hpp"
#include "io/h5_handle.hpp"
#include "io/json_writer.hpp"

namespace floatsweep::io {

namespace {

constexpr int kFormatVersion = 1;
/// Datasets with more values than this are chunked and compressed; smaller ones are not
/// worth the chunk index overhead.
constexpr hsize_t kCompressAbove = 1000;
/// Target chunk size in values (64 KiB of doubles): large enough for gzip, small enough
/// that reading a window of a long series stays cheap.
constexpr hsize_t kChunkValues = 8192;
constexpr unsigned kGzipLevel = 4;

/// The file being written: its user-facing path (for messages) and the open file.
struct Target {
  const std::string& path;
  hid_t file;
};

[[noreturn]] void reject(const Target& t, const std::string& what) {
  throw core::FileError(t.path, what);
}

std::string iso8601_utc_now() {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char buffer[32];
  std::strftime(buffer, sizeof buffer, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return buffer;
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

h5::PropertyList group_creation_plist(const Target& t) {
  h5::PropertyList gcpl{h5::check_id(H5Pcreate(H5P_GROUP_CREATE), t.path, "H5Pcreate")};
  // Readers list channels and cases in the order written, not alphabetically.
  h5::check(H5Pset_link_creation_order(gcpl.get(), H5P_CRT_ORDER_TRACKED | H5P_CRT_ORDER_INDEXED),
            t.path, "H5Pset_link_creation_order");
  return gcpl;
}

h5::Type utf8_string_type(const Target& t) {
  h5::Type type{h5::check_id(H5Tcopy(H5T_C_S1), t.path, "H5Tcopy")};
  h5::check(H5Tset_size(type.get(), H5T_VARIABLE), t.path, "H5Tset_size");
  h5::check(H5Tset_cset(type.get(), H5T_CSET_UTF8), t.path, "H5Tset_cset");
  return type;
}

h5::Space scalar_space(const Target& t) {
  return h5::Space{h5::check_id(H5Screate(H5S_SCALAR), t.path, "H5Screate")};
}

/// A dataspace of shape `dims`; scalar when dims is empty.
h5::Space simple_space(const Target& t, const std::vector<hsize_t>& dims) {
  if (dims.empty()) return scalar_space(t);
  return h5::Space{
      h5::check_id(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr), t.path,
                   "H5Screate_simple")};
}

/// Writes a scalar attribute `name` on `object` (at `where`, for messages).
void write_attribute(const Target& t, hid_t object, const std::string& where, const char* name,
                     hid_t file_type, hid_t memory_type, const void* value) {
  const std::string what = "cannot write attribute '" + std::string(name) + "' of " + where;
  h5::Space space = scalar_space(t);
  h5::Attribute attr{h5::check_id(
      H5Acreate2(object, name, file_type, space.get(), H5P_DEFAULT, H5P_DEFAULT), t.path, what)};
  h5::check(H5Awrite(attr.get(), memory_type, value), t.path, what);
}

void write_string_attribute(const Target& t, hid_t object, const std::string& where,
                            const char* name, const std::string& value) {
  h5::Type type = utf8_string_type(t);
  const char* text = value.c_str();
  write_attribute(t, object, where, name, type.get(), type.get(), &text);
}

void write_double_attribute(const Target& t, hid_t object, const std::string& where,
                            const char* name, double value) {
  write_attribute(t, object, where, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &value);
}

void write_int_attribute(const Target& t, hid_t object, const std::string& where, const char* name,
                         int value) {
  write_attribute(t, object, where, name, H5T_STD_I32LE, H5T_NATIVE_INT, &value);
}

h5::Group create_group(const Target& t, hid_t parent, const std::string& name,
                       const std::string& where) {
  h5::PropertyList gcpl = group_creation_plist(t);
  return h5::Group{
      h5::check_id(H5Gcreate2(parent, name.c_str(), H5P_DEFAULT, gcpl.get(), H5P_DEFAULT), t.path,
                   "cannot create group " + where)};
}

h5::Group open_or_create_group(const Target& t, hid_t parent, const std::string& name,
                               const std::string& where) {
  const bool exists = h5::check_tri(H5Lexists(parent, name.c_str(), H5P_DEFAULT), t.path,
                                    "cannot look up " + where);
  if (!exists) return create_group(t, parent, name, where);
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

/// Creates and fills a double dataset of shape `dims` (row-major `data`) with one H5Dwrite,
/// chunked and gzip-compressed when large, and gives it a `units` attribute.
h5::Dataset write_doubles(const Target& t, hid_t parent, const std::string& name,
                          const std::string& where, const double* data,
                          const std::vector<hsize_t>& dims, const std::string& units) {
  const std::string what = "cannot write dataset " + where;
  h5::Space space = simple_space(t, dims);
  h5::PropertyList dcpl{h5::check_id(H5Pcreate(H5P_DATASET_CREATE), t.path, what)};
  hsize_t total = 1;
  for (hsize_t d : dims) total *= d;
  if (total > kCompressAbove) {
    std::vector<hsize_t> chunk = dims;
    const hsize_t row_values = std::max<hsize_t>(1, total / dims[0]);
    chunk[0] = std::clamp<hsize_t>(kChunkValues / row_values, 1, dims[0]);
    h5::check(H5Pset_chunk(dcpl.get(), static_cast<int>(chunk.size()), chunk.data()), t.path, what);
    // Byte shuffling before deflate makes doubles compress markedly better, at little cost.
    h5::check(H5Pset_shuffle(dcpl.get()), t.path, what);
    h5::check(H5Pset_deflate(dcpl.get(), kGzipLevel), t.path, what);
  }
  h5::Dataset dataset{h5::check_id(H5Dcreate2(parent, name.c_str(), H5T_IEEE_F64LE, space.get(),
                                              H5P_DEFAULT, dcpl.get(), H5P_DEFAULT),
                                   t.path, what)};
  if (total > 0) {
    h5::check(H5Dwrite(dataset.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, data),
              t.path, what);
  }
  write_string_attribute(t, dataset.get(), where, "units", units);
  return dataset;
}

void write_scalar_double(const Target& t, hid_t parent, const std::string& name,
                         const std::string& where, double value, const std::string& units) {
  write_doubles(t, parent, name, where + "/" + name, &value, {}, units);
}

void write_scalar_int64(const Target& t, hid_t parent, const std::string& name,
                        const std::string& where, std::int64_t value, const std::string& units) {
  const std::string path_in_file = where + "/" + name;
  const std::string what = "cannot write dataset " + path_in_file;
  h5::Space space = scalar_space(t);
  h5::Dataset dataset{h5::check_id(H5Dcreate2(parent, name.c_str(), H5T_STD_I64LE, space.get(),
                                              H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                                   t.path, what)};
  h5::check(H5Dwrite(dataset.get(), H5T_NATIVE_INT64, H5S_ALL, H5S_ALL, H5P_DEFAULT, &value),
            t.path, what);
  write_string_attribute(t, dataset.get(), path_in_file, "units", units);
}

/// A variable-length UTF-8 string dataset: scalar if `scalar`, else 1-D with one row per value.
void write_strings(const Target& t, hid_t parent, const std::string& name, const std::string& where,
                   const std::vector<std::string>& values, bool scalar) {
  const std::string what = "cannot write dataset " + where;
  h5::Type type = utf8_string_type(t);
  h5::Space space = scalar ? scalar_space(t) : simple_space(t, {values.size()});
  h5::Dataset dataset{h5::check_id(H5Dcreate2(parent, name.c_str(), type.get(), space.get(),
                                              H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                                   t.path, what)};
  std::vector<const char*> pointers;
  pointers.reserve(values.size());
  for (const std::string& value : values) pointers.push_back(value.c_str());
  if (!pointers.empty()) {
    // HDF5's default 1 MiB type-conversion buffer is zeroed on every write: for these few
    // strings it cost a third of a campaign master's time per case. Size it to the data.
    h5::PropertyList xfer{h5::check_id(H5Pcreate(H5P_DATASET_XFER), t.path, what)};
    h5::check(H5Pset_buffer(xfer.get(), std::max<std::size_t>(4096, 64 * values.size()), nullptr,
                            nullptr),
              t.path, what);
    h5::check(H5Dwrite(dataset.get(), type.get(), H5S_ALL, H5S_ALL, xfer.get(), pointers.data()),
              t.path, what);
  }
  write_string_attribute(t, dataset.get(), where, "units", "");
}

std::string parameters_json(const std::map<std::string, std::string>& parameters) {
  JsonWriter json;
  json.begin_object();
  for (const auto& [name, value] : parameters) json.key(name).string(value);
  json.end_object();
  return json.str();
}

/// The `units` attribute of a multi-column dataset: one unit if all agree, else one per column.
std::string dataset_units(const std::vector<std::string>& column_units) {
  const bool uniform = std::all_of(column_units.begin(), column_units.end(),
                                   [&](const std::string& u) { return u == column_units.front(); });
  return uniform && !column_units.empty() ? column_units.front() : join(column_units, ", ");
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
  h5::Dataset dataset = write_doubles(t, parent.get(), parts.back(), where, data.values.data(),
                                      dims, dataset_units(data.column_units));
  write_string_attribute(t, dataset.get(), where, "columns", join(data.column_names, ", "));
  h5::check(H5DSattach_scale(dataset.get(), time, 0), t.path,
            "cannot attach the time scale to " + where);
}

void write_statistics(const Target& t, hid_t statistics, const std::string& statistics_where,
                      const core::ChannelSummary& channel) {
  const std::vector<std::string> parts = split_path(t, channel.name, "channel name");
  std::string where = statistics_where;
  h5::Group group = ensure_groups(t, statistics, parts, parts.size(), where);
  const core::Statistics& s = channel.statistics;
  const hid_t g = group.get();
  write_string_attribute(t, g, where, "units", channel.units);
  write_scalar_double(t, g, "mean", where, s.mean, channel.units);
  write_scalar_double(t, g, "std", where, s.std, channel.units);
  write_scalar_double(t, g, "min", where, s.min, channel.units);
  write_scalar_double(t, g, "max", where, s.max, channel.units);
  write_scalar_double(t, g, "skewness", where, s.skewness, "1");
  write_scalar_double(t, g, "kurtosis", where, s.kurtosis, "1");
  write_scalar_double(t, g, "zero_upcrossing_period", where, s.zero_upcrossing_period_s, "s");
  write_scalar_int64(t, g, "samples", where, static_cast<std::int64_t>(s.samples), "1");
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
  write_doubles(t, group.get(), "frequency", where + "/frequency", spectrum.omega_rad_s.data(),
                dims, "rad/s");
  write_doubles(t, group.get(), "density", where + "/density", spectrum.density.data(), dims,
                spectral_density_units(channel.units));
}

void write_case(const Target& t, hid_t cases, const core::CaseResults& result) {
  if (result.id.empty() || result.id.find('/') != std::string::npos || result.id == "." ||
      result.id == "..") {
    reject(t, "invalid case id '" + result.id + "' (must be non-empty, without '/')");
  }
  const std::string where = "/cases/" + result.id;
  h5::Group group = create_group(t, cases, result.id, where);
  const hid_t g = group.get();
  const bool done = result.status == core::CaseStatus::done;
  write_string_attribute(t, g, where, "status", done ? "done" : "failed");
  write_string_attribute(t, g, where, "error", done ? std::string() : result.error);
  write_double_attribute(t, g, where, "wall_time_s", result.wall_time_s);
  write_string_attribute(t, g, where, "parameters", parameters_json(result.parameters));
  write_strings(t, g, "input", where + "/input", {result.input_yaml}, /*scalar=*/true);

  const std::size_t nt = result.time_s.size();
  h5::Dataset time;
  if (nt > 0) {
    time = write_doubles(t, g, "time", where + "/time", result.time_s.data(), {nt}, "s");
    h5::check(H5DSset_scale(time.get(), "time"), t.path,
              "cannot make " + where + "/time a dimension scale");
  }
  for (const core::Dataset& data : result.datasets) {
    write_time_series(t, g, where, time.get(), nt, data);
  }

  if (!result.channels.empty()) {
    const std::string statistics_where = where + "/statistics";
    h5::Group statistics = create_group(t, g, "statistics", statistics_where);
    for (const core::ChannelSummary& channel : result.channels) {
      write_statistics(t, statistics.get(), statistics_where, channel);
    }
  }
  const bool any_spectrum =
      std::any_of(result.channels.begin(), result.channels.end(),
                  [](const core::ChannelSummary& c) { return !c.spectrum.omega_rad_s.empty(); });
  if (any_spectrum) {
    const std::string spectra_where = where + "/spectra";
    h5::Group spectra = create_group(t, g, "spectra", spectra_where);
    for (const core::ChannelSummary& channel : result.channels) {
      if (!channel.spectrum.omega_rad_s.empty() || !channel.spectrum.density.empty()) {
        write_spectrum(t, spectra.get(), spectra_where, channel);
      }
    }
  }
}

void write_campaign(const Target& t, const std::vector<core::CaseResults>& cases) {
  h5::Group campaign = create_group(t, t.file, "campaign", "/campaign");
  std::vector<std::string> ids, statuses;
  for (const core::CaseResults& result : cases) {
    ids.push_back(result.id);
    statuses.push_back(result.status == core::CaseStatus::done ? "done" : "failed");
  }
  write_strings(t, campaign.get(), "id", "/campaign/id", ids, /*scalar=*/false);
  write_strings(t, campaign.get(), "status", "/campaign/status", statuses, /*scalar=*/false);
}

/// Writes the whole file at temp_path and closes it; `path` names it in messages.
void write_temp_file(const std::string& path, const std::string& temp_path,
                     const std::vector<core::CaseResults>& cases, const ProgramInfo& info) {
  std::set<std::string> seen;
  for (const core::CaseResults& result : cases) {
    if (!seen.insert(result.id).second) {
      throw core::FileError(path, "duplicate case id '" + result.id + "'");
    }
  }
  h5::PropertyList fcpl{h5::check_id(H5Pcreate(H5P_FILE_CREATE), path, "H5Pcreate")};
  h5::check(H5Pset_link_creation_order(fcpl.get(), H5P_CRT_ORDER_TRACKED | H5P_CRT_ORDER_INDEXED),
            path, "H5Pset_link_creation_order");
  h5::PropertyList fapl{h5::check_id(H5Pcreate(H5P_FILE_ACCESS), path, "H5Pcreate")};
  // SEMI: closing fails rather than silently staying open if an object were still open,
  // so the rename below never publishes a file that is not completely written.
  h5::check(H5Pset_fclose_degree(fapl.get(), H5F_CLOSE_SEMI), path, "H5Pset_fclose_degree");
  h5::File file{h5::check_id(H5Fcreate(temp_path.c_str(), H5F_ACC_TRUNC, fcpl.get(), fapl.get()),
                             path, "cannot create " + temp_path)};
  const Target t{path, file.get()};

  write_string_attribute(t, t.file, "/", "format", "floatsweep-results");
  write_int_attribute(t, t.file, "/", "version", kFormatVersion);
  write_string_attribute(t, t.file, "/", "program_version", info.version);
  write_string_attribute(t, t.file, "/", "created", iso8601_utc_now());
  {
    h5::Group group = create_group(t, t.file, "cases", "/cases");
    for (const core::CaseResults& result : cases) write_case(t, group.get(), result);
  }
  write_campaign(t, cases);

  h5::check(H5Fflush(t.file, H5F_SCOPE_GLOBAL), path, "cannot flush " + temp_path);
  if (!file.close()) h5::fail(path, "cannot close " + temp_path);
}

/// Forces the file's data to disk, so that after the rename a crash cannot leave PATH naming
/// a file whose blocks were never written.
void sync_to_disk(const std::string& path, const std::string& temp_path) {
  const int fd = ::open(temp_path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0 || ::fsync(fd) != 0) {
    const std::string reason = std::strerror(errno);
    if (fd >= 0) ::close(fd);
    throw core::FileError(path, "cannot sync " + temp_path + ": " + reason);
  }
  ::close(fd);
}

/// Best effort: makes the rename itself durable. Failure only weakens the guarantee.
void sync_directory_of(const std::string& path) {
  std::filesystem::path dir = std::filesystem::path(path).parent_path();
  if (dir.empty()) dir = ".";
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}

}  // namespace

std::string spectral_density_units(const std::string& units) {
  if (units.empty() || units == "1") return "s/rad";
  // Compound units need parentheses: (m/s)^2, not m/s^2.
  const bool compound = units.find_first_of(" /*^.") != std::string::npos;
  return (compound ? "(" + units + ")" : units) + "^2 s/rad";
}

void write_results_file(const std::string& path, const std::vector<core::CaseResults>& cases,
                        const ProgramInfo& info) {
  h5::silence_error_printing();
  const std::string temp_path = path + ".tmp-" + std::to_string(::getpid());
  try {
    write_temp_file(path, temp_path, cases, info);
    sync_to_disk(path, temp_path);
    if (std::rename(temp_path.c_str(), path.c_str()) != 0) {
      throw core::FileError(path, "cannot rename " + temp_path + " to it: " + std::strerror(errno));
    }
  } catch (...) {
    std::remove(temp_path.c_str());
    throw;
  }
  sync_directory_of(path);
}

}  // namespace floatsweep::io
