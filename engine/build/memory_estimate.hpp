#pragma once
// What a case will need of the machine, estimated from its sizes before anything is
// allocated: memory for the lines, the wave components and the record of the results
// (docs/usage.md, "Size of a run"). A case that cannot fit is refused at the key that makes
// it large, instead of ending in std::bad_alloc after minutes.

#include <string>

#include "engine/core/errors.hpp"
#include "engine/model/model.hpp"

namespace floatsweep::engine::build {

/// Bytes per unit, measured on a Release build (docs/validation.md, "Size of a run") and
/// rounded up: a line element in a run (its unknowns, the Newton matrix's band and its
/// factor, the element's state), a wave component alone, a wave component at one line
/// element (its Gauss points' factors in environment::WavePoints), a recorded value (the
/// recorder's vector, the dataset copy, the statistics' work arrays).
inline constexpr double kBytesPerLineElement = 40e3;
inline constexpr double kBytesPerWaveComponent = 512.0;
inline constexpr double kBytesPerWaveComponentElement = 160.0;
inline constexpr double kBytesPerRecordedValue = 24.0;

struct MemoryEstimate {
  double lines_bytes = 0.0;
  double waves_bytes = 0.0;
  double results_bytes = 0.0;
  double results_file_bytes = 0.0;  ///< the record as written (8 bytes a value)
  double steps = 0.0;               ///< time steps of a decay or dynamic analysis
  double total_bytes() const { return lines_bytes + waves_bytes + results_bytes; }
  /// The key whose value makes the largest part, and where it is.
  core::SourceLocation largest;
  std::string largest_what;  ///< "the lines' elements", ...
};

MemoryEstimate estimate_memory(const model::Case& c);

/// The memory a run may use (bytes): the machine's physical memory, or less under a limit
/// on the address space (ulimit -v).
double usable_memory_bytes();

/// Throws core::InputError at MemoryEstimate::largest when the estimate exceeds
/// `available_bytes`.
void check_memory(const model::Case& c, double available_bytes = usable_memory_bytes());

}  // namespace floatsweep::engine::build
