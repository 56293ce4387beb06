#include "scheduler/execute/index_file.hpp"

#include <hdf5_hl.h>

#include <algorithm>
#include <ctime>
#include <set>

#include "scheduler/execute/h5_util.hpp"

namespace floatsweep::scheduler {
namespace h5 = io::h5;

namespace {

std::string iso8601_utc_now() {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char buffer[32];
  std::strftime(buffer, sizeof buffer, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return buffer;
}

/// One unit if the channels agree, else one per channel, as the results writer does.
std::string joined_units(const std::vector<std::string>& units) {
  if (units.empty()) return "";
  if (std::all_of(units.begin(), units.end(), [&](const auto& u) { return u == units.front(); }))
    return units.front();
  std::string out;
  for (std::size_t i = 0; i < units.size(); ++i) out += (i ? ", " : "") + units[i];
  return out;
}

void attach(const std::string& path, hid_t dataset, hid_t scale, unsigned dim) {
  h5::check(H5DSattach_scale(dataset, scale, dim), path, "cannot attach a dimension scale");
}

void write_statistics(const std::string& path, hid_t campaign, const IndexTable& t,
                      hid_t id_scale) {
  h5::Group g = h5util::create_group(path, campaign, "statistics");
  h5::Dataset channels = h5util::write_strings(path, g.get(), "channels", t.channels);
  h5util::write_strings(path, g.get(), "units", t.channel_units);
  h5::check(H5DSset_scale(channels.get(), "channel"), path, "cannot make channels a scale");
  const std::vector<hsize_t> dims{t.ids.size(), t.channels.size()};
  const std::string units = joined_units(t.channel_units);
  for (std::size_t k = 0; k < kTableStatistics.size(); ++k) {
    h5::Dataset ds =
        h5util::write_doubles(path, g.get(), kTableStatistics[k], t.statistics[k], dims, units);
    attach(path, ds.get(), id_scale, 0);
    attach(path, ds.get(), channels.get(), 1);
  }
}

void write_campaign(const std::string& path, hid_t file, const IndexTable& t) {
  h5::Group g = h5util::create_group(path, file, "campaign");
  h5util::write_string_attribute(path, g.get(), "name", t.campaign_name);
  h5util::write_string_attribute(path, g.get(), "campaign_file", t.campaign_file);
  h5util::write_int64_attribute(path, g.get(), "cases_total",
                                static_cast<long long>(t.cases_total));
  h5util::write_int64_attribute(path, g.get(), "cases_finished",
                                static_cast<long long>(t.ids.size()));

  h5::Dataset id = h5util::write_strings(path, g.get(), "id", t.ids);
  // The case id as a dimension scale: xarray and netCDF readers see one `id` dimension.
  h5::check(H5DSset_scale(id.get(), "id"), path, "cannot make /campaign/id a scale");
  const std::vector<hsize_t> rows{t.ids.size()};
  attach(path, h5util::write_strings(path, g.get(), "status", t.statuses).get(), id.get(), 0);
  attach(path, h5util::write_strings(path, g.get(), "error", t.errors).get(), id.get(), 0);
  attach(path, h5util::write_doubles(path, g.get(), "wall_time_s", t.wall_time_s, rows, "s").get(),
         id.get(), 0);

  std::vector<std::string> names;
  for (const auto& p : t.parameters) {
    const std::string name = parameter_dataset_name(p.name);
    names.push_back(name);
    h5::Dataset ds = p.numeric ? h5util::write_doubles(path, g.get(), name, p.numbers, rows, "")
                               : h5util::write_strings(path, g.get(), name, p.texts);
    h5util::write_string_attribute(path, ds.get(), "path", p.path);
    attach(path, ds.get(), id.get(), 0);
  }
  // Which datasets of /campaign are parameters, in the campaign file's order.
  h5util::write_strings(path, g.get(), "parameters", names);
  write_statistics(path, g.get(), t, id.get());
}

void write_links(const std::string& path, hid_t file, const IndexTable& t) {
  h5::Group cases = h5util::create_group(path, file, "cases");
  for (const auto& id : t.ids) {
    const std::string target_file = t.folder_name + "/" + id + ".h5";
    const std::string target_object = "/cases/" + id;
    // Relative: HDF5 resolves it against the folder of OUT.h5, wherever it is opened from.
    h5::check(H5Lcreate_external(target_file.c_str(), target_object.c_str(), cases.get(),
                                 id.c_str(), H5P_DEFAULT, H5P_DEFAULT),
              path, "cannot link /cases/" + id);
  }
}

}  // namespace

std::string parameter_dataset_name(const std::string& name) {
  static const std::set<std::string> reserved = {"id",          "status",     "error",
                                                 "wall_time_s", "statistics", "parameters"};
  return reserved.count(name) ? "parameter." + name : name;
}

void write_index_file(const std::string& path, const IndexTable& t) {
  h5util::write_file_atomically(path, [&](hid_t file) {
    h5util::write_string_attribute(path, file, "format", "floatsweep-results");
    {
      h5::Space space{h5::check_id(H5Screate(H5S_SCALAR), path, "H5Screate")};
      h5::Attribute attr{h5::check_id(
          H5Acreate2(file, "version", H5T_STD_I32LE, space.get(), H5P_DEFAULT, H5P_DEFAULT), path,
          "cannot write attribute version")};
      const int version = 1;
      h5::check(H5Awrite(attr.get(), H5T_NATIVE_INT, &version), path,
                "cannot write attribute version");
    }
    h5util::write_string_attribute(path, file, "program_version", t.program_version);
    h5util::write_string_attribute(path, file, "created", iso8601_utc_now());
    write_links(path, file, t);
    write_campaign(path, file, t);
  });
}

}  // namespace floatsweep::scheduler
