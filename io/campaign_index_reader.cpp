#include <hdf5.h>

#include <filesystem>

#include "engine/core/errors.hpp"
#include "io/campaign_index.hpp"
#include "io/h5_handle.hpp"
#include "io/h5_util.hpp"

namespace floatsweep::io {

namespace {

/// The campaign's name of the parameter stored as dataset `dataset` (parameter_dataset_name
/// inverted).
std::string parameter_name(const std::string& dataset) {
  const std::string prefix = "parameter.";
  if (dataset.rfind(prefix, 0) == 0) {
    const std::string name = dataset.substr(prefix.size());
    if (parameter_dataset_name(name) == dataset) return name;
  }
  return dataset;
}

IndexTable::Parameter read_parameter(const std::string& path, hid_t campaign,
                                     const std::string& dataset) {
  const std::string where = "/campaign/" + dataset;
  IndexTable::Parameter p;
  p.name = parameter_name(dataset);
  p.numeric = !h5::is_string_dataset(path, campaign, dataset, where);
  if (p.numeric) {
    p.numbers = h5::read_doubles(path, campaign, dataset, where);
  } else {
    p.texts = h5::read_strings(path, campaign, dataset, where);
  }
  h5::Dataset ds = h5::open_dataset(path, campaign, dataset, where);
  p.path = h5::read_string_attribute(path, ds.get(), where, "path");
  return p;
}

}  // namespace

IndexTable read_index_file(const std::string& path) {
  h5::silence_error_printing();
  h5::File file{
      h5::check_id(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), path, "cannot open")};
  IndexTable t;
  t.program_version = h5::read_string_attribute(path, file.get(), "/", "program_version");

  const std::string where = "/campaign";
  h5::Group campaign = h5::open_group(path, file.get(), "campaign", where);
  const hid_t g = campaign.get();
  t.campaign_name = h5::read_string_attribute(path, g, where, "name");
  t.campaign_file = h5::read_string_attribute(path, g, where, "campaign_file");
  const std::int64_t total = h5::read_int64_attribute(path, g, where, "cases_total");
  t.cases_total = total > 0 ? static_cast<std::size_t>(total) : 0;
  t.ids = h5::read_strings(path, g, "id", where + "/id");
  t.statuses = h5::read_strings(path, g, "status", where + "/status");
  t.errors = h5::read_strings(path, g, "error", where + "/error");
  t.wall_time_s = h5::read_doubles(path, g, "wall_time_s", where + "/wall_time_s");
  if (h5::object_type(path, g, "probability", where + "/probability") == H5I_DATASET)
    t.probability = h5::read_doubles(path, g, "probability", where + "/probability");
  for (const std::string& dataset : h5::read_strings(path, g, "parameters", where + "/parameters"))
    t.parameters.push_back(read_parameter(path, g, dataset));

  const std::string statistics_where = where + "/statistics";
  h5::Group statistics = h5::open_group(path, g, "statistics", statistics_where);
  const hid_t s = statistics.get();
  t.channels = h5::read_strings(path, s, "channels", statistics_where + "/channels");
  t.channel_units = h5::read_strings(path, s, "units", statistics_where + "/units");
  for (std::size_t k = 0; k < kTableStatistics.size(); ++k) {
    const std::string name = kTableStatistics[k];
    t.statistics[k] = h5::read_doubles(path, s, name, statistics_where + "/" + name);
  }

  const std::size_t rows = t.ids.size();
  const bool rows_agree = t.statuses.size() == rows && t.errors.size() == rows &&
                          t.wall_time_s.size() == rows &&
                          (t.probability.empty() || t.probability.size() == rows);
  if (!rows_agree) throw core::FileError(path, "the columns of /campaign differ in length");
  for (const auto& p : t.parameters) {
    if ((p.numeric ? p.numbers.size() : p.texts.size()) != rows)
      throw core::FileError(path, "parameter " + p.name + " has not one value per case");
  }
  if (t.channel_units.size() != t.channels.size())
    throw core::FileError(path, "/campaign/statistics has not one unit per channel");
  for (const auto& table : t.statistics) {
    if (table.size() != rows * t.channels.size())
      throw core::FileError(path, "a table of /campaign/statistics is not cases x channels");
  }
  return t;
}

bool is_campaign_index(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return false;
  h5::silence_error_printing();
  if (H5Fis_hdf5(path.c_str()) <= 0) {
    H5Eclear2(H5E_DEFAULT);
    return false;
  }
  h5::File file{H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT)};
  if (!file.valid()) {
    H5Eclear2(H5E_DEFAULT);
    return false;
  }
  const bool ok = H5Lexists(file.get(), "campaign", H5P_DEFAULT) > 0 &&
                  H5Aexists_by_name(file.get(), "campaign", "cases_total", H5P_DEFAULT) > 0;
  H5Eclear2(H5E_DEFAULT);
  return ok;
}

}  // namespace floatsweep::io
