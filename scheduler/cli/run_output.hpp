#pragma once
// The results file of `floatsweep run`, checked before anything is computed: that it can be
// written, and that writing it destroys nothing but an earlier run's results the user agreed
// to replace (docs/usage.md, "The results file of a run").

#include <optional>
#include <string>

namespace floatsweep::scheduler::cli {

struct OutputProblem {
  int exit_code;        ///< kBadInput for a refusal, kOutputError when it cannot be written
  std::string message;  ///< plain words, naming the path
};

/// Why `output_path` may not receive the results of `case_path` (nothing when it may):
/// empty; the case file itself; an existing folder, campaign index or file that is not a
/// FloatSweep results file; an earlier results file unless `overwrite`; a folder that does
/// not exist, is not a folder or where no file can be created.
std::optional<OutputProblem> check_run_output(const std::string& case_path,
                                              const std::string& output_path, bool overwrite);

}  // namespace floatsweep::scheduler::cli
