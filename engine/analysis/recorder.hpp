#pragma once
// Records the output channels of a run at the output interval: each body's motion
// (x y z in m, roll pitch yaw in rad), each turret's turntable yaw and bearing (rad, N m),
// each line's end tensions lambda |r'| (N) and each connection's tension (N).

#include <optional>
#include <vector>

#include "engine/build/system.hpp"
#include "engine/core/results.hpp"
#include "engine/environment/wave_kinematics.hpp"

namespace floatsweep::engine::analysis {

class Recorder {
 public:
  explicit Recorder(const build::System& sys);
  /// Also records the wave elevation (m) at the global origin: `environment/wave_elevation`.
  void record_wave_elevation(environment::WaveField field) { waves_ = std::move(field); }
  void record(double t_s, const core::VecX& q, const core::VecX& v);
  std::size_t samples() const { return time_s_.size(); }
  const std::vector<double>& time_s() const { return time_s_; }

  /// The datasets of the contract's layout (bodies/<b>/motion, bodies/<b>/turret,
  /// lines/<l>/tension_a and tension_b, connections/<c>/tension).
  std::vector<core::Dataset> datasets() const;

 private:
  const build::System& sys_;
  std::vector<double> time_s_;
  std::vector<std::vector<double>> motion_;  ///< per body, nt x 6 row-major
  /// per turret, nt x 3: turntable yaw (rad), bearing angle (rad), bearing moment (N m)
  std::vector<std::vector<double>> turret_;
  std::vector<std::vector<double>> tension_;          ///< per spring, nt
  std::vector<std::vector<double>> line_a_, line_b_;  ///< per line, nt: end tensions
  /// per line, nt: the rotational end springs' moments (empty for an end without one), N m
  std::vector<std::vector<double>> moment_a_, moment_b_;
  std::vector<std::vector<double>> node_t_;  ///< per line, nt x its output nodes: tensions
  std::vector<std::vector<double>> shape_;   ///< per line, nt x 3 (N_E + 1): node positions
  std::optional<environment::WaveField> waves_;
  std::vector<double> elevation_;  ///< m, at (0, 0)
};

}  // namespace floatsweep::engine::analysis
