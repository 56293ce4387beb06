#include "io/results_format.hpp"

#include <ctime>
#include <filesystem>

#include "engine/core/errors.hpp"
#include "io/h5_util.hpp"

namespace floatsweep::io {

namespace {

constexpr const char* kFormat = "floatsweep-results";
/// The version this program writes, and the newest it reads.
constexpr int kFormatVersion = 1;

std::string iso8601_utc_now() {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char buffer[32];
  std::strftime(buffer, sizeof buffer, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return buffer;
}

}  // namespace

void write_root_attributes(const std::string& path, hid_t file,
                           const std::string& program_version) {
  h5::write_string_attribute(path, file, "/", "format", kFormat);
  h5::write_int_attribute(path, file, "/", "version", kFormatVersion);
  h5::write_string_attribute(path, file, "/", "program_version", program_version);
  h5::write_string_attribute(path, file, "/", "created", iso8601_utc_now());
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
  const std::string format = h5::read_string_attribute(path, file.get(), "/", "format");
  if (format != kFormat) {
    throw core::FileError(path, "not a FloatSweep results file (format is '" + format + "')");
  }
  const auto version = h5::read_int64_attribute(path, file.get(), "/", "version");
  if (version < 1 || version > kFormatVersion) {
    throw core::FileError(path, "results format version " + std::to_string(version) +
                                    " is not supported (this program reads versions 1 to " +
                                    std::to_string(kFormatVersion) + ")");
  }
  return file;
}

}  // namespace floatsweep::io
