#pragma once
// Progress of a campaign on stderr: cases done, failed and running, elapsed time and ETA.
// An updating line on a terminal; one line every few seconds otherwise (batch logs).

#include <chrono>
#include <cstddef>
#include <string>

namespace floatsweep::scheduler {

struct CampaignCounts {
  std::size_t total = 0;     ///< cases in the campaign
  std::size_t finished = 0;  ///< done or failed, including those found on resume
  std::size_t failed = 0;
  std::size_t running = 0;
  double cost_done = 0.0;  ///< estimated cost finished in this run (ETA), estimate_cost units
  double cost_left = 0.0;  ///< estimated cost of the cases not finished
};

class CampaignProgress {
 public:
  CampaignProgress(std::string label, bool quiet);
  /// Prints if a line is due.
  void update(const CampaignCounts& counts);
  /// The closing line (always, unless quiet).
  void finish(const CampaignCounts& counts);

 private:
  std::string line(const CampaignCounts& counts, double elapsed_s) const;
  std::string label_;
  bool quiet_, tty_;
  bool printed_ = false;
  std::chrono::steady_clock::time_point start_, last_;
};

}  // namespace floatsweep::scheduler
