#include "engine/lines/catenary.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "engine/core/errors.hpp"

namespace floatsweep::engine::lines {

namespace {

constexpr int kMaxIterations = 100;
constexpr double kRelativeTolerance = 1e-11;  // of the total length, on the span residuals
// A horizontal span below this fraction of the length is raised to it: the equations are
// singular at H = 0 (a vertical line), and 1e-6 L changes nothing measurable.
constexpr double kMinHorizontalFraction = 1e-6;

// One segment's spans and their derivatives with respect to H and to the fairlead V (which
// shifts every segment's vertical forces equally), given the vertical force at its top.
struct SegmentSpan {
  double x = 0, z = 0, dx_dh = 0, dx_dv = 0, dz_dh = 0, dz_dv = 0, grounded = 0;
};

// (f(a) - f(b)) / (a - b). Where a and b are close (a segment of little or no weight in
// water: a - b = w l / H) the difference would cancel: the mean of f' over [b, a] instead, by
// 6-point Gauss-Legendre (f' is analytic within 1 of the real axis, so on an interval of 0.1
// the rule is exact to round-off, (0.05)^12).
template <typename F, typename Fp>
double divided(double a, double b, F f, Fp f_prime) {
  if (std::abs(a - b) > 0.1) return (f(a) - f(b)) / (a - b);
  // Abramowitz & Stegun 25.4.30: nodes and weights of the 6-point rule on [-1, 1]
  static constexpr double kNode[3] = {0.2386191860831969, 0.6612093864662645, 0.9324695142031521};
  static constexpr double kWeight[3] = {0.4679139345726910, 0.3607615730481386, 0.1713244923791704};
  const double mid = 0.5 * (a + b), half = 0.5 * (a - b);
  double sum = 0;
  for (int k = 0; k < 3; ++k)
    sum += kWeight[k] * (f_prime(mid + half * kNode[k]) + f_prime(mid - half * kNode[k]));
  return 0.5 * sum;
}

SegmentSpan segment_span(double h, double v_top, const CatenarySegment& seg, bool contact) {
  const double w = seg.wet_weight_n_m, ea = seg.ea_n, l = seg.length_m;
  const double v_bot = v_top - w * l;
  SegmentSpan s;
  // a buoyant or neutral segment never rests on the floor
  contact = contact && w > 0;
  if (contact && v_top <= 0) {  // all on the floor
    s.x = l * (1 + h / ea);
    s.dx_dh = l / ea;
    s.grounded = l;
    return s;
  }
  const double a = v_top / h, sa = std::sqrt(1 + a * a);
  if (contact && v_bot < 0) {  // touches down inside this segment
    s.grounded = l - v_top / w;
    s.x = s.grounded + h / w * std::asinh(a) + h * l / ea;
    s.z = v_top * a / (w * (sa + 1)) + v_top * v_top / (2 * w * ea);  // H/w (sa - 1), rationalised
    s.dx_dh = (std::asinh(a) - a / sa) / w + l / ea;
    s.dx_dv = s.dz_dh = (1 / sa - 1) / w;
    s.dz_dv = a / (sa * w) + v_top / (w * ea);
    return s;
  }
  const double b = v_bot / h, sb = std::sqrt(1 + b * b);
  // H/w [F(a) - F(b)] = (l / H) H [F(a) - F(b)] / (a - b), since a - b = w l / H: divided
  // differences, exact for any w (buoyant, neutral or sinking)
  const double r = l / h;
  auto root = [](double t) { return std::sqrt(1 + t * t); };
  s.x =
      l * divided(
              a, b, [](double t) { return std::asinh(t); }, [&](double t) { return 1 / root(t); }) +
      h * l / ea;
  // H/w (sa - sb) = l (a + b) / (sa + sb): no cancellation on a near-taut line
  s.z = l * (a + b) / (sa + sb) + (v_bot * l + w * l * l / 2) / ea;
  s.dx_dh = r * divided(
                    a, b, [&](double t) { return std::asinh(t) - t / root(t); },
                    [&](double t) { return t * t / (root(t) * root(t) * root(t)); }) +
            l / ea;
  s.dx_dv = s.dz_dh = r * divided(
                              a, b, [&](double t) { return 1 / root(t); },
                              [&](double t) { return -t / (root(t) * root(t) * root(t)); });
  s.dz_dv = r * divided(
                    a, b, [&](double t) { return t / root(t); },
                    [&](double t) { return 1 / (root(t) * root(t) * root(t)); }) +
            l / ea;
  return s;
}

// Only the segments below the first buoyant or neutral one (from the anchor) can rest on the
// floor: above it the line has left the floor (a lazy wave's sag bend is not a touchdown).
bool contact_allowed(const CatenaryProblem& p, std::size_t i) {
  if (!p.seabed_contact) return false;
  for (std::size_t j = 0; j <= i; ++j) {
    if (!(p.segments[j].wet_weight_n_m > 0)) return false;
  }
  return true;
}

struct Spans {
  double x = 0, z = 0, dx_dh = 0, dx_dv = 0, dz_dh = 0, dz_dv = 0, grounded = 0;
};

Spans spans(const CatenaryProblem& p, double h, double v) {
  Spans t;
  double v_top = v;
  for (int i = static_cast<int>(p.segments.size()) - 1; i >= 0; --i) {
    const auto& seg = p.segments[i];
    const SegmentSpan s =
        segment_span(h, v_top, seg, contact_allowed(p, static_cast<std::size_t>(i)));
    t.x += s.x;
    t.z += s.z;
    t.dx_dh += s.dx_dh;
    t.dx_dv += s.dx_dv;
    t.dz_dh += s.dz_dh;
    t.dz_dv += s.dz_dv;
    t.grounded += s.grounded;
    v_top -= seg.wet_weight_n_m * seg.length_m;
  }
  return t;
}

double total_length(const CatenaryProblem& p) {
  double l = 0;
  for (const auto& s : p.segments) l += s.length_m;
  return l;
}

double total_weight(const CatenaryProblem& p) {
  double w = 0;
  for (const auto& s : p.segments) w += s.wet_weight_n_m * s.length_m;
  return w;
}

void validate(const CatenaryProblem& p) {
  const std::string who = "catenary of line " + p.name + ": ";
  if (p.segments.empty()) throw std::invalid_argument(who + "no segments");
  for (const auto& s : p.segments) {
    if (!(s.length_m > 0)) throw std::invalid_argument(who + "segment length must be > 0");
    if (!std::isfinite(s.wet_weight_n_m))
      throw std::invalid_argument(who + "wet weight must be finite");
    if (!(s.ea_n > 0)) throw std::invalid_argument(who + "EA must be > 0");
  }
  if (!(total_weight(p) > 0))
    throw std::invalid_argument(who + "the line must weigh more than its buoyancy in all");
  if (!(p.horizontal_span_m >= 0) || !std::isfinite(p.vertical_span_m))
    throw std::invalid_argument(who + "spans must be finite and the horizontal span >= 0");
  if (p.seabed_contact && p.vertical_span_m < 0)
    throw std::invalid_argument(who + "sea-floor contact needs the fairlead above the anchor");
}

// Newton from (h, v); true when converged. Keeps H > 0 (and V > 0 with contact, where V <= 0
// would put the whole line on the floor and make the Jacobian singular).
bool newton(const CatenaryProblem& p, double span_x, double tol, double& h, double& v,
            int& iterations) {
  auto residual = [&](double hh, double vv) {
    const Spans s = spans(p, hh, vv);
    return std::hypot(s.x - span_x, s.z - p.vertical_span_m);
  };
  for (int it = 0; it < kMaxIterations; ++it) {
    iterations = it;
    const Spans s = spans(p, h, v);
    const double fx = s.x - span_x, fz = s.z - p.vertical_span_m;
    const double f = std::hypot(fx, fz);
    if (!std::isfinite(f) || !(h > 1e-12 * std::abs(v) + 1e-300)) return false;
    if (f <= tol) return true;
    const double det = s.dx_dh * s.dz_dv - s.dx_dv * s.dz_dh;
    if (!(std::abs(det) > 0) || !std::isfinite(det)) return false;
    double dh = -(s.dz_dv * fx - s.dx_dv * fz) / det;
    double dv = -(-s.dz_dh * fx + s.dx_dh * fz) / det;
    double step = 1;
    if (h + dh < 0.1 * h) step = std::min(step, 0.9 * h / -dh);
    if (p.seabed_contact && v + dv < 0.1 * v) step = std::min(step, 0.9 * v / -dv);
    for (int k = 0; k < 40; ++k, step *= 0.5) {
      const double fn = residual(h + step * dh, v + step * dv);
      if (std::isfinite(fn) && fn < (1 - 1e-4 * step) * f) break;
    }
    h += step * dh;
    v += step * dv;
  }
  iterations = kMaxIterations;
  return residual(h, v) <= tol;
}

}  // namespace

CatenarySolution solve_catenary(const CatenaryProblem& problem) {
  validate(problem);
  const std::string component = "line " + problem.name;
  const double L = total_length(problem), W = total_weight(problem), w = W / L;
  const double x_span = std::max(problem.horizontal_span_m, kMinHorizontalFraction * L);
  const double z_span = problem.vertical_span_m;
  const double distance = std::hypot(x_span, z_span);
  double compliance = 0;  // sum l / EA: the series EA is L / compliance
  for (const auto& s : problem.segments) compliance += s.length_m / s.ea_n;
  const double ea = L / compliance;
  if (distance > L * (1 + kCatenaryMaxStrain)) {
    std::ostringstream m;
    m << "too short to reach its ends: unstretched length " << L << " m, distance between the "
      << "ends " << distance << " m (would need a strain above " << 100 * kCatenaryMaxStrain
      << " %)";
    throw core::NumericalError(0, component, m.str());
  }

  // With a frictionless floor, a line longer than the horizontal span plus the hanging height
  // cannot be laid out straight: H -> 0 and the plane catenary has no solution.
  if (problem.seabed_contact && L - z_span >= x_span) {
    std::ostringstream m;
    m << "too long for a catenary on a frictionless floor: unstretched length " << L
      << " m is at least the horizontal span " << x_span << " m plus the height " << z_span
      << " m (the line would be slack on the sea floor)";
    throw core::NumericalError(0, component, m.str());
  }

  // Start (Peyrot & Goulois 1979, as in MAP++), or the straight elastic line when taut.
  const double lam0 = L * L > distance * distance
                          ? std::sqrt(3 * ((L * L - z_span * z_span) / (x_span * x_span) - 1))
                          : 0.2;
  double h0 = std::abs(w * x_span / (2 * std::max(lam0, 1e-6)));
  double v0 = w / 2 * (z_span / std::tanh(std::max(lam0, 1e-6)) + L);
  if (distance > L * (1 - 1e-3)) {  // near-taut or stretched: tension set by EA
    const double t0 = ea * std::max(distance / L - 1, 1e-3);
    h0 = std::max(h0, t0 * x_span / distance);
    v0 = t0 * z_span / distance + W / 2;
  }
  if (problem.seabed_contact) v0 = std::clamp(v0, 1e-3 * W, W);

  const double tol = kRelativeTolerance * std::max(L, distance);
  const double factors[] = {1, 0.1, 10, 0.01, 100, 1e-3, 1e3};
  for (double f : factors) {
    double h = h0 * f, v = v0;
    int iterations = 0;
    if (!newton(problem, x_span, tol, h, v, iterations)) continue;
    const Spans s = spans(problem, h, v);
    CatenarySolution sol;
    sol.h_n = h;
    sol.v_n = v;
    sol.grounded_length_m = s.grounded;
    sol.anchor_v_n = s.grounded > 0 ? 0.0 : v - W;
    sol.fairlead_tension_n = std::hypot(h, v);
    sol.anchor_tension_n = std::hypot(h, sol.anchor_v_n);
    sol.iterations = iterations;
    return sol;
  }
  std::ostringstream m;
  m << "elastic catenary did not converge from any start (horizontal span " << x_span
    << " m, vertical span " << z_span << " m, length " << L << " m)";
  throw core::NumericalError(0, component, m.str());
}

CatenaryPoint catenary_point(const CatenaryProblem& problem, const CatenarySolution& solution,
                             double s_m) {
  const double h = solution.h_n;
  double v_bot = solution.v_n - total_weight(problem);  // at the anchor
  double s_left = std::clamp(s_m, 0.0, total_length(problem));
  CatenaryPoint pt;
  for (std::size_t i = 0; i < problem.segments.size(); ++i) {
    CatenarySegment seg = problem.segments[i];
    const bool last = i + 1 == problem.segments.size();
    const double part = last ? s_left : std::min(s_left, seg.length_m);
    seg.length_m = part;
    const double v_top = v_bot + seg.wet_weight_n_m * part;
    if (part > 0) {
      const SegmentSpan s = segment_span(h, v_top, seg, contact_allowed(problem, i));
      pt.x_m += s.x;
      pt.z_m += s.z;
    }
    s_left -= part;
    v_bot = v_top;
    if (s_left <= 0 || last) {
      const double ea = problem.segments[i].ea_n;
      pt.ea_n = ea;
      if (contact_allowed(problem, i) && v_top <= 0) {
        pt.tension_n = h;
        pt.dx_ds = 1 + h / ea;
        pt.dz_ds = 0;
      } else {
        pt.tension_n = std::hypot(h, v_top);
        pt.dx_ds = h / pt.tension_n * (1 + pt.tension_n / ea);
        pt.dz_ds = v_top / pt.tension_n * (1 + pt.tension_n / ea);
      }
      break;
    }
  }
  return pt;
}

}  // namespace floatsweep::engine::lines
