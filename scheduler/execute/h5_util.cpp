#include "scheduler/execute/h5_util.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "engine/core/errors.hpp"

namespace floatsweep::scheduler::h5util {
namespace h5 = io::h5;

namespace {

h5::Type utf8_type(const std::string& path) {
  h5::Type type{h5::check_id(H5Tcopy(H5T_C_S1), path, "H5Tcopy")};
  h5::check(H5Tset_size(type.get(), H5T_VARIABLE), path, "H5Tset_size");
  h5::check(H5Tset_cset(type.get(), H5T_CSET_UTF8), path, "H5Tset_cset");
  return type;
}

h5::Space space_of(const std::string& path, const std::vector<hsize_t>& dims) {
  if (dims.empty()) return h5::Space{h5::check_id(H5Screate(H5S_SCALAR), path, "H5Screate")};
  return h5::Space{h5::check_id(
      H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr), path, "H5Screate")};
}

h5::Dataset open_dataset(const std::string& path, hid_t parent, const char* name) {
  return h5::Dataset{
      h5::check_id(H5Dopen2(parent, name, H5P_DEFAULT), path, std::string("cannot open ") + name)};
}

void sync_file(const std::string& path, const std::string& file) {
  const int fd = ::open(file.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0 || ::fsync(fd) != 0) {
    const std::string reason = std::strerror(errno);
    if (fd >= 0) ::close(fd);
    throw core::FileError(path, "cannot sync " + file + ": " + reason);
  }
  ::close(fd);
}

}  // namespace

h5::Group create_group(const std::string& path, hid_t parent, const std::string& name) {
  h5::PropertyList gcpl{h5::check_id(H5Pcreate(H5P_GROUP_CREATE), path, "H5Pcreate")};
  h5::check(H5Pset_link_creation_order(gcpl.get(), H5P_CRT_ORDER_TRACKED | H5P_CRT_ORDER_INDEXED),
            path, "H5Pset_link_creation_order");
  return h5::Group{
      h5::check_id(H5Gcreate2(parent, name.c_str(), H5P_DEFAULT, gcpl.get(), H5P_DEFAULT), path,
                   "cannot create group " + name)};
}

void write_string_attribute(const std::string& path, hid_t object, const char* name,
                            const std::string& value) {
  h5::Type type = utf8_type(path);
  h5::Space space = space_of(path, {});
  h5::Attribute attr{
      h5::check_id(H5Acreate2(object, name, type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT),
                   path, std::string("cannot write attribute ") + name)};
  const char* text = value.c_str();
  h5::check(H5Awrite(attr.get(), type.get(), &text), path,
            std::string("cannot write attribute ") + name);
}

void write_int64_attribute(const std::string& path, hid_t object, const char* name,
                           long long value) {
  h5::Space space = space_of(path, {});
  h5::Attribute attr{
      h5::check_id(H5Acreate2(object, name, H5T_STD_I64LE, space.get(), H5P_DEFAULT, H5P_DEFAULT),
                   path, std::string("cannot write attribute ") + name)};
  h5::check(H5Awrite(attr.get(), H5T_NATIVE_LLONG, &value), path,
            std::string("cannot write attribute ") + name);
}

h5::Dataset write_strings(const std::string& path, hid_t parent, const std::string& name,
                          const std::vector<std::string>& values) {
  h5::Type type = utf8_type(path);
  h5::Space space = space_of(path, {values.size()});
  h5::Dataset ds{h5::check_id(H5Dcreate2(parent, name.c_str(), type.get(), space.get(), H5P_DEFAULT,
                                         H5P_DEFAULT, H5P_DEFAULT),
                              path, "cannot write dataset " + name)};
  std::vector<const char*> pointers;
  pointers.reserve(values.size());
  for (const auto& v : values) pointers.push_back(v.c_str());
  if (!pointers.empty()) {
    // HDF5 callocs a 1 MiB type-conversion buffer for every variable-length write unless
    // told otherwise: that zeroing was most of the index's cost. 16 bytes per string do.
    h5::PropertyList dxpl{h5::check_id(H5Pcreate(H5P_DATASET_XFER), path, "H5Pcreate")};
    h5::check(H5Pset_buffer(dxpl.get(), std::max<std::size_t>(1024, 16 * values.size()), nullptr,
                            nullptr),
              path, "H5Pset_buffer");
    h5::check(H5Dwrite(ds.get(), type.get(), H5S_ALL, H5S_ALL, dxpl.get(), pointers.data()), path,
              "cannot write dataset " + name);
  }
  write_string_attribute(path, ds.get(), "units", "");
  return ds;
}

h5::Dataset write_doubles(const std::string& path, hid_t parent, const std::string& name,
                          const std::vector<double>& values, const std::vector<hsize_t>& dims,
                          const std::string& units) {
  h5::Space space = space_of(path, dims);
  h5::Dataset ds{h5::check_id(H5Dcreate2(parent, name.c_str(), H5T_IEEE_F64LE, space.get(),
                                         H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                              path, "cannot write dataset " + name)};
  if (!values.empty())
    h5::check(H5Dwrite(ds.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()),
              path, "cannot write dataset " + name);
  write_string_attribute(path, ds.get(), "units", units);
  return ds;
}

std::string read_string_attribute(const std::string& path, hid_t object, const char* name) {
  const std::string what = std::string("cannot read attribute ") + name;
  if (!h5::check_tri(H5Aexists(object, name), path, what))
    throw core::FileError(path, std::string("no attribute '") + name + "'");
  h5::Attribute attr{h5::check_id(H5Aopen(object, name, H5P_DEFAULT), path, what)};
  h5::Type type{h5::check_id(H5Aget_type(attr.get()), path, what)};
  if (H5Tget_class(type.get()) != H5T_STRING || H5Tis_variable_str(type.get()) <= 0)
    throw core::FileError(path, std::string("attribute '") + name + "' is not a string");
  h5::Type memory = utf8_type(path);
  char* text = nullptr;
  h5::check(H5Aread(attr.get(), memory.get(), &text), path, what);
  std::string value = text ? text : "";
  H5free_memory(text);
  return value;
}

std::vector<std::string> read_strings(const std::string& path, hid_t parent, const char* name) {
  const std::string what = std::string("cannot read ") + name;
  h5::Dataset ds = open_dataset(path, parent, name);
  h5::Space space{h5::check_id(H5Dget_space(ds.get()), path, what)};
  const hssize_t n = H5Sget_simple_extent_npoints(space.get());
  if (n < 0) h5::fail(path, what);
  h5::Type memory = utf8_type(path);
  std::vector<char*> pointers(static_cast<std::size_t>(n), nullptr);
  if (n > 0)
    h5::check(H5Dread(ds.get(), memory.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, pointers.data()), path,
              what);
  std::vector<std::string> out;
  out.reserve(pointers.size());
  for (char* p : pointers) out.emplace_back(p ? p : "");
  if (n > 0) H5Dvlen_reclaim(memory.get(), space.get(), H5P_DEFAULT, pointers.data());
  return out;
}

std::string read_string(const std::string& path, hid_t parent, const char* name) {
  std::vector<std::string> v = read_strings(path, parent, name);
  if (v.size() != 1) throw core::FileError(path, std::string(name) + " is not a single string");
  return v.front();
}

std::vector<double> read_doubles(const std::string& path, hid_t parent, const char* name,
                                 std::vector<hsize_t>* dims) {
  const std::string what = std::string("cannot read ") + name;
  h5::Dataset ds = open_dataset(path, parent, name);
  h5::Space space{h5::check_id(H5Dget_space(ds.get()), path, what)};
  const int rank = H5Sget_simple_extent_ndims(space.get());
  if (rank < 0) h5::fail(path, what);
  std::vector<hsize_t> shape(static_cast<std::size_t>(rank));
  if (rank > 0) H5Sget_simple_extent_dims(space.get(), shape.data(), nullptr);
  const hssize_t n = H5Sget_simple_extent_npoints(space.get());
  std::vector<double> out(static_cast<std::size_t>(n < 0 ? 0 : n));
  if (!out.empty())
    h5::check(H5Dread(ds.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()), path,
              what);
  if (dims) *dims = shape;
  return out;
}

bool exists(const std::string& path, hid_t parent, const char* name) {
  if (!h5::check_tri(H5Lexists(parent, name, H5P_DEFAULT), path, "cannot look up")) return false;
  const htri_t resolves = H5Oexists_by_name(parent, name, H5P_DEFAULT);
  if (resolves < 0) H5Eclear2(H5E_DEFAULT);  // a dangling external link: treat as absent
  return resolves > 0;
}

void write_file_atomically(const std::string& path, const std::function<void(hid_t)>& write) {
  h5::silence_error_printing();
  const std::string temp = path + ".tmp-" + std::to_string(::getpid());
  try {
    {
      h5::PropertyList fcpl{h5::check_id(H5Pcreate(H5P_FILE_CREATE), path, "H5Pcreate")};
      h5::check(
          H5Pset_link_creation_order(fcpl.get(), H5P_CRT_ORDER_TRACKED | H5P_CRT_ORDER_INDEXED),
          path, "H5Pset_link_creation_order");
      h5::PropertyList fapl{h5::check_id(H5Pcreate(H5P_FILE_ACCESS), path, "H5Pcreate")};
      // SEMI: the close fails if anything is left open, so a half-written file never
      // gets the final name.
      h5::check(H5Pset_fclose_degree(fapl.get(), H5F_CLOSE_SEMI), path, "H5Pset_fclose_degree");
      h5::File file{h5::check_id(H5Fcreate(temp.c_str(), H5F_ACC_TRUNC, fcpl.get(), fapl.get()),
                                 path, "cannot create " + temp)};
      write(file.get());
      if (!file.close()) h5::fail(path, "cannot close " + temp);
    }
    sync_file(path, temp);
    if (std::rename(temp.c_str(), path.c_str()) != 0)
      throw core::FileError(path, "cannot rename " + temp + " to it: " + std::strerror(errno));
  } catch (...) {
    std::remove(temp.c_str());
    throw;
  }
  std::filesystem::path dir = std::filesystem::path(path).parent_path();
  if (dir.empty()) dir = ".";
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd >= 0) {
    ::fsync(fd);  // best effort: makes the rename durable
    ::close(fd);
  }
}

}  // namespace floatsweep::scheduler::h5util
