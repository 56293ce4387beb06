#include <iostream>

#include "engine/system/system.hpp"
#include "io/case_reader.hpp"
#include "scheduler/cli/commands.hpp"
#include "scheduler/cli/exit_codes.hpp"

namespace floatsweep::scheduler::cli {

int validate_command(const std::string& path) {
  const model::Case c = io::read_case(path);
  // Also refuse what this version cannot run, so that `validate` never passes a case `run`
  // would reject.
  const auto sys = engine::system::build_system(c);
  std::cout << path << ": ok (" << c.bodies.size() << " bodies, " << c.connections.size()
            << " connections, " << c.lines.size() << " lines, " << sys.size() << " unknowns)\n";
  return kOk;
}

}  // namespace floatsweep::scheduler::cli
