#include "engine/analysis/statics.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "engine/core/errors.hpp"
#include "engine/solve/linear_solver.hpp"
#include "engine/time/generalized_alpha.hpp"

namespace floatsweep::engine::analysis {
namespace {

// A row of K smaller than this fraction of the largest diagonal of its kind carries no
// restoring at all (exact zeros in practice).
constexpr double kNeutralRow = 1e-14;
// A diagonal entry of K below -this fraction of the largest is negative beyond round-off.
constexpr double kNegativeStiffness = 1e-9;
// The smallest damping factor of a Newton step before the search gives up.
constexpr double kSmallestStep = 1e-8;
// A Newton correction this small against every coordinate's size (System::magnitudes: 1 m
// or 1 rad at least) is below anything physical.
constexpr double kNegligibleStep = 1e-10;
// Round-off of one coordinate, in units of its value: a few roundings of double precision.
constexpr double kCoordinateRoundOff = 4.0 * std::numeric_limits<double>::epsilon();
// Newton iterations of the lines alone (their bodies held) at one trial point of the bodies:
// they start from the last equilibrium moved along the step, a few iterations from theirs.
constexpr int kRelaxIterations = 50;

struct Evaluation {
  system::Assembly assembly;
  double residual = 0.0;  ///< time::scaled_residual
  int worst = 0;
};

void evaluate(const build::System& sys, const core::VecX& q, const std::vector<bool>& held,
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

// Coordinates that nothing restores at the start (no term at all in their row or column of K;
// a line coordinate always has its element's terms) and no load acts on: held, and named in
// `neutral`. A load on one is an error: the body drifts away.
void hold_neutral(const build::System& sys, const system::Assembly& a, double tolerance,
                  std::vector<bool>& held, std::vector<std::string>& neutral) {
  const solve::ArrowMatrix& k = a.K;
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
    if (row > kNeutralRow * kmax) continue;
    if (std::abs(a.residual(i)) > tolerance * (a.scale(i) + 1.0)) {
      std::ostringstream d;
      d << "a mean load of " << -a.residual(i)
        << " (N or N m) with nothing to restore it: the body drifts away; add stiffness or a "
           "mooring, or fix the DOF";
      throw core::NumericalError(0.0, sys.dof_name(i), d.str());
    }
    held[static_cast<std::size_t>(i)] = true;
    neutral.push_back(sys.dof_name(i));
  }
}

// An equilibrium is stable only if the stiffness is positive definite, so only if every
// diagonal entry is positive. The body rows' diagonal here holds the line nodes fixed; with
// them free it is smaller still (the Schur complement subtracts a positive term), so a
// negative entry means a coordinate that nothing holds against its own negative restoring
// (a negative hydrostatic heave stiffness): it would run away from the first disturbance.
void check_stable(const build::System& sys, const solve::ArrowMatrix& k,
                  const std::vector<bool>& held) {
  const int nb = k.body_size();
  if (nb == 0) return;
  const double scale = k.body.diagonal().cwiseAbs().maxCoeff();
  for (int i = 0; i < nb; ++i) {
    if (held[static_cast<std::size_t>(i)]) continue;
    const double kii = k.body(i, i);
    if (!(kii < -kNegativeStiffness * scale)) continue;
    std::ostringstream d;
    d << "static equilibrium: unstable, the stiffness of this coordinate is negative (" << kii
      << " N/m or N m/rad) and nothing else holds it (a negative hydrostatic "
         "restoring? docs/theory.md section 6)";
    throw core::NumericalError(0.0, sys.dof_name(i), d.str());
  }
}

// Deuflhard's error-oriented damping of Newton's method (NLEQ-ERR; Deuflhard 2004, Newton
// Methods for Nonlinear Problems, section 3.3). A step lambda along the correction dq =
// K(q)^-1 R(q) is accepted when the simplified correction at the trial point, dq_bar =
// K(q)^-1 R(q - lambda dq), is smaller than dq (restricted natural monotonicity,
// |dq_bar| < (1 - lambda / 4) |dq|), both measured against the coordinates' sizes. It is
// measured in the coordinates, not in the residual: a line's end spring (1e3 EA / L_e) turns
// the second-order path of a body point over a Newton step into a residual of 1e5 N and
// more, which defeats a merit function of the residual (full steps cut to a tenth iteration
// after iteration, the strict-decrease search the statics had), while it maps back through
// K^-1 to the millimetres the node is off its point.
class DampedNewton {
 public:
  /// relax: brings a trial point's lines to their equilibrium for its bodies' coordinates
  /// (false if it cannot); empty: the trial point is judged as it is.
  using Relax = std::function<bool(core::VecX&)>;

  DampedNewton(const build::System& sys, const std::vector<bool>& held, solve::SolverKind kind,
               Relax relax = {})
      : sys_(sys),
        held_(held),
        solver_(kind),
        relax_(std::move(relax)),
        trial_eval_{sys.make_assembly()},
        kept_eval_{sys.make_assembly()} {}

  /// One damped Newton step from (q, e), both replaced by the accepted point. Returns lambda.
  double step(int it, core::VecX& q, Evaluation& e) {
    if (auto bad = solver_.factor(e.assembly.K, held_)) {
      throw core::NumericalError(0.0, sys_.dof_name(*bad),
                                 "static equilibrium: the stiffness matrix is singular here "
                                 "(no restoring in this coordinate)");
    }
    const core::VecX dq_bar_last = dq_bar_;  // at q, from the last K (empty at the start)
    dq_ = solver_.solve(e.assembly.residual);
    dq_norm_ = norm(dq_);
    // Deuflhard's prediction mu_k from how far the last K's correction at q was from this one
    if (dq_bar_last.size() > 0) {
      const double gap = norm(dq_bar_last - dq_);
      lambda_ = gap > 0 ? std::min(1.0, last_norm_ * norm(dq_bar_last) / (gap * dq_norm_) * lambda_)
                        : 1.0;
    }
    lambda_ = std::max(lambda_, kSmallestStep);
    // A correction below kNegligibleStep of every coordinate's size is at the round-off of the
    // residual: its simplified correction is noise of the same size, which no test of
    // monotonicity can judge. It is taken whole.
    negligible_ =
        (dq_.cwiseAbs().array() / sys_.magnitudes().array()).maxCoeff() <= kNegligibleStep;
    if (negligible_) lambda_ = 1.0;
    while (!monotone(q, lambda_)) {
      lambda_ = std::max(std::min(mu_, 0.5 * lambda_), 0.1 * lambda_);
      if (lambda_ < kSmallestStep) {
        std::ostringstream d;
        d << "static equilibrium: no step along the Newton direction brings the system closer "
             "(scaled residual "
          << e.residual << " after " << it << " iterations)";
        throw core::NumericalError(0.0, sys_.dof_name(e.worst), d.str());
      }
    }
    // A step accepted well short of what the trial's own estimate allows (the prediction was
    // pessimistic, after a line lifted off a node) is tried longer once (Deuflhard's
    // increase), keeping the shorter one should the longer fail.
    if (lambda_ < 1.0 && mu_ >= 4.0 * lambda_) {
      kept_q_ = trial_;
      kept_bar_ = dq_bar_;
      std::swap(kept_eval_, trial_eval_);
      const double shorter = lambda_;
      lambda_ = std::min(1.0, mu_);
      if (!monotone(q, lambda_)) {
        lambda_ = shorter;
        trial_.swap(kept_q_);
        dq_bar_.swap(kept_bar_);
        std::swap(kept_eval_, trial_eval_);
      }
    }
    q.swap(trial_);
    std::swap(e, trial_eval_);
    last_norm_ = dq_norm_;
    return lambda_;
  }

 private:
  double norm(const core::VecX& x) const { return x.cwiseQuotient(sys_.magnitudes()).norm(); }

  // The trial point q - lam dq (into trial_, trial_eval_) and its simplified correction (into
  // dq_bar_); whether it passes the test, and in mu_ the step the trial's estimate of the
  // nonlinearity allows (Deuflhard's lambda').
  bool monotone(const core::VecX& q, double lam) {
    trial_ = q - lam * dq_;
    if (relax_ && !negligible_ && !relax_(trial_)) {
      mu_ = 0.1 * lam;
      return false;
    }
    evaluate(sys_, trial_, held_, trial_eval_);
    if (!std::isfinite(trial_eval_.residual)) {
      mu_ = 0.1 * lam;
      return false;
    }
    dq_bar_ = solver_.solve(trial_eval_.assembly.residual);
    const double theta = norm(dq_bar_) / dq_norm_;
    const double gap = norm(dq_bar_ - (1.0 - lam) * dq_);
    mu_ = gap > 0 ? 0.5 * dq_norm_ * lam * lam / gap : 1.0;
    return negligible_ || theta < 1.0 - 0.25 * lam;
  }

  const build::System& sys_;
  const std::vector<bool>& held_;
  solve::LinearSolver solver_;
  Relax relax_;
  Evaluation trial_eval_, kept_eval_;
  core::VecX dq_, dq_bar_, trial_, kept_q_, kept_bar_;
  double dq_norm_ = 0.0, last_norm_ = 0.0, lambda_ = 1.0, mu_ = 0.0;
  bool negligible_ = false;
};

}  // namespace

namespace {

// Whether the statics relax the lines at every trial point: bodies with a free coordinate
// and lines on them.
bool relaxes(const build::System& sys, const std::vector<bool>& held) {
  if (sys.lines().empty()) return false;
  for (int i = 0; i < sys.body_size(); ++i)
    if (!held[static_cast<std::size_t>(i)]) return true;
  return false;
}

}  // namespace

StaticResult solve_statics(const build::System& sys, const core::VecX& q_start,
                           StaticOptions options) {
  StaticResult out;
  core::VecX q = q_start;
  std::vector<bool> held = sys.fixed();
  for (const int i : options.hold) held.at(static_cast<std::size_t>(i)) = true;
  Evaluation e{sys.make_assembly()};
  evaluate(sys, q, held, e);
  hold_neutral(sys, e.assembly, options.tolerance, held, out.neutral);

  // Bodies on lines: every trial point of the bodies' Newton has its lines brought to their
  // own equilibrium first (the bodies held), so that the bodies' steps are judged on the
  // lines' true forces, not on their linearisation along the step (docs/theory.md section 6).
  // A line's shape is far more nonlinear in a body's offset than the body's rows are: a
  // 56 m drift of a turret FPSO on 25 lines took 72 damped iterations without, most at a
  // tenth of the Newton step.
  DampedNewton::Relax relax;
  StaticOptions inner = options;
  if (relaxes(sys, held)) {
    inner.max_iterations = kRelaxIterations;
    inner.hold.clear();
    for (int i = 0; i < sys.body_size(); ++i) inner.hold.push_back(i);
    relax = [&sys, inner, &out](core::VecX& x) {
      try {
        const StaticResult r = solve_statics(sys, x, inner);
        out.line_iterations += r.iterations;
        x = r.q;
        return true;
      } catch (const core::NumericalError&) {
        return false;
      }
    };
    relax(q);  // a start the lines cannot reach is judged as it is
  }
  evaluate(sys, q, held, e);

  DampedNewton newton(sys, held, options.solver, relax);
  for (int it = 0; it < options.max_iterations; ++it) {
    out.history.push_back(e.residual);
    if (e.residual <= options.tolerance || at_round_off(e.assembly, q, held, options.tolerance)) {
      check_stable(sys, e.assembly.K, held);
      out.q = q;
      out.iterations = it;
      out.scaled_residual = e.residual;
      return out;
    }
    out.steps.push_back(newton.step(it, q, e));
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
