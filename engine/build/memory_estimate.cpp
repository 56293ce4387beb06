#include "engine/build/memory_estimate.hpp"

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace floatsweep::engine::build {
namespace {

std::string gib(double bytes) {
  char buffer[48];
  std::snprintf(buffer, sizeof buffer, "%.3g GiB", bytes / (1024.0 * 1024.0 * 1024.0));
  return buffer;
}

// Values recorded per output sample (recorder.cpp): time, the wave elevation, six per body
// (and three per turret), one per spring, per line its two end tensions, two more (the
// utilisations or end moments, counted whether or not the case has them) and the chosen
// nodes, three per node for a line's shape.
double values_per_sample(const model::Case& c) {
  double values = 1.0 + (c.environment.waves.spectrum != model::WaveSpectrum::none ? 1.0 : 0.0);
  for (const auto& b : c.bodies) values += b.turret ? 9.0 : 6.0;  // a turret's yaw, angle, moment
  values += static_cast<double>(c.connections.size());
  for (const auto& line : c.lines) {
    double elements = 0.0;
    for (const auto& s : line.segments) elements += s.elements;
    values += 4.0 + static_cast<double>(line.output_nodes.size());
    if (line.output_shape) values += 3.0 * (elements + 1.0);
  }
  return values;
}

}  // namespace

MemoryEstimate estimate_memory(const model::Case& c) {
  MemoryEstimate m;
  double elements = 0.0, largest_segment = -1.0;
  core::SourceLocation segment_where;
  for (const auto& line : c.lines)
    for (const auto& s : line.segments) {
      elements += s.elements;
      if (s.elements > largest_segment) {
        largest_segment = s.elements;
        segment_where = s.elements_where;
      }
    }
  m.lines_bytes = kBytesPerLineElement * elements;
  const auto& w = c.environment.waves;
  const bool random_sea = w.spectrum == model::WaveSpectrum::jonswap ||
                          w.spectrum == model::WaveSpectrum::pierson_moskowitz;
  if (random_sea) {
    m.waves_bytes = static_cast<double>(w.components) *
                    (kBytesPerWaveComponent + kBytesPerWaveComponentElement * elements);
  }
  if (model::has_time(c.analysis) && c.analysis.time_step_s > 0.0) {
    m.steps = std::floor(c.analysis.duration_s / c.analysis.time_step_s + 0.5);
    const double samples =
        std::floor(c.analysis.duration_s / model::output_interval_s(c.analysis)) + 1.0;
    const double values = samples * values_per_sample(c);
    m.results_bytes = kBytesPerRecordedValue * values;
    m.results_file_bytes = 8.0 * values;
  }
  // the largest part names its key
  m.largest = segment_where;
  m.largest_what = "the lines' elements";
  double largest = m.lines_bytes;
  if (m.waves_bytes > largest) {
    largest = m.waves_bytes;
    m.largest = w.components_where;
    m.largest_what = "the wave components (each evaluated at every line element)";
  }
  if (m.results_bytes > largest) {
    m.largest = c.analysis.duration_where;
    m.largest_what = "the record of the results (duration / output_interval samples)";
  }
  return m;
}

double usable_memory_bytes() {
  const long pages = ::sysconf(_SC_PHYS_PAGES), page = ::sysconf(_SC_PAGESIZE);
  double bytes =
      pages > 0 && page > 0 ? static_cast<double>(pages) * static_cast<double>(page) : 1e300;
  struct rlimit limit {};
  if (::getrlimit(RLIMIT_AS, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY)
    bytes = std::min(bytes, static_cast<double>(limit.rlim_cur));
  return bytes;
}

void check_memory(const model::Case& c, double available_bytes) {
  const MemoryEstimate m = estimate_memory(c);
  if (m.total_bytes() <= available_bytes) return;
  throw core::InputError(
      m.largest,
      "a case that fits in this machine's " + gib(available_bytes) +
          " of memory (docs/usage.md, \"Size of a run\")",
      "about " + gib(m.total_bytes()) + " needed, most of it for " + m.largest_what);
}

}  // namespace floatsweep::engine::build
