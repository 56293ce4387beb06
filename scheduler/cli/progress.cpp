#include "scheduler/cli/progress.hpp"

#include <unistd.h>

#include <cstdio>

namespace floatsweep::scheduler::cli {

ProgressMeter::ProgressMeter(std::string label, bool quiet)
    : label_(std::move(label)),
      quiet_(quiet),
      tty_(isatty(STDERR_FILENO) != 0),
      start_(std::chrono::steady_clock::now()),
      last_(start_) {}

ProgressMeter::~ProgressMeter() {
  if (printed_ && tty_) std::fputc('\n', stderr);
}

void ProgressMeter::update(double t_s, double t_end_s) {
  if (quiet_) return;
  const auto now = std::chrono::steady_clock::now();
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double since = std::chrono::duration<double>(now - last_).count();
  const bool done = t_s >= t_end_s;
  // the first line after kFirstLineS, then one per interval, and the last when done
  if (elapsed < kFirstLineS || (printed_ && since < (tty_ ? 0.5 : 5.0) && !done)) return;
  last_ = now;
  printed_ = true;
  const double rtf = elapsed > 0.0 ? t_s / elapsed : 0.0;
  const double eta = rtf > 0.0 ? (t_end_s - t_s) / rtf : 0.0;
  std::fprintf(stderr, "%s%s: t = %.1f / %.1f s, %.0fx real time, ETA %.0f s%s", tty_ ? "\r" : "",
               label_.c_str(), t_s, t_end_s, rtf, eta, tty_ ? "   " : "\n");
  std::fflush(stderr);
}

}  // namespace floatsweep::scheduler::cli
