#include "scheduler/cli/exit_codes.hpp"

#include <iostream>

#include "engine/core/errors.hpp"

namespace floatsweep::scheduler::cli {

int guarded(const std::function<int()>& command) {
  try {
    return command();
  } catch (const core::InputError& e) {
    std::cerr << "floatsweep: error: " << e.what() << '\n';
    return kBadInput;
  } catch (const core::FileError& e) {
    std::cerr << "floatsweep: error: " << e.what() << '\n';
    return kBadInput;
  } catch (const core::NumericalError& e) {
    std::cerr << "floatsweep: error: " << e.what() << '\n';
    return kAnalysisFailed;
  } catch (const std::exception& e) {
    std::cerr << "floatsweep: internal error: " << e.what() << '\n';
    return kInternalError;
  }
}

}  // namespace floatsweep::scheduler::cli
