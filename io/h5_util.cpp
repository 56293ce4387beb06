#include "io/h5_util.hpp"

#include <fcntl.h>
#include <hdf5_hl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "engine/core/errors.hpp"

namespace floatsweep::io::h5 {

namespace {

/// Datasets with more values than this are chunked and compressed; smaller ones are not
/// worth the chunk index overhead.
constexpr hsize_t kCompressAbove = 1000;
/// Target chunk size in values (64 KiB of doubles): large enough for gzip, small enough
/// that reading a window of a long series stays cheap.
constexpr hsize_t kChunkValues = 8192;
constexpr unsigned kGzipLevel = 4;

constexpr unsigned kOrderedLinks = H5P_CRT_ORDER_TRACKED | H5P_CRT_ORDER_INDEXED;

Attribute open_attribute(const std::string& path, hid_t object, const std::string& where,
                         const char* name) {
  const bool exists = check_tri(H5Aexists(object, name), path,
                                "cannot look up attribute '" + std::string(name) + "' of " + where);
  if (!exists) throw core::FileError(path, where + " has no attribute '" + name + "'");
  return Attribute{check_id(H5Aopen(object, name, H5P_DEFAULT), path,
                            "cannot open attribute '" + std::string(name) + "' of " + where)};
}

/// A scalar numeric attribute read as `memory_type` (HDF5 converts integer and float kinds).
template <typename T>
T read_number_attribute(const std::string& path, hid_t object, const std::string& where,
                        const char* name, hid_t memory_type) {
  const std::string what = "cannot read attribute '" + std::string(name) + "' of " + where;
  Attribute attr = open_attribute(path, object, where, name);
  Space space{check_id(H5Aget_space(attr.get()), path, what)};
  if (H5Sget_simple_extent_npoints(space.get()) != 1) {
    throw core::FileError(
        path, "attribute '" + std::string(name) + "' of " + where + " is not a single number");
  }
  T value{};
  check(H5Aread(attr.get(), memory_type, &value), path, what);
  return value;
}

template <typename T>
T read_scalar_dataset(const std::string& path, hid_t group, const std::string& name,
                      const std::string& where, hid_t memory_type) {
  if (object_type(path, group, name, where) != H5I_DATASET) {
    throw core::FileError(path, "missing dataset " + where);
  }
  const std::string what = "cannot read " + where;
  Dataset dataset = open_dataset(path, group, name, where);
  Space space{check_id(H5Dget_space(dataset.get()), path, what)};
  if (H5Sget_simple_extent_npoints(space.get()) != 1) {
    throw core::FileError(path, where + " is not a single value");
  }
  T value{};
  check(H5Dread(dataset.get(), memory_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, &value), path, what);
  return value;
}

/// Forces the file's data to disk, so that after the rename a crash cannot leave PATH naming
/// a file whose blocks were never written.
void sync_to_disk(const std::string& path, const std::string& temp_path) {
  const int fd = ::open(temp_path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0 || ::fsync(fd) != 0) {
    const std::string reason = std::strerror(errno);
    if (fd >= 0) ::close(fd);
    throw core::FileError(path, "cannot sync " + temp_path + ": " + reason);
  }
  ::close(fd);
}

/// Best effort: makes the rename itself durable. Failure only weakens the guarantee.
void sync_directory_of(const std::string& path) {
  std::filesystem::path dir = std::filesystem::path(path).parent_path();
  if (dir.empty()) dir = ".";
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}

/// Creates the file at temp_path, has `write` fill it, and closes it.
void write_temp_file(const std::string& path, const std::string& temp_path,
                     const std::function<void(hid_t)>& write) {
  PropertyList fcpl{check_id(H5Pcreate(H5P_FILE_CREATE), path, "H5Pcreate")};
  check(H5Pset_link_creation_order(fcpl.get(), kOrderedLinks), path, "H5Pset_link_creation_order");
  PropertyList fapl{check_id(H5Pcreate(H5P_FILE_ACCESS), path, "H5Pcreate")};
  // SEMI: closing fails rather than silently staying open if an object were still open,
  // so the rename never publishes a file that is not completely written.
  check(H5Pset_fclose_degree(fapl.get(), H5F_CLOSE_SEMI), path, "H5Pset_fclose_degree");
  File file{check_id(H5Fcreate(temp_path.c_str(), H5F_ACC_TRUNC, fcpl.get(), fapl.get()), path,
                     "cannot create " + temp_path)};
  write(file.get());
  check(H5Fflush(file.get(), H5F_SCOPE_GLOBAL), path, "cannot flush " + temp_path);
  if (!file.close()) fail(path, "cannot close " + temp_path);
}

}  // namespace

// --- Writing ---------------------------------------------------------------------------

Type utf8_string_type(const std::string& path) {
  Type type{check_id(H5Tcopy(H5T_C_S1), path, "H5Tcopy")};
  check(H5Tset_size(type.get(), H5T_VARIABLE), path, "H5Tset_size");
  check(H5Tset_cset(type.get(), H5T_CSET_UTF8), path, "H5Tset_cset");
  return type;
}

Space simple_space(const std::string& path, const std::vector<hsize_t>& dims) {
  if (dims.empty()) return Space{check_id(H5Screate(H5S_SCALAR), path, "H5Screate")};
  return Space{check_id(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr), path,
                        "H5Screate_simple")};
}

Group create_group(const std::string& path, hid_t parent, const std::string& name,
                   const std::string& where) {
  PropertyList gcpl{check_id(H5Pcreate(H5P_GROUP_CREATE), path, "H5Pcreate")};
  check(H5Pset_link_creation_order(gcpl.get(), kOrderedLinks), path, "H5Pset_link_creation_order");
  return Group{check_id(H5Gcreate2(parent, name.c_str(), H5P_DEFAULT, gcpl.get(), H5P_DEFAULT),
                        path, "cannot create group " + where)};
}

void write_attribute(const std::string& path, hid_t object, const std::string& where,
                     const char* name, hid_t file_type, hid_t memory_type, const void* value) {
  const std::string what = "cannot write attribute '" + std::string(name) + "' of " + where;
  Space space = simple_space(path, {});
  Attribute attr{check_id(
      H5Acreate2(object, name, file_type, space.get(), H5P_DEFAULT, H5P_DEFAULT), path, what)};
  check(H5Awrite(attr.get(), memory_type, value), path, what);
}

void write_string_attribute(const std::string& path, hid_t object, const std::string& where,
                            const char* name, const std::string& value) {
  Type type = utf8_string_type(path);
  const char* text = value.c_str();
  write_attribute(path, object, where, name, type.get(), type.get(), &text);
}

void write_double_attribute(const std::string& path, hid_t object, const std::string& where,
                            const char* name, double value) {
  write_attribute(path, object, where, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &value);
}

void write_int_attribute(const std::string& path, hid_t object, const std::string& where,
                         const char* name, int value) {
  write_attribute(path, object, where, name, H5T_STD_I32LE, H5T_NATIVE_INT, &value);
}

void write_int64_attribute(const std::string& path, hid_t object, const std::string& where,
                           const char* name, std::int64_t value) {
  write_attribute(path, object, where, name, H5T_STD_I64LE, H5T_NATIVE_INT64, &value);
}

Dataset write_doubles(const std::string& path, hid_t parent, const std::string& name,
                      const std::string& where, std::span<const double> values,
                      const std::vector<hsize_t>& dims, const std::string& units,
                      Compression compression) {
  const std::string what = "cannot write dataset " + where;
  hsize_t total = 1;
  for (hsize_t d : dims) total *= d;
  if (total != values.size()) {
    throw core::FileError(path, what + ": " + std::to_string(values.size()) +
                                    " values for a shape of " + std::to_string(total));
  }
  Space space = simple_space(path, dims);
  PropertyList dcpl{check_id(H5Pcreate(H5P_DATASET_CREATE), path, what)};
  if (compression == Compression::when_large && total > kCompressAbove) {
    std::vector<hsize_t> chunk = dims;
    const hsize_t row_values = std::max<hsize_t>(1, total / dims[0]);
    chunk[0] = std::clamp<hsize_t>(kChunkValues / row_values, 1, dims[0]);
    check(H5Pset_chunk(dcpl.get(), static_cast<int>(chunk.size()), chunk.data()), path, what);
    // Byte shuffling before deflate makes doubles compress markedly better, at little cost.
    check(H5Pset_shuffle(dcpl.get()), path, what);
    check(H5Pset_deflate(dcpl.get(), kGzipLevel), path, what);
  }
  Dataset dataset{check_id(H5Dcreate2(parent, name.c_str(), H5T_IEEE_F64LE, space.get(),
                                      H5P_DEFAULT, dcpl.get(), H5P_DEFAULT),
                           path, what)};
  if (total > 0) {
    check(H5Dwrite(dataset.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()),
          path, what);
  }
  write_string_attribute(path, dataset.get(), where, "units", units);
  return dataset;
}

Dataset write_strings(const std::string& path, hid_t parent, const std::string& name,
                      const std::string& where, const std::vector<std::string>& values,
                      bool scalar) {
  const std::string what = "cannot write dataset " + where;
  if (scalar && values.size() != 1) {
    throw core::FileError(
        path, what + ": a scalar holds one string, not " + std::to_string(values.size()));
  }
  Type type = utf8_string_type(path);
  Space space =
      simple_space(path, scalar ? std::vector<hsize_t>{} : std::vector<hsize_t>{values.size()});
  Dataset dataset{check_id(H5Dcreate2(parent, name.c_str(), type.get(), space.get(), H5P_DEFAULT,
                                      H5P_DEFAULT, H5P_DEFAULT),
                           path, what)};
  std::vector<const char*> pointers;
  pointers.reserve(values.size());
  for (const std::string& value : values) pointers.push_back(value.c_str());
  if (!pointers.empty()) {
    // HDF5 callocs a 1 MiB type-conversion buffer for every variable-length write unless
    // told otherwise, which dominated writing a campaign's index and a case's few strings.
    // The buffer holds the converted string descriptors, not the text: 16 bytes each do.
    PropertyList xfer{check_id(H5Pcreate(H5P_DATASET_XFER), path, what)};
    check(H5Pset_buffer(xfer.get(), std::max<std::size_t>(1024, 16 * values.size()), nullptr,
                        nullptr),
          path, what);
    check(H5Dwrite(dataset.get(), type.get(), H5S_ALL, H5S_ALL, xfer.get(), pointers.data()), path,
          what);
  }
  write_string_attribute(path, dataset.get(), where, "units", "");
  return dataset;
}

Dataset write_int64s(const std::string& path, hid_t parent, const std::string& name,
                     const std::string& where, const std::vector<std::int64_t>& values,
                     const std::string& units) {
  const std::string what = "cannot write dataset " + where;
  Space space = simple_space(path, {values.size()});
  Dataset dataset{check_id(H5Dcreate2(parent, name.c_str(), H5T_STD_I64LE, space.get(), H5P_DEFAULT,
                                      H5P_DEFAULT, H5P_DEFAULT),
                           path, what)};
  if (!values.empty()) {
    check(H5Dwrite(dataset.get(), H5T_NATIVE_INT64, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()),
          path, what);
  }
  write_string_attribute(path, dataset.get(), where, "units", units);
  return dataset;
}

void make_scale(const std::string& path, hid_t dataset, const std::string& where,
                const std::string& name) {
  check(H5DSset_scale(dataset, name.c_str()), path, "cannot make " + where + " a dimension scale");
}

void attach_scale(const std::string& path, hid_t dataset, hid_t scale, unsigned dim,
                  const std::string& where) {
  check(H5DSattach_scale(dataset, scale, dim), path,
        "cannot attach a dimension scale to dimension " + std::to_string(dim) + " of " + where);
}

void link_scale(const std::string& path, hid_t scale, hid_t group, const std::string& name,
                const std::string& where) {
  const std::string at = where + "/" + name;
  if (check_tri(H5Lexists(group, name.c_str(), H5P_DEFAULT), path, "cannot look up " + at)) return;
  check(H5Lcreate_hard(scale, ".", group, name.c_str(), H5P_DEFAULT, H5P_DEFAULT), path,
        "cannot link the dimension scale " + at);
}

bool is_dimension_scale(const std::string& path, hid_t parent, const std::string& name,
                        const std::string& where) {
  Dataset dataset = open_dataset(path, parent, name, where);
  return check_tri(H5DSis_scale(dataset.get()), path, "cannot inspect " + where);
}

void write_file_atomically(const std::string& path, const std::function<void(hid_t)>& write) {
  silence_error_printing();
  const std::string temp_path = path + ".tmp-" + std::to_string(::getpid());
  try {
    write_temp_file(path, temp_path, write);
    sync_to_disk(path, temp_path);
    if (std::rename(temp_path.c_str(), path.c_str()) != 0) {
      throw core::FileError(path, "cannot rename " + temp_path + " to it: " + std::strerror(errno));
    }
  } catch (...) {
    std::remove(temp_path.c_str());
    throw;
  }
  sync_directory_of(path);
}

void update_file_atomically(const std::string& path, const std::function<void(hid_t)>& update) {
  silence_error_printing();
  const std::string temp_path = path + ".tmp-" + std::to_string(::getpid());
  try {
    std::error_code ec;
    std::filesystem::copy_file(path, temp_path, std::filesystem::copy_options::overwrite_existing,
                               ec);
    if (ec) throw core::FileError(path, "cannot copy it to " + temp_path + ": " + ec.message());
    {
      PropertyList fapl{check_id(H5Pcreate(H5P_FILE_ACCESS), path, "H5Pcreate")};
      check(H5Pset_fclose_degree(fapl.get(), H5F_CLOSE_SEMI), path, "H5Pset_fclose_degree");
      File file{check_id(H5Fopen(temp_path.c_str(), H5F_ACC_RDWR, fapl.get()), path,
                         "cannot open " + temp_path + " for writing")};
      update(file.get());
      check(H5Fflush(file.get(), H5F_SCOPE_GLOBAL), path, "cannot flush " + temp_path);
      if (!file.close()) fail(path, "cannot close " + temp_path);
    }
    sync_to_disk(path, temp_path);
    if (std::rename(temp_path.c_str(), path.c_str()) != 0) {
      throw core::FileError(path, "cannot rename " + temp_path + " to it: " + std::strerror(errno));
    }
  } catch (...) {
    std::remove(temp_path.c_str());
    throw;
  }
  sync_directory_of(path);
}

// --- Reading ---------------------------------------------------------------------------

std::vector<std::string> link_names(const std::string& path, hid_t group,
                                    const std::string& where) {
  PropertyList gcpl{check_id(H5Gget_create_plist(group), path, "cannot inspect " + where)};
  unsigned flags = 0;
  check(H5Pget_link_creation_order(gcpl.get(), &flags), path, "cannot inspect " + where);
  const H5_index_t index = (flags & H5P_CRT_ORDER_TRACKED) ? H5_INDEX_CRT_ORDER : H5_INDEX_NAME;

  // Collected first so that no exception ever crosses HDF5's C iteration callback.
  std::vector<std::string> names;
  auto collect = [](hid_t, const char* name, const H5L_info_t*, void* data) -> herr_t {
    static_cast<std::vector<std::string>*>(data)->emplace_back(name);
    return 0;
  };
  check(H5Literate(group, index, H5_ITER_INC, nullptr, collect, &names), path,
        "cannot list " + where);
  return names;
}

H5I_type_t object_type(const std::string& path, hid_t group, const std::string& name,
                       const std::string& where) {
  if (!check_tri(H5Lexists(group, name.c_str(), H5P_DEFAULT), path, "cannot look up " + where)) {
    return H5I_BADID;
  }
  // A dangling soft link exists as a link but cannot be opened: treat it as absent.
  if (!check_tri(H5Oexists_by_name(group, name.c_str(), H5P_DEFAULT), path,
                 "cannot look up " + where)) {
    return H5I_BADID;
  }
  Handle<H5Oclose> object{
      check_id(H5Oopen(group, name.c_str(), H5P_DEFAULT), path, "cannot open " + where)};
  return H5Iget_type(object.get());
}

Group open_group(const std::string& path, hid_t parent, const std::string& name,
                 const std::string& where) {
  return Group{check_id(H5Gopen2(parent, name.c_str(), H5P_DEFAULT), path, "cannot open " + where)};
}

Dataset open_dataset(const std::string& path, hid_t parent, const std::string& name,
                     const std::string& where) {
  return Dataset{
      check_id(H5Dopen2(parent, name.c_str(), H5P_DEFAULT), path, "cannot open " + where)};
}

std::string read_string_attribute(const std::string& path, hid_t object, const std::string& where,
                                  const char* name) {
  const std::string what = "cannot read attribute '" + std::string(name) + "' of " + where;
  Attribute attr = open_attribute(path, object, where, name);
  Type type{check_id(H5Aget_type(attr.get()), path, what)};
  Space space{check_id(H5Aget_space(attr.get()), path, what)};
  if (H5Tget_class(type.get()) != H5T_STRING || H5Sget_simple_extent_npoints(space.get()) != 1) {
    throw core::FileError(
        path, "attribute '" + std::string(name) + "' of " + where + " is not a single string");
  }
  if (check_tri(H5Tis_variable_str(type.get()), path, what)) {
    char* text = nullptr;
    check(H5Aread(attr.get(), type.get(), &text), path, what);
    std::string value = text != nullptr ? text : "";
    H5free_memory(text);
    return value;
  }
  const std::size_t size = H5Tget_size(type.get());
  if (size == 0) fail(path, what);
  std::string value(size, '\0');
  check(H5Aread(attr.get(), type.get(), value.data()), path, what);
  value.resize(value.find('\0') == std::string::npos ? size : value.find('\0'));
  if (H5Tget_strpad(type.get()) == H5T_STR_SPACEPAD) {
    value.erase(value.find_last_not_of(' ') + 1);
  }
  return value;
}

double read_double_attribute(const std::string& path, hid_t object, const std::string& where,
                             const char* name) {
  return read_number_attribute<double>(path, object, where, name, H5T_NATIVE_DOUBLE);
}

std::int64_t read_int64_attribute(const std::string& path, hid_t object, const std::string& where,
                                  const char* name) {
  return read_number_attribute<std::int64_t>(path, object, where, name, H5T_NATIVE_INT64);
}

double read_scalar_double(const std::string& path, hid_t group, const std::string& name,
                          const std::string& where) {
  return read_scalar_dataset<double>(path, group, name, where, H5T_NATIVE_DOUBLE);
}

std::int64_t read_scalar_int64(const std::string& path, hid_t group, const std::string& name,
                               const std::string& where) {
  return read_scalar_dataset<std::int64_t>(path, group, name, where, H5T_NATIVE_INT64);
}

bool is_string_dataset(const std::string& path, hid_t parent, const std::string& name,
                       const std::string& where) {
  Dataset dataset = open_dataset(path, parent, name, where);
  Type type{check_id(H5Dget_type(dataset.get()), path, "cannot read " + where)};
  return H5Tget_class(type.get()) == H5T_STRING;
}

std::vector<std::string> read_strings(const std::string& path, hid_t parent,
                                      const std::string& name, const std::string& where) {
  const std::string what = "cannot read " + where;
  Dataset dataset = open_dataset(path, parent, name, where);
  Space space{check_id(H5Dget_space(dataset.get()), path, what)};
  const hssize_t n = H5Sget_simple_extent_npoints(space.get());
  if (n < 0) fail(path, what);
  Type memory = utf8_string_type(path);
  std::vector<char*> pointers(static_cast<std::size_t>(n), nullptr);
  if (n > 0) {
    check(H5Dread(dataset.get(), memory.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, pointers.data()),
          path, what);
  }
  std::vector<std::string> values;
  values.reserve(pointers.size());
  for (char* p : pointers) values.emplace_back(p != nullptr ? p : "");
  if (n > 0) H5Dvlen_reclaim(memory.get(), space.get(), H5P_DEFAULT, pointers.data());
  return values;
}

std::string read_string(const std::string& path, hid_t parent, const std::string& name,
                        const std::string& where) {
  std::vector<std::string> values = read_strings(path, parent, name, where);
  if (values.size() != 1) throw core::FileError(path, where + " is not a single string");
  return values.front();
}

std::vector<double> read_doubles(const std::string& path, hid_t parent, const std::string& name,
                                 const std::string& where, std::vector<hsize_t>* dims) {
  const std::string what = "cannot read " + where;
  Dataset dataset = open_dataset(path, parent, name, where);
  Space space{check_id(H5Dget_space(dataset.get()), path, what)};
  const int rank = H5Sget_simple_extent_ndims(space.get());
  if (rank < 0) fail(path, what);
  std::vector<hsize_t> shape(static_cast<std::size_t>(rank));
  if (rank > 0) H5Sget_simple_extent_dims(space.get(), shape.data(), nullptr);
  const hssize_t n = H5Sget_simple_extent_npoints(space.get());
  std::vector<double> values(static_cast<std::size_t>(n < 0 ? 0 : n));
  if (!values.empty()) {
    check(H5Dread(dataset.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()),
          path, what);
  }
  if (dims != nullptr) *dims = shape;
  return values;
}

}  // namespace floatsweep::io::h5
