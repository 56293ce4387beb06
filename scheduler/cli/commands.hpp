#pragma once
// The sub-commands of `floatsweep` (../shared/docs/case-format.md, "Command line").

#include <string>

namespace floatsweep::scheduler::cli {

struct RunArgs {
  std::string case_path;
  std::string output_path;
  bool quiet = false;
  bool profile = false;  ///< print a JSON line of timings and memory on stdout
};

int run_command(const RunArgs& args);
int static_command(const std::string& case_path, bool json);
int summary_command(const std::string& results_path, bool json);
int validate_command(const std::string& path);

/// The program's version, "0.1.0".
const char* version();

}  // namespace floatsweep::scheduler::cli
