#include "engine/analysis/decay.hpp"

#include <stdexcept>

namespace floatsweep::engine::analysis {

int decay_coordinate(const model::Case& c) {
  for (std::size_t i = 0; i < c.bodies.size(); ++i) {
    if (c.bodies[i].name == c.analysis.decay_body) {
      return 6 * static_cast<int>(i) + c.analysis.decay_dof;
    }
  }
  throw std::invalid_argument("decay: no body " + c.analysis.decay_body);
}

StaticResult decay_start_held(const build::System& sys, const model::Case& c,
                              const core::VecX& q_equilibrium, StaticOptions options) {
  const int k = decay_coordinate(c);
  core::VecX q = q_equilibrium;
  q(k) += c.analysis.decay_offset;
  options.hold.push_back(k);
  return solve_statics(sys, q, options);
}

}  // namespace floatsweep::engine::analysis
