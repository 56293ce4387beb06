#include "engine/hydro/morison_strips.hpp"

#include <algorithm>
#include <vector>

#include "engine/lines/rod_element.hpp"

namespace floatsweep::engine::hydro {

// Quadrature. Each strip's submerged part is cut at the profile's breakpoints (their body z
// follows from the pose: depth is linear in s), so that on every piece the current, and with
// it w_n, is linear in s: w_n(s) = a + b s. Each piece is cut once more where |a + b s| is
// least. On the resulting pieces the integrand |w_n| w_n (1, s) is a polynomial of degree <= 3
// when a and b are parallel (a body at rest or moving along the current, a pitch or roll rate
// in the current's plane, a reversal of the flow along the strip included), which the lines'
// 4-point Gauss-Legendre rule (exact to degree 7) integrates exactly; otherwise it is smooth
// on each piece (|w_n| can only vanish at a piece's end).
core::Vec6 morison_strip_wrench(const model::HullLoad& h, const bodies::Pose& pose,
                                const core::Vec6& nu, const environment::CurrentProfile& profile,
                                double rho_kg_m3) {
  const core::Mat3& r = pose.rot.R;
  const core::Vec3 foot(h.centre_m.x(), h.centre_m.y(), 0.0);  // the axis at body z = 0
  // Global height of the axis point at body z = s: z0 + dz_ds s.
  const double z0 = pose.q(2) + r.row(2).dot(foot);
  const double dz_ds = r(2, 2);
  const core::Vec3 v_b = nu.head<3>(), w_b = nu.tail<3>();
  auto point = [&](double s) { return core::Vec3(foot.x(), foot.y(), s); };
  auto normal_flow = [&](double s) {
    const core::Vec3 p = point(s);
    const core::Vec3 w = r.transpose() * profile.velocity(z0 + dz_ds * s) - (v_b + w_b.cross(p));
    return core::Vec3(w.x(), w.y(), 0.0);
  };
  const auto& xi = lines::gauss_xi();
  const auto& weight = lines::gauss_weights();

  core::Vec6 wrench = core::Vec6::Zero();
  auto integrate = [&](double a, double b, double drag_per_speed2) {
    for (std::size_t j = 0; j < xi.size(); ++j) {
      const double s = a + xi[j] * (b - a);
      const core::Vec3 w_n = normal_flow(s);
      const core::Vec3 f = (drag_per_speed2 * weight[j] * (b - a) * w_n.norm()) * w_n;
      wrench.head<3>() += f;
      wrench.tail<3>() += point(s).cross(f);
    }
  };
  for (const auto& strip : h.strips) {
    // The submerged part [lo, hi] of [z_bottom, z_top]: z0 + dz_ds s < 0.
    double lo = strip.z_bottom_m, hi = strip.z_top_m;
    if (dz_ds > 0.0)
      hi = std::min(hi, -z0 / dz_ds);
    else if (dz_ds < 0.0)
      lo = std::max(lo, -z0 / dz_ds);
    else if (z0 >= 0.0)
      continue;
    if (!(hi > lo)) continue;
    std::vector<double> cuts = {lo, hi};
    if (dz_ds != 0.0) {
      for (double depth : profile.depths_m()) {
        const double s = (-depth - z0) / dz_ds;
        if (s > lo && s < hi) cuts.push_back(s);
      }
    }
    std::sort(cuts.begin(), cuts.end());
    const double drag_per_speed2 = 0.5 * rho_kg_m3 * strip.cd * strip.diameter_m;  // N s^2/m^3
    for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
      const double a = cuts[i], b = cuts[i + 1];
      if (!(b > a)) continue;
      const core::Vec3 w_a = normal_flow(a), dw = normal_flow(b) - w_a;
      const double dw2 = dw.squaredNorm();
      const double t = dw2 > 0.0 ? -w_a.dot(dw) / dw2 : 0.0;  // least |w_n| at a + t (b - a)
      if (t > 0.0 && t < 1.0) {
        const double m = a + t * (b - a);
        integrate(a, m, drag_per_speed2);
        integrate(m, b, drag_per_speed2);
      } else {
        integrate(a, b, drag_per_speed2);
      }
    }
  }
  return wrench;
}

}  // namespace floatsweep::engine::hydro
