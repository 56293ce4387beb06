#pragma once
// Progress of a long run on stderr: simulated time, real-time factor and ETA. Silent for
// runs shorter than a couple of seconds; one line every few seconds when stderr is not a
// terminal (CI logs), an updating line when it is.

#include <chrono>
#include <string>

namespace floatsweep::scheduler::cli {

/// Wall time (s) before the first progress line, on a terminal or in a log alike.
inline constexpr double kFirstLineS = 2.0;

class ProgressMeter {
 public:
  explicit ProgressMeter(std::string label, bool quiet);
  ~ProgressMeter();
  void update(double t_s, double t_end_s);

 private:
  std::string label_;
  bool quiet_;
  bool tty_;
  bool printed_ = false;
  std::chrono::steady_clock::time_point start_, last_;
};

}  // namespace floatsweep::scheduler::cli
