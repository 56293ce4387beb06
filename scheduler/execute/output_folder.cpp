#include "scheduler/execute/output_folder.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <regex>
#include <utility>

#include "engine/core/errors.hpp"

namespace floatsweep::scheduler {
namespace fs = std::filesystem;

namespace {

/// A temporary file of ours: NAME.tmp-<pid> (results writer and index writer).
bool is_temp_file(const std::string& name) {
  static const std::regex pattern(R"(.+\.tmp-[0-9]+)");
  return std::regex_match(name, pattern);
}

void remove_temp_files(const fs::path& dir, const std::string& prefix) {
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind(prefix, 0) == 0 && is_temp_file(name)) fs::remove(entry.path(), ec);
  }
}

}  // namespace

OutputPaths OutputPaths::for_index(const std::string& index_path) {
  OutputPaths p;
  p.index = index_path;
  p.folder = index_path + ".d";
  p.folder_name = fs::path(p.folder).filename().string();
  return p;
}

std::string OutputPaths::case_file(const std::string& id) const {
  return folder + "/" + id + ".h5";
}

OutputLock::~OutputLock() {
  if (fd_ >= 0) ::close(fd_);  // closing drops the flock
}

OutputLock::OutputLock(OutputLock&& other) noexcept : fd_(std::exchange(other.fd_, -1)) {}

OutputLock& OutputLock::operator=(OutputLock&& other) noexcept {
  if (this != &other) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = std::exchange(other.fd_, -1);
  }
  return *this;
}

OutputLock prepare_output(const OutputPaths& paths, bool resume) {
  std::error_code ec;
  const bool index_exists = fs::exists(paths.index, ec);
  const bool folder_exists = fs::exists(paths.folder, ec);
  if (!resume && (index_exists || folder_exists)) {
    const std::string what = index_exists ? paths.index : paths.folder;
    throw core::FileError(what,
                          "already exists: use --resume to continue that campaign, or "
                          "remove " +
                              paths.index + " and " + paths.folder + " to start over");
  }
  if (index_exists && !is_campaign_index(paths.index)) {
    throw core::FileError(paths.index,
                          "exists and is not a campaign index written by "
                          "`floatsweep campaign`: refusing to overwrite it");
  }
  const fs::path parent = fs::path(paths.index).parent_path();
  if (!parent.empty() && !fs::is_directory(parent, ec))
    throw core::FileError(paths.index, "its folder " + parent.string() + " does not exist");
  if (!fs::create_directory(paths.folder, ec) && ec)
    throw core::FileError(paths.folder, "cannot create the folder: " + ec.message());
  if (!fs::is_directory(paths.folder, ec))
    throw core::FileError(paths.folder, "exists and is not a folder");

  const int fd = ::open(paths.folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0)
    throw core::FileError(paths.folder, std::string("cannot open: ") + std::strerror(errno));
  OutputLock lock(fd);
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    throw core::FileError(paths.folder,
                          "another campaign is writing into it (locked); wait for "
                          "it to end or choose another -o");
  }
  // Only now, holding the lock, are leftover temporary files surely nobody's.
  remove_temp_files(paths.folder, "");
  remove_temp_files(parent.empty() ? fs::path(".") : parent,
                    fs::path(paths.index).filename().string() + ".tmp-");
  return lock;
}

}  // namespace floatsweep::scheduler
