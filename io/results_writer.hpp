#pragma once
// Writes case results to a FloatSweep results file (HDF5). The layout is the product's
// contract; docs and tests/cli/h5py_layout_check.py describe it. In short:
//   /                 attrs format = "floatsweep-results", version = 1, program_version, created
//   /cases/<id>/      attrs status, error, wall_time_s, parameters (JSON); datasets input, time
//                     (dimension scale), one per core::Dataset, statistics/<channel>/<field>
//                     (one per row of core::kStatisticFields), spectra/<channel>/{frequency,
//                     density}
//   /campaign/        id (a dimension scale), status: the case table
// Every dataset has `units` and `long_name` attributes. For netCDF readers (xarray with
// h5netcdf) each group holding series also links the case's `time`, a 2-D series gets a
// coordinate along its columns beside it (io/results_writer_names.hpp), a spectrum's
// frequency and a table's index are dimension scales, the index linked into the groups
// below the table.

#include <map>
#include <string>
#include <vector>

#include "engine/core/results.hpp"

namespace floatsweep::io {

/// What the file records about the program that wrote it.
struct ProgramInfo {
  std::string version;  ///< e.g. "0.1.0"
};

/// Writes a results file holding the given cases, crash-safely: writes PATH.tmp-<pid>, flushes,
/// closes, then renames over PATH (the rename is the commit). On any error removes the temp file
/// and throws core::FileError; PATH is then untouched.
///
/// Rejected as FileError before anything reaches PATH: empty or duplicate case ids, ids with
/// '/', dataset or channel paths with empty or "." components, a dataset whose value count is
/// not time_s.size() * columns, a spectrum whose two arrays differ in length.
/// A case without time samples (a failed case that produced none) gets no `time` and no time
/// series; its datasets must then be empty.
/// Not safe to call from several threads at once on the same PATH.
void write_results_file(const std::string& path, const std::vector<core::CaseResults>& cases,
                        const ProgramInfo& info);

/// The /cases/<id> `parameters` attribute: the campaign parameters as a JSON object.
std::string parameters_json(const std::map<std::string, std::string>& parameters);

/// The `units` attribute of a dataset whose columns have `column_units`: the one unit if
/// all agree, else all of them joined by ", ".
std::string joined_units(const std::vector<std::string>& column_units);

/// Units of a spectral density of a channel in `units`: "m" -> "m^2 s/rad",
/// "m/s" -> "(m/s)^2 s/rad", "" or "1" -> "s/rad".
std::string spectral_density_units(const std::string& units);

}  // namespace floatsweep::io
