#pragma once
// The few HDF5 calls the campaign files need (the index OUT.h5 and reading per-case files
// back), on top of io/h5_handle.hpp. Every failure is a core::FileError naming `path`.

#include <hdf5.h>

#include <functional>
#include <string>
#include <vector>

#include "io/h5_handle.hpp"

namespace floatsweep::scheduler::h5util {

/// A group whose links keep their creation order (readers list cases in design order).
io::h5::Group create_group(const std::string& path, hid_t parent, const std::string& name);

void write_string_attribute(const std::string& path, hid_t object, const char* name,
                            const std::string& value);
void write_int64_attribute(const std::string& path, hid_t object, const char* name,
                           long long value);

/// 1-D variable-length UTF-8 strings, with a `units` attribute ("").
io::h5::Dataset write_strings(const std::string& path, hid_t parent, const std::string& name,
                              const std::vector<std::string>& values);
/// float64 of shape `dims` (row-major `values`), with a `units` attribute.
io::h5::Dataset write_doubles(const std::string& path, hid_t parent, const std::string& name,
                              const std::vector<double>& values, const std::vector<hsize_t>& dims,
                              const std::string& units);

/// A string attribute of `object`; throws if missing.
std::string read_string_attribute(const std::string& path, hid_t object, const char* name);
/// A scalar string dataset (variable-length).
std::string read_string(const std::string& path, hid_t parent, const char* name);
/// A 1-D string dataset.
std::vector<std::string> read_strings(const std::string& path, hid_t parent, const char* name);
/// A float64 dataset of any shape, row-major; `dims` receives its shape when not null.
std::vector<double> read_doubles(const std::string& path, hid_t parent, const char* name,
                                 std::vector<hsize_t>* dims = nullptr);
/// Whether `name` exists in `parent` and resolves to an object (follows external links).
bool exists(const std::string& path, hid_t parent, const char* name);

/// Writes with `write(file)` into PATH.tmp-<pid>, closes, syncs and renames over PATH:
/// PATH is always either the old file or the complete new one.
void write_file_atomically(const std::string& path, const std::function<void(hid_t)>& write);

}  // namespace floatsweep::scheduler::h5util
