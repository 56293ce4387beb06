#pragma once
// Where a campaign's results go: the index OUT.h5 and the folder OUT.h5.d beside it with
// one file per case. Preparing them refuses to overwrite earlier results unless resuming,
// and locks the folder so that two campaigns never write into the same place.

#include <string>

#include "io/campaign_index.hpp"

namespace floatsweep::scheduler {

struct OutputPaths {
  std::string index;        ///< OUT.h5, as given
  std::string folder;       ///< OUT.h5.d
  std::string folder_name;  ///< "OUT.h5.d" without directories: external links name it so

  static OutputPaths for_index(const std::string& index_path);
  /// OUT.h5.d/<id>.h5
  std::string case_file(const std::string& id) const;
};

/// Holds an exclusive lock (flock) on OUT.h5.d for the campaign's lifetime; the kernel
/// drops it when the process dies, so a killed campaign never leaves a stale lock.
class OutputLock {
 public:
  OutputLock() = default;
  explicit OutputLock(int fd) : fd_(fd) {}
  ~OutputLock();
  OutputLock(const OutputLock&) = delete;
  OutputLock& operator=(const OutputLock&) = delete;
  OutputLock(OutputLock&& other) noexcept;
  OutputLock& operator=(OutputLock&& other) noexcept;

 private:
  int fd_ = -1;
};

/// Checks and prepares the output before anything runs. Without `resume`, an existing
/// OUT.h5 or OUT.h5.d is a core::FileError (say --resume or remove them); with it, OUT.h5
/// must be a campaign index if it exists. Creates OUT.h5.d, locks it (FileError if another
/// campaign holds it) and removes temporary files a killed run left (`*.tmp-<pid>`).
OutputLock prepare_output(const OutputPaths& paths, bool resume);

/// Whether `path` is a campaign index that `floatsweep campaign` wrote.
using io::is_campaign_index;

}  // namespace floatsweep::scheduler
