#include "engine/analysis/statics.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "engine/core/errors.hpp"
#include "engine/solve/linear_solver.hpp"
#include "engine/time/generalized_alpha.hpp"

namespace floatsweep::engine::analysis {
namespace {

// A row of K smaller than this fraction of the largest diagonal of its kind carries no
// restoring at all (exact zeros in practice).
constexpr double kNeutralRow = 1e-14;
// A Newton increment this small against the coordinates' magnitudes is round-off; accepted
// as converged only with a residual already below kRoundOffResidual (never far from
// equilibrium).
constexpr double kRoundOffStep = 1e-13;
constexpr double kRoundOffResidual = 1e-6;

struct Evaluation {
  system::Assembly assembly;
  double residual = 0.0;
  int worst = 0;
};

void evaluate(const build::System& sys, const core::VecX& q, const std::vector<bool>& held,
              bool tangent, Evaluation& e) {
  const core::VecX zero = core::VecX::Zero(sys.size());
  e.assembly.reset(tangent);
  sys.assemble({q, zero, zero, 0.0, 0.0, true}, e.assembly);
  e.residual = time::scaled_residual(e.assembly, held, &e.worst);
}

}  // namespace

StaticResult solve_statics(const build::System& sys, const core::VecX& q_start,
                           StaticOptions options) {
  StaticResult out;
  core::VecX q = q_start;
  std::vector<bool> held = sys.fixed();
  for (const int i : options.hold) held.at(static_cast<std::size_t>(i)) = true;
  Evaluation e{sys.make_assembly()};
  evaluate(sys, q, held, true, e);

  // Neutral body coordinates: nothing restores them at the start (a line coordinate always
  // has its element's terms).
  const solve::ArrowMatrix& k = e.assembly.K;
  double kmax = k.body.size() > 0 ? k.body.cwiseAbs().maxCoeff() : 0.0;
  for (const auto& blk : k.blocks) {
    if (blk.lower_coupling.size() == 0) continue;
    kmax = std::max(
        {kmax, blk.lower_coupling.cwiseAbs().maxCoeff(), blk.upper_coupling.cwiseAbs().maxCoeff()});
  }
  for (int i = 0; i < k.body_size(); ++i) {
    if (held[static_cast<std::size_t>(i)]) continue;
    double row = std::max(k.body.row(i).cwiseAbs().maxCoeff(), k.body.col(i).cwiseAbs().maxCoeff());
    for (const auto& blk : k.blocks) {
      row = std::max({row, blk.lower_coupling.col(i).cwiseAbs().maxCoeff(),
                      blk.upper_coupling.row(i).cwiseAbs().maxCoeff()});
    }
    if (row <= kNeutralRow * kmax) {
      if (std::abs(e.assembly.residual(i)) > options.tolerance * (e.assembly.scale(i) + 1.0)) {
        std::ostringstream d;
        d << "a mean load of " << -e.assembly.residual(i)
          << " (N or N m) with nothing to restore it: the body drifts away; add stiffness or a "
             "mooring, or fix the DOF";
        throw core::NumericalError(0.0, sys.dof_name(i), d.str());
      }
      held[static_cast<std::size_t>(i)] = true;
      out.neutral.push_back(sys.dof_name(i));
    }
  }
  evaluate(sys, q, held, true, e);

  solve::LinearSolver solver(options.solver);
  for (int it = 0; it < options.max_iterations; ++it) {
    if (e.residual <= options.tolerance) {
      out.q = q;
      out.iterations = it;
      out.scaled_residual = e.residual;
      return out;
    }
    if (auto bad = solver.factor(e.assembly.K, held)) {
      throw core::NumericalError(0.0, sys.dof_name(*bad),
                                 "static equilibrium: the stiffness matrix is singular here "
                                 "(no restoring in this coordinate)");
    }
    const core::VecX dq = solver.solve(e.assembly.residual);
    // A full Newton increment at the round-off of the coordinates cannot improve the residual
    // further: the equilibrium is found as well as double precision allows (stiff lines on
    // bodies reach ~1e-9 this way, above the 1e-10 tolerance).
    const double relative = time::relative_increment(dq, sys.magnitudes(), q);
    if (relative < kRoundOffStep && e.residual < kRoundOffResidual) {
      out.q = q;
      out.iterations = it;
      out.scaled_residual = e.residual;
      return out;
    }
    // Backtracking line search on the scaled residual: far from equilibrium (a slack hawser,
    // large yaw) a full step can overshoot.
    const double r0 = e.residual;
    double step = 1.0;
    core::VecX trial = q - dq;
    evaluate(sys, trial, held, true, e);
    for (int ls = 0; ls < 12 && !(e.residual < r0); ++ls) {
      step *= 0.5;
      trial = q - step * dq;
      evaluate(sys, trial, held, true, e);
    }
    q = trial;
    if (!std::isfinite(e.residual)) {
      throw core::NumericalError(0.0, sys.dof_name(e.worst), "static equilibrium: not finite");
    }
  }
  std::ostringstream d;
  d << "static equilibrium: Newton did not converge in " << options.max_iterations
    << " iterations (scaled residual " << e.residual << ")";
  throw core::NumericalError(0.0, sys.dof_name(e.worst), d.str());
}

}  // namespace floatsweep::engine::analysis
