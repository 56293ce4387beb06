#pragma once
// The Wheeler-stretched kinematics of a WaveField at a fixed list of points that move a
// little from one evaluation to the next (a line's Gauss points, once per time step), from
// products and short polynomials instead of a cosine, a sine and three exponentials per point
// and component (docs/environment.md section 4b).
//
// Per point and component it keeps the horizontal factor H = a e^{-i k s} (s the position
// along the heading) and the depth factors E = c e^{k z'}, Q = c e^{-k (z' + 2h)} (z' the
// stretched height, c = omega / (1 - e^{-2kh}); Q = 0 in deep water), and carries them to the
// next evaluation's s and z' by e^{-i k ds} and e^{+-k dz'}, from their Taylor series cut where
// the remainder is below 2^-54 (a step of k |ds| or k |dz'| above 1/8 is computed afresh). The
// time factor T = e^{i (omega t + phase)} is shared by the points and turned by e^{i omega dt}.
// Then H T = a e^{i theta} and
//   eta = sum Re(H T),  u_h = sum (E + Q) Re(H T),  w = -sum (E - Q) Im(H T),
//   du_h/dt = -sum omega (E + Q) Im(H T),  dw/dt = -sum omega (E - Q) Re(H T),
// the sums of wave_kinematics.hpp. Every state is recomputed exactly each kResyncEvaluations
// evaluations, which bounds the round-off the products accumulate.
//
// The elevation sums every component. The velocity and acceleration leave out, at each point,
// the components negligible at its z': each left out is at most kTolerance / N of the sea's
// sum a_j omega_j (velocity) and of sum a_j omega_j^2 (acceleration), N components. So,
// against WaveField::kinematics at the same points and times, a velocity differs by at most
// kTolerance sum a_j omega_j in each axis, an acceleration by kTolerance sum a_j omega_j^2,
// plus round-off; the elevation behind z' by round-off only.

#include <span>
#include <vector>

#include "engine/core/types.hpp"
#include "engine/environment/wave_kinematics.hpp"

namespace floatsweep::engine::environment {

class WavePoints {
 public:
  /// What a left-out component may contribute, relative to the sea's sum a_j omega_j
  /// (velocity) and sum a_j omega_j^2 (acceleration), all left-out components together (-).
  static constexpr double kTolerance = 1e-10;
  /// Evaluations between two exact recomputations of a point's state.
  static constexpr int kResyncEvaluations = 1024;

  /// The kinematics of `field` (copied: the object does not refer to it afterwards).
  explicit WavePoints(const WaveField& field);

  /// Kinematics at points_m[i] (global, m) at t_s, as field.kinematics(x, y, z, t_s) to the
  /// tolerance above: out.size() == points_m.size(). A call with another number of points
  /// than the last starts afresh; any positions and times are allowed, the state only makes
  /// small moves and regular time steps cheap.
  void evaluate(std::span<const core::Vec3> points_m, double t_s, std::span<Kinematics> out);

  /// Components evaluated for the velocity at stretched height z_m (m, -h <= z <= 0): a prefix
  /// of the components sorted by wavenumber (the rest are negligible there).
  int components_needed(double z_m) const;

  /// Points are evaluated kLanes at a time, each lane with the same arithmetic whatever the
  /// vector width the processor offers (AVX2 and AVX-512 give the same bits).
  static constexpr int kLanes = 8;

 private:
  struct Batch {
    double s_m[kLanes] = {};   ///< where H was last carried to (along the heading), m
    double zs_m[kLanes] = {};  ///< where E was last carried to (stretched height), m
    int depth_count = 0;       ///< components with a valid E (a prefix)
    int image_count = 0;       ///< components with a valid Q (a prefix, <= depth_count)
    int needed[kLanes] = {};   ///< components_needed at the last z'
    bool phase_valid = false;
    int age = 0;  ///< evaluations since the last exact recomputation
  };

  void update_time(double t_s);
  /// Marks the batch's states for an exact recomputation at its next evaluation.
  static void forget(Batch& bt);
  /// Points [first, first + count) of the call, count <= kLanes, as batch b.
  void evaluate_batch(int b, const core::Vec3* points_m, int count, Kinematics* out);
  /// H of lane `lane` of batch b at s_m, exactly.
  void exact_phase(int b, int lane, double s_m);
  /// E of lane `lane` of batch b for components [from, to) at zs_m, exactly.
  void exact_depth(int b, int lane, int from, int to, double zs_m);
  /// Q of lane `lane` of batch b for components [from, to) at zs_m, exactly.
  void exact_image(int b, int lane, int from, int to, double zs_m);
  double* phase_re(int b) { return state_.data() + static_cast<std::size_t>(b) * batch_stride_; }
  double* phase_im(int b) { return phase_re(b) + n_ * kLanes; }
  double* depth(int b) { return phase_re(b) + 2 * n_ * kLanes; }
  double* image(int b) { return phase_re(b) + 3 * n_ * kLanes; }

  // the components, sorted by wavenumber
  int n_ = 0;
  std::vector<double> k_, omega_, amplitude_, phase_;
  std::vector<double> depth_scale_;  ///< omega / (1 - e^{-2kh}), the factor E and Q carry
  /// suffix minimum of the heights at or below which each component is negligible, m:
  /// needed_[J] = min over j >= J (+infinity at J = n)
  std::vector<double> needed_;
  double depth_m_ = 1.0, cos_heading_ = 1.0, sin_heading_ = 0.0;
  double k_max_ = 0.0, omega_max_ = 0.0;
  bool deep_ = false;

  // the time factor T at t_, its step dt_ and e^{i omega dt_}
  std::vector<double> t_re_, t_im_, r_re_, r_im_;
  double t_s_ = 0.0, dt_s_ = 0.0;
  bool time_valid_ = false;
  int time_age_ = 0;

  std::vector<Batch> batches_;
  std::vector<double> state_;  ///< per batch: H re, H im, E, Q, each [component][lane]
  std::size_t batch_stride_ = 0;
  std::size_t points_ = 0;
};

}  // namespace floatsweep::engine::environment
