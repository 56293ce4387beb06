#include "scheduler/cli/progress.hpp"

#include <unistd.h>

#include <cstdio>
#include <string>

namespace floatsweep::scheduler::cli {

PacedLine::PacedLine(bool quiet)
    : quiet_(quiet),
      tty_(isatty(STDERR_FILENO) != 0),
      start_(std::chrono::steady_clock::now()),
      last_(start_) {}

PacedLine::~PacedLine() {
  if (printed_ && tty_) std::fputc('\n', stderr);
}

double PacedLine::due(bool finished) {
  if (quiet_) return -1.0;
  const auto now = std::chrono::steady_clock::now();
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double since = std::chrono::duration<double>(now - last_).count();
  // the first line after kFirstLineS, then one per interval, and the last when finished
  if (elapsed < kFirstLineS || (printed_ && since < (tty_ ? 0.5 : 5.0) && !finished)) return -1.0;
  last_ = now;
  printed_ = true;
  return elapsed;
}

ProgressMeter::ProgressMeter(std::string label, bool quiet)
    : PacedLine(quiet), label_(std::move(label)) {}

void ProgressMeter::update(double t_s, double t_end_s) {
  const double elapsed = due(t_s >= t_end_s);
  if (elapsed < 0.0) return;
  const double rtf = elapsed > 0.0 ? t_s / elapsed : 0.0;
  const double eta = rtf > 0.0 ? (t_end_s - t_s) / rtf : 0.0;
  std::fprintf(stderr, "%s%s: t = %.1f / %.1f s, %.0fx real time, ETA %.0f s%s", start(),
               label_.c_str(), t_s, t_end_s, rtf, eta, end());
  std::fflush(stderr);
}

CountMeter::CountMeter(std::string label, std::string unit, bool quiet)
    : PacedLine(quiet), label_(std::move(label)), unit_(std::move(unit)) {}

void CountMeter::update(int done, int total) {
  const double elapsed = due(done >= total);
  if (elapsed < 0.0) return;
  const double eta = done > 0 ? elapsed / done * (total - done) : 0.0;
  const int width = 24, filled = total > 0 ? width * done / total : width;
  std::fprintf(stderr, "%s%s: [%s%s] %d / %d %s, %.0f s, ETA %.0f s%s", start(), label_.c_str(),
               std::string(static_cast<std::size_t>(filled), '#').c_str(),
               std::string(static_cast<std::size_t>(width - filled), '.').c_str(), done, total,
               unit_.c_str(), elapsed, eta, end());
  std::fflush(stderr);
}

}  // namespace floatsweep::scheduler::cli
