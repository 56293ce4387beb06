#pragma once
// RAII owners for HDF5 identifiers and the checks that turn failed HDF5 calls into
// core::FileError. Header-only, for io/ alone: io/h5_util.hpp builds the shared calls on it.

#include <hdf5.h>

#include <string>
#include <utility>

#include "engine/core/errors.hpp"

namespace floatsweep::io::h5 {

/// Owns one hid_t and closes it with Close. Move-only.
template <herr_t (*Close)(hid_t)>
class Handle {
 public:
  Handle() = default;
  explicit Handle(hid_t id) : id_(id) {}
  ~Handle() { reset(); }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  Handle(Handle&& other) noexcept : id_(std::exchange(other.id_, H5I_INVALID_HID)) {}
  Handle& operator=(Handle&& other) noexcept {
    if (this != &other) {
      reset();
      id_ = std::exchange(other.id_, H5I_INVALID_HID);
    }
    return *this;
  }

  hid_t get() const { return id_; }
  bool valid() const { return id_ >= 0; }

  /// Closes now and reports whether it worked (a file close can fail while flushing).
  bool close() {
    if (!valid()) return true;
    return Close(std::exchange(id_, H5I_INVALID_HID)) >= 0;
  }

  void reset() {
    // A destructor cannot report errors; callers that care use close().
    if (valid()) Close(std::exchange(id_, H5I_INVALID_HID));
  }

 private:
  hid_t id_ = H5I_INVALID_HID;
};

using File = Handle<H5Fclose>;
using Group = Handle<H5Gclose>;
using Dataset = Handle<H5Dclose>;
using Space = Handle<H5Sclose>;
using Type = Handle<H5Tclose>;
using Attribute = Handle<H5Aclose>;
using PropertyList = Handle<H5Pclose>;

/// Silences HDF5's own printing of error stacks to stderr: we report errors ourselves.
inline void silence_error_printing() {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
}

/// The description of the innermost entry of the current HDF5 error stack (where the
/// problem was detected, e.g. "unable to open file: ... No such file or directory"), or ""
/// when the stack is empty.
inline std::string error_stack_message() {
  std::string message;
  auto innermost = [](unsigned n, const H5E_error2_t* err, void* data) -> herr_t {
    if (n == 0 && err->desc != nullptr) *static_cast<std::string*>(data) = err->desc;
    return 0;
  };
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_UPWARD, innermost, &message);
  return message;
}

/// Throws core::FileError(path, what), appending HDF5's explanation when it has one.
[[noreturn]] inline void fail(const std::string& path, const std::string& what) {
  const std::string detail = error_stack_message();
  H5Eclear2(H5E_DEFAULT);
  throw core::FileError(path, detail.empty() ? what : what + " (" + detail + ")");
}

/// Returns id if it is valid, otherwise throws FileError(path, what).
inline hid_t check_id(hid_t id, const std::string& path, const std::string& what) {
  if (id < 0) fail(path, what);
  return id;
}

/// Throws FileError(path, what) if an herr_t status is negative.
inline void check(herr_t status, const std::string& path, const std::string& what) {
  if (status < 0) fail(path, what);
}

/// Turns an htri_t into a bool, throwing FileError(path, what) if it is negative.
inline bool check_tri(htri_t result, const std::string& path, const std::string& what) {
  if (result < 0) fail(path, what);
  return result > 0;
}

}  // namespace floatsweep::io::h5
