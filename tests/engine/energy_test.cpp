// Energy of free, undamped systems. References: conservation of energy, and the trapezoidal
// rule's known behaviour: exact conservation of the quadratic energy of a linear system, and
// for a nonlinear one an energy error bounded over time and falling as h^2.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "engine/bodies/kinematics.hpp"
#include "engine/bodies/rigid_body.hpp"
#include "engine/build/build_system.hpp"
#include "engine/time/generalized_alpha.hpp"
#include "tests/engine/case_text.hpp"

namespace fs = floatsweep;

namespace {

// Total energy (J): kinetic + springs + gravity (weight at the cog, buoyancy m g at the
// reference point) + the linear restoring matrix on q - q0.
double total_energy(const fs::model::Case& c, const fs::engine::build::System& sys,
                    const fs::core::VecX& q, const fs::core::VecX& v) {
  double e = 0.0;
  for (std::size_t i = 0; i < sys.bodies().size(); ++i) {
    const auto* b = sys.bodies()[i];
    const int o = b->offset();
    const fs::core::Vec6 qi = q.segment<6>(o), vi = v.segment<6>(o);
    e += fs::engine::bodies::kinetic_energy(b->mass_matrix(), qi, vi);
    const auto pose = fs::engine::bodies::make_pose(qi);
    e += b->weight_n() * (pose.rot.R * b->cog_m()).z();
    const fs::core::Vec6 dq = qi - b->initial_position();
    e += 0.5 * dq.dot(c.bodies[i].stiffness * dq);
  }
  const fs::core::VecX zero = fs::core::VecX::Zero(q.size());
  for (std::size_t s = 0; s < sys.springs().size(); ++s) {
    const double t = sys.springs()[s]->tension(q, zero);
    e += 0.5 * t * t / c.connections[s].stiffness_n_m;
  }
  return e;
}

// Largest |E(t) - E(0)| over the run, relative to the initial kinetic energy (the potential's
// zero is arbitrary, so E(0) itself is no yardstick).
double energy_drift(const std::string& yaml, const fs::core::VecX& v0, double h, double t_end) {
  const auto c = fs::testing::case_from_yaml(yaml);
  auto sys = fs::engine::build::build_system(c);
  fs::engine::time::StepperOptions opt;
  opt.tolerance = 1e-12;
  opt.max_iterations = 50;
  fs::engine::time::GeneralizedAlpha stepper(sys, opt);
  fs::engine::time::Kinematics s;
  s.q = sys.initial_q();
  s.v = v0;
  s.a = stepper.initial_acceleration(s.q, s.v, 0.0);
  const double e0 = total_energy(c, sys, s.q, s.v);
  const double zero_velocity = total_energy(c, sys, s.q, fs::core::VecX::Zero(s.v.size()));
  const double kinetic0 = e0 - zero_velocity;
  double drift = 0.0;
  const long n = std::lround(t_end / h);
  for (long i = 0; i < n; ++i) {
    stepper.step(s, h);
    drift = std::max(drift, std::abs(total_energy(c, sys, s.q, s.v) - e0) / kinetic0);
  }
  return drift;
}

const char* kLinearChain = R"(floatsweep: 1
name: chain
environment: {water_depth: 100}
bodies:
  - {name: a, mass: 1.0e6, radii_of_gyration: [1, 1, 1], fixed_dofs: [sway, heave, roll, pitch, yaw]}
  - {name: b, mass: 2.0e6, radii_of_gyration: [1, 1, 1], position: [100, 0, 0, 0, 0, 0],
     fixed_dofs: [sway, heave, roll, pitch, yaw]}
  - {name: c, mass: 0.5e6, radii_of_gyration: [1, 1, 1], position: [200, 0, 0, 0, 0, 0],
     fixed_dofs: [sway, heave, roll, pitch, yaw]}
connections:
  - {name: s0, kind: spring, a: {anchor: [-100, 0, 0]}, b: {body: a, point: [0, 0, 0]},
     stiffness: 1.0e5, unstretched_length: 100, tension_only: false}
  - {name: s1, kind: spring, a: {body: a, point: [0, 0, 0]}, b: {body: b, point: [0, 0, 0]},
     stiffness: 3.0e5, unstretched_length: 100, tension_only: false}
  - {name: s2, kind: spring, a: {body: b, point: [0, 0, 0]}, b: {body: c, point: [0, 0, 0]},
     stiffness: 2.0e5, unstretched_length: 100, tension_only: false}
analysis: {type: dynamic, duration: 1, time_step: 0.1}
)";

TEST(Energy, LinearChainIsConservedToRoundOff) {
  fs::core::VecX v0 = fs::core::VecX::Zero(18);
  v0(0) = 1.0;
  v0(6) = -0.5;
  v0(12) = 2.0;
  // Trapezoidal rule on a linear system: the discrete energy is exactly invariant.
  EXPECT_LT(energy_drift(kLinearChain, v0, 0.5, 600.0), 1e-9);
}

// A free body in all six DOFs with its cog off the reference point, three horizontal
// moorings, weight and buoyancy, a restoring matrix; started spinning in yaw (large yaw)
// and rolling. Every force is conservative, so the exact motion keeps its energy.
const char* kSpinningBody = R"(floatsweep: 1
name: spinner
environment: {water_depth: 100}
bodies:
  - name: b
    mass: 1.0e6
    cog: [2.0, -1.0, -3.0]
    inertia: [[4.0e7, 1.0e6, 0], [1.0e6, 5.0e7, 2.0e6], [0, 2.0e6, 6.0e7]]
    stiffness: [0, 0, 3.0e6, 2.0e8, 3.0e8, 0]
    added_mass: [2.0e5, 3.0e5, 5.0e5, 1.0e7, 1.2e7, 4.0e6]
connections:
  - {name: s0, kind: spring, a: {body: b, point: [10, 0, 0]}, b: {anchor: [60, 0, 0]},
     stiffness: 1.0e5, unstretched_length: 45, tension_only: false}
  - {name: s1, kind: spring, a: {body: b, point: [-5, 8.66, 0]}, b: {anchor: [-30, 52, 0]},
     stiffness: 1.0e5, unstretched_length: 45, tension_only: false}
  - {name: s2, kind: spring, a: {body: b, point: [-5, -8.66, 0]}, b: {anchor: [-30, -52, 0]},
     stiffness: 1.0e5, unstretched_length: 45, tension_only: false}
analysis: {type: dynamic, duration: 1, time_step: 0.1}
)";

TEST(Energy, NonlinearSpinningBodyErrorFallsAsStepSquared) {
  fs::core::VecX v0(6);
  v0 << 0.3, -0.2, 0.1, 0.02, -0.015, 0.12;  // m/s and rad/s: about 2 rad of yaw in 20 s
  std::vector<double> drift;
  for (double h : {0.1, 0.05, 0.025}) drift.push_back(energy_drift(kSpinningBody, v0, h, 60.0));
  std::printf("energy drift / initial kinetic energy: h=0.1 %.3e, 0.05 %.3e, 0.025 %.3e\n",
              drift[0], drift[1], drift[2]);
  EXPECT_LT(drift[0], 1e-3);
  for (std::size_t i = 1; i < drift.size(); ++i) {
    EXPECT_NEAR(std::log2(drift[i - 1] / drift[i]), 2.0, 0.3) << drift[i - 1] << " -> " << drift[i];
  }
}

}  // namespace
