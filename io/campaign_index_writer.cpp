#include <hdf5.h>
#include <hdf5_hl.h>

#include <set>

#include "io/campaign_index.hpp"
#include "io/h5_handle.hpp"
#include "io/h5_util.hpp"
#include "io/results_format.hpp"
#include "io/results_writer.hpp"

namespace floatsweep::io {

namespace {

void attach(const std::string& path, hid_t dataset, hid_t scale, unsigned dim) {
  h5::check(H5DSattach_scale(dataset, scale, dim), path, "cannot attach a dimension scale");
}

void long_name(const std::string& path, hid_t object, const std::string& where,
               const std::string& text) {
  h5::write_string_attribute(path, object, where, "long_name", text);
}

void write_statistics(const std::string& path, hid_t campaign, const IndexTable& t,
                      hid_t id_scale) {
  const std::string where = "/campaign/statistics";
  h5::Group g = h5::create_group(path, campaign, "statistics", where);
  h5::Dataset channels =
      h5::write_strings(path, g.get(), "channels", where + "/channels", t.channels);
  h5::Dataset units_of =
      h5::write_strings(path, g.get(), "units", where + "/units", t.channel_units);
  h5::check(H5DSset_scale(channels.get(), "channel"), path, "cannot make channels a scale");
  attach(path, units_of.get(), channels.get(), 0);
  // xarray takes a dimension's values from the group it opens: the case ids here too
  h5::link_scale(path, id_scale, g.get(), "id", where);
  long_name(path, channels.get(), where + "/channels", "channel");
  long_name(path, units_of.get(), where + "/units", "units of the channel");
  const std::vector<hsize_t> dims{t.ids.size(), t.channels.size()};
  const std::string units = joined_units(t.channel_units);
  for (std::size_t k = 0; k < kTableStatistics.size(); ++k) {
    const std::string name = kTableStatistics[k];
    h5::Dataset ds =
        h5::write_doubles(path, g.get(), name, where + "/" + name, t.statistics[k], dims, units);
    attach(path, ds.get(), id_scale, 0);
    attach(path, ds.get(), channels.get(), 1);
    long_name(path, ds.get(), where + "/" + name,
              name == "rayleigh_mpm" ? "Rayleigh most probable maximum" : name + " of the channel");
  }
}

void write_campaign(const std::string& path, hid_t file, const IndexTable& t) {
  const std::string where = "/campaign";
  h5::Group g = h5::create_group(path, file, "campaign", where);
  h5::write_string_attribute(path, g.get(), where, "name", t.campaign_name);
  h5::write_string_attribute(path, g.get(), where, "campaign_file", t.campaign_file);
  h5::write_int64_attribute(path, g.get(), where, "cases_total",
                            static_cast<std::int64_t>(t.cases_total));
  h5::write_int64_attribute(path, g.get(), where, "cases_finished",
                            static_cast<std::int64_t>(t.ids.size()));

  h5::Dataset id = h5::write_strings(path, g.get(), "id", where + "/id", t.ids);
  // The case id as a dimension scale: xarray and netCDF readers see one `id` dimension.
  h5::check(H5DSset_scale(id.get(), "id"), path, "cannot make /campaign/id a scale");
  const std::vector<hsize_t> rows{t.ids.size()};
  long_name(path, id.get(), where + "/id", "case id");
  h5::Dataset status = h5::write_strings(path, g.get(), "status", where + "/status", t.statuses);
  attach(path, status.get(), id.get(), 0);
  long_name(path, status.get(), where + "/status", "case status (done or failed)");
  h5::Dataset error = h5::write_strings(path, g.get(), "error", where + "/error", t.errors);
  attach(path, error.get(), id.get(), 0);
  long_name(path, error.get(), where + "/error", "why the case failed");
  h5::Dataset wall = h5::write_doubles(path, g.get(), "wall_time_s", where + "/wall_time_s",
                                       t.wall_time_s, rows, "s");
  attach(path, wall.get(), id.get(), 0);
  long_name(path, wall.get(), where + "/wall_time_s", "wall time of the case");
  if (!t.probability.empty()) {
    h5::Dataset p = h5::write_doubles(path, g.get(), "probability", where + "/probability",
                                      t.probability, rows, "");
    attach(path, p.get(), id.get(), 0);
    long_name(path, p.get(), where + "/probability", "probability of the case (not normalised)");
  }

  std::vector<std::string> names;
  for (const auto& p : t.parameters) {
    const std::string name = parameter_dataset_name(p.name);
    const std::string ds_where = where + "/" + name;
    names.push_back(name);
    h5::Dataset ds = p.numeric
                         ? h5::write_doubles(path, g.get(), name, ds_where, p.numbers, rows, "")
                         : h5::write_strings(path, g.get(), name, ds_where, p.texts);
    h5::write_string_attribute(path, ds.get(), ds_where, "path", p.path);
    long_name(path, ds.get(), ds_where, "campaign parameter " + p.path);
    attach(path, ds.get(), id.get(), 0);
  }
  // Which datasets of /campaign are parameters, in the campaign file's order: a dimension
  // of its own (xarray opens /campaign only when every dataset has named dimensions).
  h5::Dataset parameters =
      h5::write_strings(path, g.get(), "parameters", where + "/parameters", names);
  h5::check(H5DSset_scale(parameters.get(), "parameters"), path,
            "cannot make /campaign/parameters a scale");
  long_name(path, parameters.get(), where + "/parameters", "the datasets that are parameters");
  write_statistics(path, g.get(), t, id.get());
}

void write_links(const std::string& path, hid_t file, const IndexTable& t) {
  h5::Group cases = h5::create_group(path, file, "cases", "/cases");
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
  static const std::set<std::string> reserved = {
      "id", "status", "error", "wall_time_s", "statistics", "parameters", "probability", "post"};
  return reserved.count(name) ? "parameter." + name : name;
}

void write_index_file(const std::string& path, const IndexTable& t) {
  h5::write_file_atomically(path, [&](hid_t file) {
    write_root_attributes(path, file, t.program_version);
    write_links(path, file, t);
    write_campaign(path, file, t);
  });
}

}  // namespace floatsweep::io
