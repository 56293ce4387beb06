// analysis: type, time stepping, interaction and drift models, decay set-up, and the
// integrator and Newton extensions.

#include <algorithm>
#include <cmath>

#include "io/case_reader_internal.hpp"

namespace floatsweep::io::detail {

namespace {

void read_time_stepping(const YamlNode& a, model::Analysis& an, bool with_lines) {
  an.duration_s = a.required_positive("duration", "s");
  an.duration_where = a.at("duration", "s").where();
  const YamlNode dt = a.at("time_step", "s");
  an.time_step_s = dt.as_positive("s");
  if (an.time_step_s > an.duration_s)
    dt.fail("a time step no longer than the duration (" + format_number(an.duration_s) + " s)",
            format_number(an.time_step_s) + " s");
  if (auto r = a.find("ramp")) {
    an.ramp_s = r->as_non_negative("s");
    if (an.ramp_s > an.duration_s)
      r->fail("a ramp no longer than the duration (" + format_number(an.duration_s) + " s)",
              format_number(an.ramp_s) + " s");
  }
  if (auto o = a.find("output_interval")) {
    const double oi = o->as_positive("s");
    const double ratio = oi / an.time_step_s;
    const double n = std::round(ratio);
    // Output falls on steps: the interval must be a whole number of steps.
    if (n < 1.0 || std::abs(oi - n * an.time_step_s) > 1e-9 * oi) {
      const double below = std::max(1.0, std::floor(ratio)) * an.time_step_s;
      const double above = std::max(1.0, std::ceil(ratio)) * an.time_step_s;
      std::string hint = format_number(below) + " s";
      if (above != below) hint += " or " + format_number(above) + " s";
      o->fail("a whole multiple of the time step " + format_number(an.time_step_s) + " s (e.g. " +
                  hint + ")",
              format_number(oi) + " s");
    }
    an.output_interval_s = n * an.time_step_s;
  }
  // The stiff axial modes of lines, and their tension multipliers (algebraic unknowns, whose
  // spurious step-to-step oscillation generalised-alpha damps by the factor rho_inf), ring
  // undamped under the trapezoidal rule until Newton fails: lines get a little numerical
  // damping unless the case asks otherwise (docs/theory.md section 8b).
  if (with_lines) an.rho_infinity = model::kLineRhoInfinity;
  if (auto i = a.find("integrator")) {
    i->expect_map("a mapping {rho_infinity}");
    i->check_keys({"rho_infinity"});
    if (auto r = i->find("rho_infinity")) an.rho_infinity = r->as_number_in(0.0, 1.0);
  }
}

void read_decay(const YamlNode& a, model::Analysis& an, const model::Case& c) {
  std::vector<std::string> bodies;
  for (const auto& b : c.bodies) bodies.push_back(b.name);
  an.decay_body = require_name(a.at("body", "the body to displace"), bodies, "body");
  const YamlNode dof = a.at("dof", "the DOF to displace: surge, sway, heave, roll, pitch, yaw");
  an.decay_dof = static_cast<int>(dof.as_enum(dof_names()));
  const auto& body = *std::find_if(c.bodies.begin(), c.bodies.end(),
                                   [&](const model::Body& b) { return b.name == an.decay_body; });
  if (body.fixed_dofs[static_cast<std::size_t>(an.decay_dof)])
    dof.fail("a DOF that is free on '" + body.name + "' (not in its fixed_dofs)",
             "'" + dof_names()[static_cast<std::size_t>(an.decay_dof)] + "'");
  const bool rotation = an.decay_dof >= 3;
  const YamlNode off = a.at("offset", rotation ? "deg" : "m");
  const double x = off.as_number(rotation ? "deg" : "m");
  if (x == 0.0) off.fail(std::string("a non-zero offset (") + (rotation ? "deg" : "m") + ")");
  an.decay_offset = rotation ? deg_to_rad(x) : x;
}

// analysis: {type: offset, body, dof: surge, offsets: [0, 5, 10]} or with `direction` (deg
// in the horizontal plane) instead of `dof`: the static restoring curve of one body.
void read_offset(const YamlNode& a, model::Analysis& an, const model::Case& c) {
  std::vector<std::string> bodies;
  for (const auto& b : c.bodies) bodies.push_back(b.name);
  an.offset_body = require_name(a.at("body", "the body to displace"), bodies, "body");
  const auto& body = *std::find_if(c.bodies.begin(), c.bodies.end(),
                                   [&](const model::Body& b) { return b.name == an.offset_body; });
  const std::string kind =
      a.exactly_one_of({"dof", "direction"}, "the DOF to displace, or a horizontal direction");
  bool rotation = false;
  auto require_free = [&](const YamlNode& at, int dof) {
    if (body.fixed_dofs[static_cast<std::size_t>(dof)])
      at.fail("a DOF that is free on '" + body.name + "' (not in its fixed_dofs)",
              "'" + dof_names()[static_cast<std::size_t>(dof)] + "' fixed");
  };
  if (kind == "dof") {
    const YamlNode dof = a.at("dof");
    an.offset_dof = static_cast<int>(dof.as_enum(dof_names()));
    require_free(dof, an.offset_dof);
    rotation = an.offset_dof >= 3;
  } else {
    const YamlNode dir = a.at("direction");
    an.offset_direction_rad = deg_to_rad(dir.as_number("deg, from x towards y"));
    require_free(dir, 0);
    require_free(dir, 1);
  }
  const std::string unit = rotation ? "deg" : "m";
  const YamlNode list = a.at("offsets", "a list of offsets (" + unit + ")");
  for (const auto& o : list.items("a list of offsets (" + unit + ")")) {
    const double x = o.as_number(unit);
    an.offsets.push_back(rotation ? deg_to_rad(x) : x);
  }
  if (an.offsets.empty()) list.fail("at least one offset (" + unit + ")", "an empty list");
  // hold: the body's other DOFs kept at their equilibrium (a mooring stiffness with the
  // body's other motions suppressed, as the OC3 definition linearises it)
  if (auto hold = a.find("hold")) {
    for (const auto& h : hold->items("a list of DOF names")) {
      const int dof = static_cast<int>(h.as_enum(dof_names()));
      const bool moved = an.offset_direction_rad ? dof < 2 : dof == an.offset_dof;
      if (moved) h.fail("a DOF other than the one the offset moves", "'" + h.as_string() + "'");
      an.offset_hold.push_back(dof);
    }
  }
}

}  // namespace

model::Analysis read_analysis(const YamlNode& a, const model::Case& c) {
  a.expect_map("a mapping {type, duration, time_step, ...}");
  a.check_keys({"type", "duration", "time_step", "ramp", "output_interval", "interaction",
                "wave_drift", "body", "dof", "offset", "direction", "offsets", "hold", "integrator",
                "newton"});
  model::Analysis an;
  an.where = a.where();
  an.type = static_cast<model::AnalysisType>(
      a.required_enum("type", {"static", "decay", "dynamic", "offset"}));
  if (!model::has_time(an)) {
    for (const char* k : {"duration", "time_step", "ramp", "output_interval", "integrator"})
      a.forbid(k, "in a static analysis (it has no time)");
  } else {
    read_time_stepping(a, an, !c.lines.empty());
  }
  if (an.type == model::AnalysisType::decay) {
    read_decay(a, an, c);
    for (const char* k : {"direction", "offsets", "hold"})
      a.forbid(k, "in a decay analysis (direction, offsets and hold are for type: offset)");
  } else if (an.type == model::AnalysisType::offset) {
    read_offset(a, an, c);
    a.forbid("offset", "in an offset analysis (it takes a list: offsets)");
  } else {
    const std::string why = std::string("in a ") +
                            (an.type == model::AnalysisType::statics ? "static" : "dynamic") +
                            " analysis (body, dof and offset are for type: decay or offset)";
    for (const char* k : {"body", "dof", "offset", "direction", "offsets", "hold"})
      a.forbid(k, why);
  }
  an.interaction = static_cast<model::Interaction>(
      a.enum_or("interaction", {"none", "iteration", "combined"}, 2));
  an.wave_drift = static_cast<model::WaveDrift>(
      a.enum_or("wave_drift", {"none", "mean", "newman", "full_qtf"}, 0));
  if (!c.lines.empty() && model::has_time(an)) an.newton_tolerance = model::kLineNewtonTolerance;
  if (auto n = a.find("newton")) {
    n->expect_map("a mapping {tolerance, max_iterations, reuse_tangent, refresh, solver}");
    n->check_keys({"tolerance", "max_iterations", "reuse_tangent", "refresh", "solver"});
    an.newton_tolerance = n->positive_or("tolerance", an.newton_tolerance, "relative residual");
    an.newton_max_iterations = static_cast<int>(n->integer_or("max_iterations", 25, 1));
    an.newton_reuse_tangent = n->bool_or("reuse_tangent", true);
    an.newton_refresh_per_line = n->enum_or("refresh", {"per_line", "whole"}, 0) == 0;
    an.newton_solver =
        static_cast<model::NewtonSolver>(n->enum_or("solver", {"arrow", "sparse_lu", "klu"}, 0));
  }
  return an;
}

}  // namespace floatsweep::io::detail
