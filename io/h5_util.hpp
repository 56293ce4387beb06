#pragma once
// The HDF5 calls FloatSweep's files share, on top of io/h5_handle.hpp: groups that keep
// their links in creation order, UTF-8 string and float64 datasets and attributes, reading
// them back, and writing a whole file crash-safely. Every failure is a core::FileError
// naming `path`, the user-facing file, and `where`, the object in it (e.g. "/campaign/id").

#include <hdf5.h>

#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "io/h5_handle.hpp"

namespace floatsweep::io::h5 {

// --- Writing ---------------------------------------------------------------------------

/// A variable-length UTF-8 string type.
Type utf8_string_type(const std::string& path);
/// A dataspace of shape `dims`; scalar when dims is empty.
Space simple_space(const std::string& path, const std::vector<hsize_t>& dims);

/// A new group whose links keep their creation order (readers list cases and channels in
/// the order written, not alphabetically).
Group create_group(const std::string& path, hid_t parent, const std::string& name,
                   const std::string& where);

/// A scalar attribute `name` of `object` (at `where`).
void write_attribute(const std::string& path, hid_t object, const std::string& where,
                     const char* name, hid_t file_type, hid_t memory_type, const void* value);
void write_string_attribute(const std::string& path, hid_t object, const std::string& where,
                            const char* name, const std::string& value);
void write_double_attribute(const std::string& path, hid_t object, const std::string& where,
                            const char* name, double value);
/// Stored as a 32-bit integer.
void write_int_attribute(const std::string& path, hid_t object, const std::string& where,
                         const char* name, int value);
void write_int64_attribute(const std::string& path, hid_t object, const std::string& where,
                           const char* name, std::int64_t value);

enum class Compression {
  none,       ///< contiguous
  when_large  ///< chunked, shuffled and gzip-compressed above a thousand values
};

/// A float64 dataset `name` (at `where`) of shape `dims` holding `values` row-major, with a
/// `units` attribute.
Dataset write_doubles(const std::string& path, hid_t parent, const std::string& name,
                      const std::string& where, std::span<const double> values,
                      const std::vector<hsize_t>& dims, const std::string& units,
                      Compression compression = Compression::none);

/// A variable-length UTF-8 string dataset with a `units` attribute (""): scalar if
/// `scalar` (values then holds one string), else 1-D with one row per value.
Dataset write_strings(const std::string& path, hid_t parent, const std::string& name,
                      const std::string& where, const std::vector<std::string>& values,
                      bool scalar = false);

/// A 1-D int64 dataset (node numbers, indices) with a `units` attribute.
Dataset write_int64s(const std::string& path, hid_t parent, const std::string& name,
                     const std::string& where, const std::vector<std::int64_t>& values,
                     const std::string& units);

// --- Dimension scales (netCDF-4's dimensions, as xarray and h5netcdf read them) ----------

/// Makes 1-D `dataset` (at `where`) a dimension scale named `name`: netCDF readers see a
/// dimension and its coordinate variable.
void make_scale(const std::string& path, hid_t dataset, const std::string& where,
                const std::string& name);
/// Attaches `scale` to dimension `dim` of `dataset` (at `where`).
void attach_scale(const std::string& path, hid_t dataset, hid_t scale, unsigned dim,
                  const std::string& where);
/// Links `scale` into `group` (at `where`) as `name`, unless `group` already has a link of
/// that name: a hard link, no copy. netCDF readers open one group at a time and take a
/// dimension's values only from a coordinate variable in that group.
void link_scale(const std::string& path, hid_t scale, hid_t group, const std::string& name,
                const std::string& where);
/// Whether dataset `name` in `parent` (at `where`) is a dimension scale (a coordinate, not
/// a recorded series): readers walking a group skip these.
bool is_dimension_scale(const std::string& path, hid_t parent, const std::string& name,
                        const std::string& where);

/// Writes with `write(file)` into PATH.tmp-<pid>, flushes, closes, syncs it to disk and
/// renames it over PATH (the rename is the commit): PATH is always either the old file or
/// the complete new one. On any error removes the temp file and throws. The file's root
/// keeps its links in creation order.
void write_file_atomically(const std::string& path, const std::function<void(hid_t file)>& write);

/// Changes an existing file crash-safely: copies PATH to PATH.tmp-<pid>, opens the copy
/// read-write, has `update(file)` change it, flushes, closes, syncs and renames it over PATH.
/// PATH is always either the old file or the complete new one; what `update` leaves alone
/// keeps its bytes. On any error removes the copy and throws.
void update_file_atomically(const std::string& path, const std::function<void(hid_t file)>& update);

// --- Reading ---------------------------------------------------------------------------

/// Names of the links in `group`, in creation order when the group tracks it (all groups
/// FloatSweep writes do), else in name order.
std::vector<std::string> link_names(const std::string& path, hid_t group, const std::string& where);

/// The type of object `name` in `group` (H5I_GROUP, H5I_DATASET ...), H5I_BADID if absent
/// or a dangling soft link.
H5I_type_t object_type(const std::string& path, hid_t group, const std::string& name,
                       const std::string& where);

Group open_group(const std::string& path, hid_t parent, const std::string& name,
                 const std::string& where);

Dataset open_dataset(const std::string& path, hid_t parent, const std::string& name,
                     const std::string& where);

/// A scalar string attribute, variable-length (as FloatSweep writes) or fixed-length.
std::string read_string_attribute(const std::string& path, hid_t object, const std::string& where,
                                  const char* name);
/// A scalar numeric attribute, converted by HDF5 from whatever integer or float it is.
double read_double_attribute(const std::string& path, hid_t object, const std::string& where,
                             const char* name);
std::int64_t read_int64_attribute(const std::string& path, hid_t object, const std::string& where,
                                  const char* name);

/// The single value of scalar dataset `name` in `group`; `where` is the dataset's path.
double read_scalar_double(const std::string& path, hid_t group, const std::string& name,
                          const std::string& where);
std::int64_t read_scalar_int64(const std::string& path, hid_t group, const std::string& name,
                               const std::string& where);

/// Whether dataset `name` in `parent` (at `where`) holds strings.
bool is_string_dataset(const std::string& path, hid_t parent, const std::string& name,
                       const std::string& where);
/// A string dataset of any shape, as UTF-8 strings in row-major order.
std::vector<std::string> read_strings(const std::string& path, hid_t parent,
                                      const std::string& name, const std::string& where);
/// A string dataset holding exactly one string.
std::string read_string(const std::string& path, hid_t parent, const std::string& name,
                        const std::string& where);
/// A float64 dataset of any shape, row-major; `dims` receives its shape when not null.
std::vector<double> read_doubles(const std::string& path, hid_t parent, const std::string& name,
                                 const std::string& where, std::vector<hsize_t>* dims = nullptr);

}  // namespace floatsweep::io::h5
