#pragma once
// What makes an HDF5 file a FloatSweep results file, a case's or a campaign's index: the
// root attributes format = "floatsweep-results", version, program_version and created.

#include <string>

#include "io/h5_handle.hpp"

namespace floatsweep::io {

/// Writes the root attributes of a new results file; `created` is now (UTC, ISO 8601).
void write_root_attributes(const std::string& path, hid_t file, const std::string& program_version);

/// Opens PATH read-only. Throws core::FileError naming it if it does not exist, is not HDF5,
/// is not a FloatSweep results file (no or another `format`) or is of a newer version.
h5::File open_results_file(const std::string& path);

}  // namespace floatsweep::io
