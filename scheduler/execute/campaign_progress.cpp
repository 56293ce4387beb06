#include "scheduler/execute/campaign_progress.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>

namespace floatsweep::scheduler {
namespace {

std::string duration_text(double s) {
  const long t = std::lround(s);
  char buffer[48];
  if (t < 60)
    std::snprintf(buffer, sizeof buffer, "%ld s", t);
  else if (t < 3600)
    std::snprintf(buffer, sizeof buffer, "%ld min %02ld s", t / 60, t % 60);
  else
    std::snprintf(buffer, sizeof buffer, "%ld h %02ld min", t / 3600, (t / 60) % 60);
  return buffer;
}

}  // namespace

CampaignProgress::CampaignProgress(std::string label, bool quiet)
    : label_(std::move(label)),
      quiet_(quiet),
      tty_(isatty(STDERR_FILENO) != 0),
      start_(std::chrono::steady_clock::now()),
      last_(start_) {}

std::string CampaignProgress::line(const CampaignCounts& c, double elapsed_s) const {
  std::string eta = "ETA -";
  // The rate in estimated cost per second, from this run's cases only.
  if (c.cost_done > 0.0 && c.finished < c.total)
    eta = "ETA " + duration_text(elapsed_s * c.cost_left / c.cost_done);
  char buffer[256];
  std::snprintf(buffer, sizeof buffer,
                "%s: %zu/%zu cases finished, %zu failed, %zu running, %s, %s", label_.c_str(),
                c.finished, c.total, c.failed, c.running, duration_text(elapsed_s).c_str(),
                c.finished < c.total ? eta.c_str() : "done");
  return buffer;
}

void CampaignProgress::update(const CampaignCounts& counts) {
  if (quiet_) return;
  const auto now = std::chrono::steady_clock::now();
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double since = std::chrono::duration<double>(now - last_).count();
  if (since < (tty_ ? 0.5 : 5.0)) return;
  last_ = now;
  printed_ = true;
  std::fprintf(stderr, tty_ ? "\r%s   " : "%s\n", line(counts, elapsed).c_str());
  std::fflush(stderr);
}

void CampaignProgress::finish(const CampaignCounts& counts) {
  if (quiet_) return;
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  std::fprintf(stderr, tty_ && printed_ ? "\r%s   \n" : "%s\n", line(counts, elapsed).c_str());
  std::fflush(stderr);
}

}  // namespace floatsweep::scheduler
