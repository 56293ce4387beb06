#pragma once
// Exit codes of the command line, and the one place where typed errors become messages.

#include <functional>

namespace floatsweep::scheduler::cli {

enum ExitCode : int {
  kOk = 0,
  kAnalysisFailed = 1,  ///< a numerical failure; results up to it kept and marked failed
  kBadInput = 2,        ///< bad input: located message, nothing written
  kOutputError = 3,     ///< results could not be written
  kInternalError = 4,   ///< a bug: please report it
};

/// Runs a command, turning any error it throws into a one-line message on stderr
/// (`floatsweep: error: ...`) and its exit code.
int guarded(const std::function<int()>& command);

}  // namespace floatsweep::scheduler::cli
