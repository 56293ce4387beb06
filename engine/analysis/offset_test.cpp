#include "engine/analysis/offset_test.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "engine/core/errors.hpp"

namespace floatsweep::engine::analysis {
namespace {

int body_offset(const model::Case& c) {
  for (std::size_t i = 0; i < c.bodies.size(); ++i)
    if (c.bodies[i].name == c.analysis.offset_body) return 6 * static_cast<int>(i);
  throw std::invalid_argument("offset test: no body " + c.analysis.offset_body);
}

}  // namespace

core::Table offset_test(const build::System& sys, const model::Case& c,
                        const core::VecX& q_equilibrium, StaticOptions options) {
  const model::Analysis& an = c.analysis;
  const int b = body_offset(c);
  const bool rotation = !an.offset_direction_rad && an.offset_dof >= 3;
  // the offset's direction in the body's coordinates: one DOF, or surge and sway
  core::VecX dir = core::VecX::Zero(sys.size());
  if (an.offset_direction_rad) {
    dir(b) = std::cos(*an.offset_direction_rad);
    dir(b + 1) = std::sin(*an.offset_direction_rad);
    options.hold.push_back(b);
    options.hold.push_back(b + 1);
  } else {
    dir(b + an.offset_dof) = 1.0;
    options.hold.push_back(b + an.offset_dof);
  }
  // the body's other DOFs the case holds at their equilibrium
  std::vector<int> fixed_others;
  for (const int dof : an.offset_hold) fixed_others.push_back(b + dof);
  core::Table t;
  t.path = "offset";
  t.index = {"offset", rotation ? "rad" : "m", an.offsets};
  t.columns.push_back({"restoring_force", rotation ? "N m" : "N", {}});
  for (int k = 0; k < 6; ++k) {
    t.columns.push_back({model::kDofNames[static_cast<std::size_t>(k)], k < 3 ? "m" : "rad", {}});
  }
  for (const auto* l : sys.lines()) {
    t.columns.push_back({"lines/" + l->name() + "/tension_a", "N", {}});
    t.columns.push_back({"lines/" + l->name() + "/tension_b", "N", {}});
  }
  for (const auto* s : sys.springs())
    t.columns.push_back({"connections/" + s->name() + "/tension", "N", {}});

  system::Assembly assembly = sys.make_assembly();
  const core::VecX zero = core::VecX::Zero(sys.size());
  core::VecX q = q_equilibrium;
  for (const double o : an.offsets) {
    // the held coordinates at the equilibrium plus the offset, the others from the last
    for (const int i : options.hold) q(i) = q_equilibrium(i) + o * dir(i);
    StaticOptions held = options;
    for (const int i : fixed_others) {
      q(i) = q_equilibrium(i);
      held.hold.push_back(i);
    }
    StaticResult r;
    try {
      r = solve_statics(sys, q, held);
    } catch (const core::NumericalError& e) {
      std::ostringstream d;
      d << "offset test, at an offset of " << o << (rotation ? " rad" : " m") << ": " << e.detail();
      throw core::NumericalError(0.0, e.component(), d.str());
    }
    q = r.q;
    // R = internal - applied: at a held coordinate, the force the system exerts against
    // the holder, i.e. against the offset
    assembly.reset(false);
    sys.assemble({q, zero, zero, 0.0, 0.0, true}, assembly);
    double force = 0.0;
    for (const int i : options.hold) force += assembly.residual(i) * dir(i);
    std::size_t col = 0;
    t.columns[col++].values.push_back(force);
    for (int k = 0; k < 6; ++k) t.columns[col++].values.push_back(q(b + k));
    for (const auto* l : sys.lines()) {
      t.columns[col++].values.push_back(l->tension_a(q));
      t.columns[col++].values.push_back(l->tension_b(q));
    }
    for (const auto* s : sys.springs()) t.columns[col++].values.push_back(s->tension(q, zero));
  }
  return t;
}

}  // namespace floatsweep::engine::analysis
