#pragma once
// Progress of a long run on stderr: simulated time, real-time factor and ETA. Silent for
// runs shorter than a couple of seconds; one line every few seconds when stderr is not a
// terminal (CI logs), an updating line when it is.

#include <chrono>
#include <string>

namespace floatsweep::scheduler::cli {

/// Wall time (s) before the first progress line, on a terminal or in a log alike.
inline constexpr double kFirstLineS = 2.0;

/// The pacing both meters share: whether a line is due now, and the line's start and end.
class PacedLine {
 protected:
  explicit PacedLine(bool quiet);
  ~PacedLine();
  /// Seconds since the start when a line is due (finished: the last line), else a negative.
  double due(bool finished);
  const char* start() const { return tty_ ? "\r" : ""; }
  const char* end() const { return tty_ ? "   " : "\n"; }

 private:
  bool quiet_;
  bool tty_;
  bool printed_ = false;
  std::chrono::steady_clock::time_point start_, last_;
};

class ProgressMeter : PacedLine {
 public:
  explicit ProgressMeter(std::string label, bool quiet);
  void update(double t_s, double t_end_s);

 private:
  std::string label_;
};

/// Progress of a count of like tasks (the frequencies of `hydro solve`): a bar, done / total
/// and the ETA from the mean time per task.
class CountMeter : PacedLine {
 public:
  CountMeter(std::string label, std::string unit, bool quiet);
  void update(int done, int total);

 private:
  std::string label_, unit_;
};

}  // namespace floatsweep::scheduler::cli
