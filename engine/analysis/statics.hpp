#pragma once
// Static equilibrium of the whole system under the mean loads: Newton on R(q, 0, 0) = 0 with
// the exact tangent, damped by Deuflhard's error-oriented test of natural monotonicity
// (docs/theory.md section 6); with bodies on lines, the lines are brought to their own
// equilibrium at every trial point of the bodies. Converged when every free row's residual is
// within the tolerance of its yardstick (time::scaled_residual), or within the round-off of the
// coordinates it depends on (|R_i| <= tol s_i + 4 eps sum_j |K_ij| |q_j|: no representable
// state is better). A coordinate with no restoring at all (a free yaw) and no load on it is
// neutral: it stays where the case put it, and the result says so.

#include <string>
#include <vector>

#include "engine/build/system.hpp"
#include "engine/solve/linear_solver.hpp"

namespace floatsweep::engine::analysis {

struct StaticOptions {
  double tolerance = 1e-10;  ///< scaled residual (see time/generalized_alpha.hpp)
  int max_iterations = 200;
  solve::SolverKind solver = solve::SolverKind::arrow;
  /// Coordinates held at their value in q_start besides the system's fixed ones (a decay's
  /// offset coordinate while the rest of the system finds its equilibrium).
  std::vector<int> hold;
};

struct StaticResult {
  core::VecX q;  ///< equilibrium coordinates (m, rad)
  int iterations = 0;
  /// Newton iterations of the lines alone at the bodies' trial points, all together (0 when
  /// nothing is relaxed: no body on lines, or every body coordinate held).
  int line_iterations = 0;
  double scaled_residual = 0.0;
  std::vector<std::string> neutral;  ///< coordinates held because nothing restores them
  /// The scaled residual at the start of each iteration (history.size() == iterations + 1)
  /// and the damping factor of the step taken in each (1: a full Newton step).
  std::vector<double> history, steps;
};

/// Throws core::NumericalError (time 0, the coordinate) when there is no equilibrium: an
/// unbalanced load on a coordinate without restoring, no damped step that brings the system
/// closer, or no convergence.
StaticResult solve_statics(const build::System& sys, const core::VecX& q_start,
                           StaticOptions options = {});

}  // namespace floatsweep::engine::analysis
