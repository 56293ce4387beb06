#pragma once
// Test helper: central differences of the assembled residual, to check the analytic Newton
// tangents K = dR/dq, C = dR/dv, M = dR/da.

#include <cmath>

#include "engine/build/build_system.hpp"

namespace floatsweep::testing {

/// Which unknowns a derivative is taken with respect to.
enum class Wrt { q = 0, v = 1, a = 2 };

/// The residual at (q, v, a): at t = 3 s with the loads fully ramped in, or in statics.
inline core::VecX residual(const engine::build::System& sys, const core::VecX& q,
                           const core::VecX& v, const core::VecX& a, bool statics = false) {
  engine::system::Assembly out = sys.make_assembly();
  out.reset(false);
  sys.assemble({q, v, a, statics ? 0.0 : 3.0, statics ? 0.0 : 1.0, statics}, out);
  return out.residual;
}

/// dR/d(wrt) by central differences, relative step 1e-6.
inline core::MatX central_difference(const engine::build::System& sys, const core::VecX& q,
                                     const core::VecX& v, const core::VecX& a, Wrt wrt,
                                     bool statics = false) {
  const int n = sys.size();
  const int which = static_cast<int>(wrt);
  core::MatX fd(n, n);
  for (int k = 0; k < n; ++k) {
    core::VecX p[3] = {q, v, a}, m[3] = {q, v, a};
    const double h = 1e-6 * (1.0 + std::abs(p[which](k)));
    p[which](k) += h;
    m[which](k) -= h;
    fd.col(k) =
        (residual(sys, p[0], p[1], p[2], statics) - residual(sys, m[0], m[1], m[2], statics)) /
        (2 * h);
  }
  return fd;
}

}  // namespace floatsweep::testing
