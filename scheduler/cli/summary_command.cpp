#include <iostream>

#include "io/results_reader.hpp"
#include "io/summary_format.hpp"
#include "scheduler/cli/commands.hpp"
#include "scheduler/cli/exit_codes.hpp"

namespace floatsweep::scheduler::cli {

int summary_command(const std::string& results_path, bool json) {
  const auto cases = io::read_summaries(results_path);
  std::cout << (json ? io::format_summary_json(cases) : io::format_summary_table(cases));
  if (json) std::cout << '\n';
  return kOk;
}

}  // namespace floatsweep::scheduler::cli
