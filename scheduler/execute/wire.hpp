#pragma once
// Byte encodings of a CaseTask (master to worker) and of a case's results (worker to
// master) for MPI messages. Doubles travel as their 8 bytes, so a case run on a worker is
// bit-identical to the same case run on the master. Both ends are the same binary.

#include <string>

#include "engine/core/results.hpp"
#include "scheduler/execute/case_task.hpp"

namespace floatsweep::scheduler::wire {

std::string encode(const CaseTask& task);
std::string encode(const core::CaseResults& results);

/// Throw std::runtime_error on a truncated or malformed message.
CaseTask decode_task(const std::string& bytes);
core::CaseResults decode_results(const std::string& bytes);

}  // namespace floatsweep::scheduler::wire
