#include "engine/lines/line_statics.hpp"

#include <Eigen/SparseLU>
#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "engine/core/errors.hpp"
#include "engine/lines/catenary.hpp"

namespace floatsweep::engine::lines {

namespace {

using VecX = Eigen::VectorXd;
using SparseMat = Eigen::SparseMatrix<double>;

// An end within this distance of the floor plane (or below it) is "on the floor", m.
constexpr double kOnFloorTolerance = 1e-3;

struct Mesh {
  std::vector<double> length;  // per element, m
  std::vector<int> segment;    // per element
  std::vector<double> s_node;  // arc length of each node from end a, m
  int elements = 0;
  double total_length = 0;
  double mean_element = 0;
};

Mesh make_mesh(const LineStaticsProblem& p) {
  const std::string who = "line " + p.name + ": ";
  if (p.segments.empty()) throw std::invalid_argument(who + "no segments");
  Mesh m;
  m.s_node.push_back(0);
  for (std::size_t k = 0; k < p.segments.size(); ++k) {
    const auto& seg = p.segments[k];
    if (!(seg.length_m > 0)) throw std::invalid_argument(who + "segment length must be > 0");
    if (seg.elements <= 0) throw std::invalid_argument(who + "segment elements must be > 0");
    if (!(seg.rod.ea_n > 0)) throw std::invalid_argument(who + "EA must be > 0");
    if (!(seg.rod.ei_n_m2 >= 0)) throw std::invalid_argument(who + "EI must be >= 0");
    if (!(seg.rod.diameter_m > 0)) throw std::invalid_argument(who + "diameter must be > 0");
    for (int e = 0; e < seg.elements; ++e) {
      m.length.push_back(seg.length_m / seg.elements);
      m.segment.push_back(static_cast<int>(k));
      m.s_node.push_back(m.s_node.back() + m.length.back());
    }
    m.total_length += seg.length_m;
  }
  m.elements = static_cast<int>(m.length.size());
  m.mean_element = m.total_length / m.elements;
  return m;
}

std::array<int, 6> fixed_unknowns(int elements) {
  const int b = 8 * elements;
  return {0, 2, 4, b, b + 2, b + 4};
}

Eigen::Matrix<double, kElementDofs, 1> element_unknowns(const VecX& u, int e) {
  return u.segment<kElementDofs>(8 * e);
}

// Residual and (optionally) tangent triplets of the whole line at gravity load_factor.
void assemble(const LineStaticsProblem& p, const Mesh& mesh, const VecX& u, double load_factor,
              VecX& r, std::vector<Eigen::Triplet<double>>* triplets) {
  r.setZero(u.size());
  if (triplets) triplets->clear();
  for (int e = 0; e < mesh.elements; ++e) {
    RodProperties rod = p.segments[mesh.segment[e]].rod;
    rod.wet_weight_n_m *= load_factor;
    ElementState st;
    st.u = element_unknowns(u, e);
    const ElementOutput out = rod_element(mesh.length[e], rod, p.seabed, st, nullptr, false);
    r.segment<kElementDofs>(8 * e) += out.residual_static;
    if (!triplets) continue;
    for (int j = 0; j < kElementDofs; ++j)
      for (int i = 0; i < kElementDofs; ++i)
        triplets->emplace_back(8 * e + i, 8 * e + j, out.stiffness_static(i, j));
  }
}

// Row and column scaling (see the header): rows multiply the residual, columns the unknowns.
struct Scaling {
  VecX row, col;
};

Scaling make_scaling(int n, double t_ref, double l_ref) {
  Scaling s{VecX(n), VecX(n)};
  for (int i = 0; i < n; ++i) {
    const int k = i % 8;
    if (k == 6 || k == 7) {  // lambda at a node or mid-element
      s.row(i) = 1 / l_ref;
      s.col(i) = t_ref;
    } else if (k % 2 == 0) {  // position
      s.row(i) = 1 / t_ref;
      s.col(i) = 1;
    } else {  // tangent
      s.row(i) = 1 / (t_ref * l_ref);
      s.col(i) = 1;
    }
  }
  return s;
}

double scaled_norm_inf(const VecX& r, const Scaling& sc, const std::array<int, 6>& fixed) {
  VecX x = r.cwiseProduct(sc.row);
  for (int i : fixed) x(i) = 0;
  return x.lpNorm<Eigen::Infinity>();
}

double scaled_norm_2(const VecX& r, const Scaling& sc, const std::array<int, 6>& fixed) {
  VecX x = r.cwiseProduct(sc.row);
  for (int i : fixed) x(i) = 0;
  return x.norm();
}

struct NewtonOutcome {
  bool converged = false;
  int iterations = 0;
  double residual = 0;  // scaled, max norm
};

NewtonOutcome newton(const LineStaticsProblem& p, const Mesh& mesh, const Scaling& sc,
                     double load_factor, const LineStaticsOptions& opt, VecX& u) {
  const int n = static_cast<int>(u.size());
  const auto fixed = fixed_unknowns(mesh.elements);
  std::vector<bool> is_fixed(n, false);
  for (int i : fixed) is_fixed[i] = true;
  VecX r(n), r_trial(n);
  std::vector<Eigen::Triplet<double>> trip, scaled;
  Eigen::SparseLU<SparseMat> lu;
  NewtonOutcome out;
  for (int it = 0;; ++it) {
    assemble(p, mesh, u, load_factor, r, &trip);
    out.iterations = it;
    out.residual = scaled_norm_inf(r, sc, fixed);
    if (!std::isfinite(out.residual)) return out;
    // at least one correction: a catenary start can already pass the test while still off
    // the FE solution by its (smaller still) discretisation error
    if (it > 0 && out.residual <= opt.tolerance) {
      out.converged = true;
      return out;
    }
    if (it == opt.max_iterations) return out;
    scaled.clear();
    for (const auto& t : trip)
      if (!is_fixed[t.row()])
        scaled.emplace_back(t.row(), t.col(), sc.row(t.row()) * t.value() * sc.col(t.col()));
    for (int i : fixed) scaled.emplace_back(i, i, 1.0);
    SparseMat j(n, n);
    j.setFromTriplets(scaled.begin(), scaled.end());
    lu.compute(j);
    if (lu.info() != Eigen::Success) return out;
    VecX rhs = -r.cwiseProduct(sc.row);
    for (int i : fixed) rhs(i) = 0;
    const VecX du = lu.solve(rhs).cwiseProduct(sc.col);
    if (!du.allFinite()) return out;
    // Backtracking (Armijo on the scaled 2-norm); the full step when it decreases.
    const double f0 = scaled_norm_2(r, sc, fixed);
    double step = 1;
    for (int k = 0; k < 30; ++k, step *= 0.5) {
      assemble(p, mesh, u + step * du, load_factor, r_trial, nullptr);
      const double f = scaled_norm_2(r_trial, sc, fixed);
      if (std::isfinite(f) && f <= (1 - 1e-4 * step) * f0) break;
    }
    u += step * du;
  }
}

// Where the line is below the floor plane: its length, and the rigid-floor equivalent.
// On an elastic foundation a string of tension T leaves the floor a distance
// l_c = sqrt(T / (k d)) beyond where it would touch a rigid floor (matching the foundation's
// exponential sag to the catenary's parabola at the crossing), so each crossing of the plane
// is moved back by l_c to compare with the catenary.
struct Contact {
  double below_plane = 0, rigid_equivalent = 0;
};

Contact floor_contact(const LineStaticsProblem& p, const Mesh& mesh, const VecX& u) {
  Contact c;
  if (!p.seabed.enabled || !(p.seabed.stiffness_pa_per_m > 0)) return c;
  // the parts below the plane in arc length, merged across nodes, with the transition length
  // l_c at each end
  struct Part {
    double s0, s1, lc0, lc1;
  };
  std::vector<Part> parts;
  for (int e = 0; e < mesh.elements; ++e) {
    const auto ue = element_unknowns(u, e);
    const double kd = p.seabed.stiffness_pa_per_m * p.segments[mesh.segment[e]].rod.diameter_m;
    auto lc = [&](double xi) {
      const double t = element_lambda(ue, xi) * element_tangent(mesh.length[e], ue, xi).norm();
      return std::sqrt(std::max(t, 0.0) / kd);
    };
    for (const auto& [x0, x1] : contact_intervals(mesh.length[e], ue, p.seabed.depth_m)) {
      const double s0 = mesh.s_node[e] + x0 * mesh.length[e];
      const double s1 = mesh.s_node[e] + x1 * mesh.length[e];
      if (!parts.empty() && x0 == 0.0 && parts.back().s1 == mesh.s_node[e]) {
        parts.back().s1 = s1;
        parts.back().lc1 = lc(x1);
      } else {
        parts.push_back({s0, s1, lc(x0), lc(x1)});
      }
    }
  }
  for (const Part& part : parts) {
    c.below_plane += part.s1 - part.s0;
    double shrink = 0;  // a line end on the floor is no touchdown
    if (part.s0 > 0) shrink += part.lc0;
    if (part.s1 < mesh.s_node.back()) shrink += part.lc1;
    c.rigid_equivalent += std::max(0.0, part.s1 - part.s0 - shrink);
  }
  return c;
}

}  // namespace

VecX catenary_start(const LineStaticsProblem& p, double load_factor, double* reference_tension_n) {
  const Mesh mesh = make_mesh(p);
  const bool reversed = p.end_b_m.z() < p.end_a_m.z();  // the catenary runs from the lower end
  const Vec3 lower = reversed ? p.end_b_m : p.end_a_m, upper = reversed ? p.end_a_m : p.end_b_m;
  Vec3 eh(upper.x() - lower.x(), upper.y() - lower.y(), 0);
  const double span_h = eh.norm();
  eh = span_h > 0 ? Vec3(eh / span_h) : Vec3::UnitX();

  CatenaryProblem cp;
  cp.name = p.name;
  cp.horizontal_span_m = span_h;
  cp.vertical_span_m = upper.z() - lower.z();
  cp.seabed_contact = p.seabed.enabled && lower.z() <= -p.seabed.depth_m + kOnFloorTolerance;
  for (std::size_t k = 0; k < p.segments.size(); ++k) {
    const auto& seg = p.segments[reversed ? p.segments.size() - 1 - k : k];
    cp.segments.push_back({seg.length_m, seg.rod.wet_weight_n_m * load_factor, seg.rod.ea_n});
  }
  CatenarySolution sol;
  try {
    sol = solve_catenary(cp);
  } catch (const core::NumericalError&) {
    // Too long to lie straight on a frictionless floor: start from the free-hanging shape
    // (through the floor), which the foundation then lifts. A line too short throws again.
    if (!cp.seabed_contact) throw;
    cp.seabed_contact = false;
    sol = solve_catenary(cp);
  }
  if (reference_tension_n)
    *reference_tension_n = std::max(sol.fairlead_tension_n, sol.anchor_tension_n);

  const int n = line_unknown_count(mesh.elements);
  VecX u = VecX::Zero(n);
  auto at = [&](double s_line, Vec3* r, Vec3* t) {
    const double s_cat = reversed ? mesh.total_length - s_line : s_line;
    const CatenaryPoint pt = catenary_point(cp, sol, s_cat);
    if (r) *r = lower + pt.x_m * eh + pt.z_m * Vec3::UnitZ();
    if (t) *t = (reversed ? -1.0 : 1.0) * (pt.dx_ds * eh + pt.dz_ds * Vec3::UnitZ());
    return pt.tension_n / (1 + pt.tension_n / pt.ea_n);  // lambda = T / |r'|
  };
  for (int node = 0; node <= mesh.elements; ++node) {
    Vec3 r, t;
    const double lam = at(mesh.s_node[node], &r, &t);
    for (int i = 0; i < 3; ++i) {
      u(8 * node + 2 * i) = r(i);
      u(8 * node + 2 * i + 1) = t(i);
    }
    if (8 * node + 6 < n) u(8 * node + 6) = lam;
    if (node < mesh.elements)
      u(8 * node + 7) = at(mesh.s_node[node] + mesh.length[node] / 2, nullptr, nullptr);
  }
  // the ends exactly where they are fixed (the catenary may have nudged a vertical span)
  for (int i = 0; i < 3; ++i) {
    u(2 * i) = p.end_a_m(i);
    u(8 * mesh.elements + 2 * i) = p.end_b_m(i);
  }
  return u;
}

LineStaticsResult solve_line_statics(const LineStaticsProblem& p, const LineStaticsOptions& opt) {
  const Mesh mesh = make_mesh(p);
  const std::string component = "line " + p.name;
  double t_ref = 0;
  catenary_start(p, 1.0, &t_ref);
  double weight = 0;
  for (const auto& s : p.segments) weight += std::abs(s.rod.wet_weight_n_m) * s.length_m;
  t_ref = std::max({t_ref, 0.1 * weight, 1.0});
  const Scaling sc = make_scaling(line_unknown_count(mesh.elements), t_ref, mesh.mean_element);

  LineStaticsResult res;
  res.reference_tension_n = t_ref;
  double done = 0;  // load factor reached
  double increment = 1.0 / std::max(1, opt.load_steps);
  VecX u;
  int cuts = 0;
  while (done < 1) {
    const double target = std::min(1.0, done + increment);
    VecX trial = done == 0 ? catenary_start(p, target) : u;
    const NewtonOutcome o = newton(p, mesh, sc, target, opt, trial);
    res.iterations += o.iterations;
    if (o.converged) {
      u = trial;
      done = target;
      ++res.load_steps;
      continue;
    }
    if (++cuts > opt.max_step_cuts) {
      std::ostringstream m;
      m << "static Newton did not converge: load step to gravity factor " << target
        << ", iteration " << o.iterations << ", scaled residual " << o.residual << " (tolerance "
        << opt.tolerance << ") after " << opt.max_step_cuts << " load-step halvings";
      throw core::NumericalError(0, component, m.str());
    }
    increment /= 2;
  }

  // outputs
  const int ne = mesh.elements, n = static_cast<int>(u.size());
  VecX r(n);
  assemble(p, mesh, u, 1.0, r, nullptr);
  res.unknowns = u;
  res.node_s_m = mesh.s_node;
  for (int node = 0; node <= ne; ++node) {
    const Vec3 x(u(8 * node), u(8 * node + 2), u(8 * node + 4));
    const Vec3 t(u(8 * node + 1), u(8 * node + 3), u(8 * node + 5));
    const double lam = 8 * node + 6 < n ? u(8 * node + 6) : u(n - 1);
    res.nodes_m.push_back(x);
    res.node_tension_n.push_back(lam * t.norm());
  }
  res.tension_a_n = res.node_tension_n.front();
  res.tension_b_n = res.node_tension_n.back();
  res.force_on_a_n = -Vec3(r(0), r(2), r(4));
  res.force_on_b_n = -Vec3(r(8 * ne), r(8 * ne + 2), r(8 * ne + 4));
  const Contact contact = floor_contact(p, mesh, u);
  res.contact_length_m = contact.below_plane;
  res.grounded_length_m = contact.rigid_equivalent;
  res.suspended_length_m = mesh.total_length - res.grounded_length_m;
  return res;
}

}  // namespace floatsweep::engine::lines
