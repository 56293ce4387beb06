#include "scheduler/cli/run_output.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

#include "engine/core/errors.hpp"
#include "io/campaign_index.hpp"
#include "io/results_format.hpp"
#include "scheduler/cli/exit_codes.hpp"

namespace floatsweep::scheduler::cli {
namespace fs = std::filesystem;

namespace {

OutputProblem refuse(const std::string& path, const std::string& why) {
  return {kBadInput, path + ": " + why};
}

OutputProblem unwritable(const std::string& path, const std::string& why) {
  return {kOutputError, path + ": the results cannot be written there: " + why};
}

bool is_results_file(const std::string& path) {
  try {
    io::open_results_file(path);
    return true;
  } catch (const core::FileError&) {
    return false;
  }
}

// Creates and removes the writer's own temporary name beside the output: the one test that
// answers for permissions, read-only mounts and pseudo file systems such as /proc alike.
std::optional<std::string> cannot_create_beside(const std::string& output_path) {
  const std::string probe = output_path + ".tmp-" + std::to_string(::getpid());
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0) {
    const fs::path folder = fs::path(output_path).parent_path();
    return "no file can be created in " + (folder.empty() ? std::string(".") : folder.string()) +
           " (" + std::strerror(errno) + ")";
  }
  ::close(fd);
  ::unlink(probe.c_str());
  return std::nullopt;
}

}  // namespace

std::optional<OutputProblem> check_run_output(const std::string& case_path,
                                              const std::string& output_path, bool overwrite) {
  if (output_path.empty()) return unwritable("''", "the file name is empty");
  std::error_code ec;
  const fs::path out(output_path);
  const fs::path folder = out.parent_path().empty() ? fs::path(".") : out.parent_path();
  if (!fs::exists(folder, ec))
    return unwritable(output_path, "its folder " + folder.string() + " does not exist");
  if (!fs::is_directory(folder, ec))
    return unwritable(output_path, folder.string() + " is not a folder");

  if (fs::exists(out, ec)) {
    if (fs::equivalent(out, case_path, ec))
      return refuse(output_path, "is the case file itself: choose another -o");
    if (fs::is_directory(out, ec)) return refuse(output_path, "is a folder: choose a file name");
    if (io::is_campaign_index(output_path))
      return refuse(output_path,
                    "is the index of a campaign (floatsweep campaign): refusing to overwrite "
                    "it; choose another -o");
    if (!is_results_file(output_path))
      return refuse(output_path,
                    "exists and is not a FloatSweep results file: refusing to overwrite it");
    if (!overwrite)
      return refuse(output_path,
                    "already holds the results of an earlier run: pass --overwrite to replace "
                    "them, or choose another -o");
  }
  if (auto why = cannot_create_beside(output_path)) return unwritable(output_path, *why);
  return std::nullopt;
}

}  // namespace floatsweep::scheduler::cli
