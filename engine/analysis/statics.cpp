#include "engine/analysis/statics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "engine/core/errors.hpp"
#include "engine/solve/linear_solver.hpp"
#include "engine/time/generalized_alpha.hpp"

namespace floatsweep::engine::analysis {
namespace {

// A row of K smaller than this fraction of the largest diagonal of its kind carries no
// restoring at all (exact zeros in practice).
constexpr double kNeutralRow = 1e-14;
// The smallest damping factor of a Newton step before the search gives up.
constexpr double kSmallestStep = 1e-8;
// A Newton correction this small against every coordinate's size (System::magnitudes: 1 m
// or 1 rad at least) is below anything physical.
constexpr double kNegligibleStep = 1e-10;
// Round-off of one coordinate, in units of its value: a few roundings of double precision.
constexpr double kCoordinateRoundOff = 4.0 * std::numeric_limits<double>::epsilon();

struct Evaluation {
  system::Assembly assembly;
  double residual = 0.0;  ///< time::scaled_residual
  int worst = 0;
};

void evaluate(const system::System& sys, const core::VecX& q, const std::vector<bool>& held,
              Evaluation& e) {
  const core::VecX zero = core::VecX::Zero(sys.size());
  e.assembly.reset(true);
  sys.assemble({q, zero, zero, 0.0, 0.0, true}, e.assembly);
  e.residual = time::scaled_residual(e.assembly, held, &e.worst);
}

// y += |B| |x| for the band B.
void add_abs_band_product(const solve::BandMatrix& b, const double* x, double* y) {
  const int n = b.size();
  for (int j = 0; j < n; ++j) {
    const double xj = std::abs(x[j]);
    const int first = std::max(0, j - b.upper()), last = std::min(n - 1, j + b.lower());
    for (int i = first; i <= last; ++i) y[i] += std::abs(b(i, j)) * xj;
  }
}

// |K| |q| row by row: how much the residual moves when every coordinate moves by its own
// round-off (times kCoordinateRoundOff). A body 200 m from the origin is known to 3e-14 m;
// through a line's end spring (4e10 N/m for a short hose element) that is 1e-3 N, above
// 1e-10 of the line's tension: no representable state has a smaller residual.
core::VecX round_off_floor(const solve::ArrowMatrix& k, const core::VecX& q) {
  const int nb = k.body_size();
  core::VecX y = core::VecX::Zero(q.size());
  const core::VecX qb = q.head(nb).cwiseAbs();
  y.head(nb) = k.body.cwiseAbs() * qb;
  for (const auto& blk : k.blocks) {
    const int n = blk.band.size();
    const core::VecX ql = q.segment(blk.offset, n).cwiseAbs();
    y.segment(blk.offset, n) += blk.lower_coupling.cwiseAbs() * qb;
    y.head(nb) += blk.upper_coupling.cwiseAbs() * ql;
    add_abs_band_product(blk.band, ql.data(), y.data() + blk.offset);
  }
  return kCoordinateRoundOff * y;
}

// Every free row within the tolerance of its yardstick or within the round-off of the
// coordinates it depends on.
bool at_round_off(const system::Assembly& a, const core::VecX& q, const std::vector<bool>& held,
                  double tolerance) {
  const core::VecX floor = round_off_floor(a.K, q);
  for (int i = 0; i < a.size(); ++i) {
    if (held[static_cast<std::size_t>(i)]) continue;
    if (!(std::abs(a.residual(i)) <= tolerance * a.scale(i) + floor(i))) return false;
  }
  return true;
}

}  // namespace

StaticResult solve_statics(const system::System& sys, const core::VecX& q_start,
                           StaticOptions options) {
  StaticResult out;
  core::VecX q = q_start;
  std::vector<bool> held = sys.fixed();
  Evaluation e{sys.make_assembly()};
  evaluate(sys, q, held, e);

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
  evaluate(sys, q, held, e);

  solve::LinearSolver solver(options.solver);
  const core::VecX& size = sys.magnitudes();
  auto norm = [&](const core::VecX& x) { return x.cwiseQuotient(size).norm(); };
  core::VecX dq, dq_bar, trial;
  Evaluation t{sys.make_assembly()};
  // Deuflhard's error-oriented damping (NLEQ-ERR; Deuflhard 2004, Newton Methods for
  // Nonlinear Problems, section 3.3): a step lambda is accepted when the simplified Newton
  // correction at the trial point, dq_bar = K(q)^-1 R(q - lambda dq), is smaller than the
  // correction dq itself (natural monotonicity). Measured in the coordinates, not in the
  // residual: a line's end spring (1e3 EA / L_e) turns the second-order path of a body point
  // over a Newton step into a residual of 1e5 N and more, which defeats any merit function of
  // the residual (full steps are cut to a tenth iteration after iteration), while it maps
  // back through K^-1 to the millimetres the node is off its point.
  double lambda = 1.0;
  double last_norm = 0.0;  // |dq| of the last iteration
  for (int it = 0; it < options.max_iterations; ++it) {
    out.history.push_back(e.residual);
    if (e.residual <= options.tolerance || at_round_off(e.assembly, q, held, options.tolerance)) {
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
    // the last trial's simplified correction (old K) against the new one predicts the step
    // the nonlinearity allows (Deuflhard's mu_k)
    const bool have_bar = it > 0;
    const core::VecX dq_bar_last = have_bar ? dq_bar : core::VecX();
    dq = solver.solve(e.assembly.residual);
    const double dq_norm = norm(dq);
    if (have_bar) {
      const double gap = norm(dq_bar_last - dq);
      const double mu = gap > 0 ? last_norm * norm(dq_bar_last) / (gap * dq_norm) * lambda : 1.0;
      lambda = std::min(1.0, mu);
    }
    lambda = std::max(lambda, kSmallestStep);
    // A correction below kNegligibleStep of every coordinate's size is at the level of the
    // round-off of the residual: its simplified correction is noise of the same size, and
    // no test of monotonicity can judge it. It is taken whole.
    const bool negligible = (dq.cwiseAbs().array() / size.array()).maxCoeff() <= kNegligibleStep;
    if (negligible) lambda = 1.0;
    for (;;) {
      trial = q - lambda * dq;
      evaluate(sys, trial, held, t);
      double theta = std::numeric_limits<double>::infinity(), mu = 0.0;
      if (std::isfinite(t.residual)) {
        dq_bar = solver.solve(t.assembly.residual);
        theta = norm(dq_bar) / dq_norm;
        const double gap = norm(dq_bar - (1.0 - lambda) * dq);
        mu = gap > 0 ? 0.5 * dq_norm * lambda * lambda / gap : lambda;
      }
      if (negligible || theta < 1.0 - 0.25 * lambda) break;  // restricted monotonicity
      const double next = std::isfinite(theta) ? std::min(mu, 0.5 * lambda) : 0.1 * lambda;
      lambda = std::max(next, 0.1 * lambda);
      if (lambda < kSmallestStep) {
        std::ostringstream d;
        d << "static equilibrium: no step along the Newton direction brings the system closer "
             "(scaled residual "
          << e.residual << " after " << it << " iterations)";
        throw core::NumericalError(0.0, sys.dof_name(e.worst), d.str());
      }
    }
    q = trial;
    std::swap(e, t);
    out.steps.push_back(lambda);
    last_norm = dq_norm;
  }
  std::ostringstream d;
  d << "static equilibrium: Newton did not converge in " << options.max_iterations
    << " iterations (scaled residual " << e.residual << ")";
  throw core::NumericalError(0.0, sys.dof_name(e.worst), d.str());
}

}  // namespace floatsweep::engine::analysis
