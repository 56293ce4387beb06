#pragma once
// A spring (with an optional damper) along the straight line between two points, each on a
// body or fixed in space: tension T = k (L - L0) + c dL/dt (N), acting along the line, pulling
// the ends together when positive. A tension-only spring (a hawser) carries nothing while
// L < L0 and never pushes: T = max(T, 0).

#include <optional>
#include <string>

#include "engine/model/model.hpp"
#include "engine/system/component.hpp"

namespace floatsweep::engine::connections {

/// One end: a body point (body index into the system's bodies, its coordinate offset) or a
/// fixed global point.
struct SpringEnd {
  std::optional<int> offset;  ///< first coordinate of the body; empty for a fixed point
  core::Vec3 point_m;         ///< body axes on a body, global for a fixed point
};

class Spring : public system::Component {
 public:
  Spring(const model::Connection& spec, SpringEnd a, SpringEnd b);

  const std::string& name() const override { return name_; }
  void assemble(const system::State& s, system::Assembly& out) const override;

  /// Tension (N) in the state (q, v).
  double tension(const core::VecX& q, const core::VecX& v) const;

 private:
  struct EndKinematics {
    core::Vec3 r;     ///< global position, m
    core::Vec3 rdot;  ///< global velocity, m/s
    core::Mat36 g;    ///< d r / d q_body (zero for a fixed point)
  };
  EndKinematics end(const SpringEnd& e, const core::VecX& q, const core::VecX& v) const;

  std::string name_;
  SpringEnd a_, b_;
  double k_n_m_, l0_m_, c_n_s_m_;
  bool tension_only_;
};

}  // namespace floatsweep::engine::connections
