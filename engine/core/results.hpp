#pragma once
// What one case produces, in memory, before io/results_writer puts it in HDF5.

#include <cstddef>
#include <map>
#include <string>
#include <vector>

namespace floatsweep::core {

/// One-number summary of a channel (post/statistics.hpp computes it). Writers and readers
/// iterate core/statistics_fields.hpp: a new member needs its row there.
struct Statistics {
  double mean = 0.0;
  double std = 0.0;  ///< population standard deviation (divides by N)
  double min = 0.0;
  double max = 0.0;
  double skewness = 0.0;
  double kurtosis = 0.0;                  ///< not excess: 3 for a Gaussian
  double zero_upcrossing_period_s = 0.0;  ///< mean period of up-crossings of the mean; NaN if < 2
  std::size_t samples = 0;
};

/// One-sided spectral density: integral over omega equals the variance.
struct Spectrum {
  std::vector<double> omega_rad_s;
  std::vector<double> density;  ///< (channel units)^2 s/rad
};

/// A recorded time series dataset, nt rows x columns, row-major.
struct Dataset {
  std::string path;                       ///< e.g. "bodies/fpso/motion", relative to the case
  std::vector<std::string> column_names;  ///< one per column (e.g. surge ... yaw)
  std::vector<std::string> column_units;  ///< one per column
  std::vector<double> values;             ///< nt * columns
  bool summarise = true;  ///< statistics and spectra of each column (not for a line's shape)
  std::size_t columns() const { return column_names.size(); }
};

/// A scalar channel's summary, named as the contract names channels:
/// `bodies/<body>/<dof>`, `connections/<name>/tension`, `lines/<line>/tension_a` ...
struct ChannelSummary {
  std::string name;
  std::string units;
  Statistics statistics;
  Spectrum spectrum;
};

/// One named column of a table, or one scalar (a single value).
struct TableColumn {
  std::string name;
  std::string units;
  std::vector<double> values;
};

/// Results indexed by something other than time: the cycles of a decay, the offsets of an
/// offset test. Every column has one value per index value; scalars have one value.
struct Table {
  std::string path;  ///< relative to the case, e.g. "decay", "offset"
  TableColumn index;
  std::vector<TableColumn> columns;
  std::vector<TableColumn> scalars;
};

enum class CaseStatus { done, failed };

struct CaseResults {
  std::string id;
  CaseStatus status = CaseStatus::done;
  std::string error;  ///< empty when done
  double wall_time_s = 0.0;
  std::map<std::string, std::string> parameters;  ///< campaign parameters (name -> value)
  std::string input_yaml;                         ///< the case YAML as it was run
  std::vector<double> time_s;
  std::vector<Dataset> datasets;
  std::vector<ChannelSummary> channels;
  std::vector<Table> tables;
};

}  // namespace floatsweep::core
