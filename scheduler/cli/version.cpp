#include "scheduler/cli/commands.hpp"

namespace floatsweep::scheduler::cli {

const char* version() {
  return FLOATSWEEP_VERSION;
}

}  // namespace floatsweep::scheduler::cli
