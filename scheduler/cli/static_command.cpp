#include <cmath>
#include <cstdio>
#include <iostream>
#include <numbers>

#include "engine/analysis/run_case.hpp"
#include "engine/analysis/statics.hpp"
#include "engine/bodies/turret_component.hpp"
#include "engine/build/build_system.hpp"
#include "io/case_reader.hpp"
#include "io/hydro_library.hpp"
#include "io/json_writer.hpp"
#include "scheduler/cli/commands.hpp"
#include "scheduler/cli/exit_codes.hpp"

namespace floatsweep::scheduler::cli {
namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;

// The turret on the body whose first coordinate is `offset`, if it has one.
const engine::bodies::TurretComponent* turret_of(const engine::build::System& sys, int offset) {
  for (const auto* t : sys.turrets())
    if (t->hull_offset() == offset) return t;
  return nullptr;
}

// Positions in m and degrees, as the contract reports them.
core::Vec6 position_in_degrees(const core::VecX& q, int offset) {
  core::Vec6 p = q.segment<6>(offset);
  p.tail<3>() *= 180.0 / std::numbers::pi;
  return p;
}

}  // namespace

int static_command(const std::string& case_path, bool json) {
  const model::Case c = io::read_case(case_path);
  const engine::build::System sys = engine::build::build_system(c, io::load_hydro(c));
  const auto result =
      engine::analysis::case_statics(c, sys, engine::analysis::static_options(c.analysis));
  const core::VecX zero = core::VecX::Zero(sys.size());
  if (json) {
    io::JsonWriter j;
    j.begin_object().key("bodies").begin_object();
    for (const auto* b : sys.bodies()) {
      const core::Vec6 p = position_in_degrees(result.q, b->offset());
      j.key(b->name()).begin_object().key("position").begin_array();
      for (int k = 0; k < 6; ++k) j.number(p(k));
      j.end_array();
      if (const auto* t = turret_of(sys, b->offset())) {
        const double phi = result.q(t->turret_offset()) * kDeg;
        j.key("turret").begin_object().key("turntable_yaw").number(phi);
        j.key("bearing_angle").number(phi - p(5)).end_object();
      }
      j.end_object();
    }
    j.end_object().key("lines").begin_object();
    for (const auto* l : sys.lines()) {
      const core::Vec3 f = l->force_b(result.q);
      j.key(l->name()).begin_object();
      j.key("tension_a").number(l->tension_a(result.q));
      j.key("tension_b").number(l->tension_b(result.q));
      j.key("force_b").begin_array();
      for (int k = 0; k < 3; ++k) j.number(f(k));
      j.end_array();
      j.key("suspended_length").number(l->suspended_length(result.q));
      if (const auto m = l->end_moment_a(result.q)) j.key("moment_a").number(*m);
      if (const auto m = l->end_moment_b(result.q)) j.key("moment_b").number(*m);
      j.end_object();
    }
    j.end_object();
    j.key("connections").begin_object();
    for (const auto* s : sys.springs()) {
      j.key(s->name()).begin_object().key("tension").number(s->tension(result.q, zero));
      j.end_object();
    }
    j.end_object().end_object();
    std::cout << j.str() << '\n';
    return kOk;
  }
  std::printf("static equilibrium of %s (%d Newton iterations", c.name.c_str(), result.iterations);
  if (result.line_iterations > 0)
    std::printf("; %d of the lines alone at the bodies' trial points", result.line_iterations);
  std::printf(")\n");
  for (const auto* b : sys.bodies()) {
    const core::Vec6 p = position_in_degrees(result.q, b->offset());
    std::printf(
        "  body %-16s x %10.4f m  y %10.4f m  z %10.4f m  roll %8.4f  pitch %8.4f  "
        "yaw %9.4f deg\n",
        b->name().c_str(), p(0), p(1), p(2), p(3), p(4), p(5));
    if (const auto* t = turret_of(sys, b->offset())) {
      const double phi = result.q(t->turret_offset()) * kDeg;
      std::printf("  %-21s turntable yaw %9.4f deg  bearing angle %9.4f deg\n", "turret", phi,
                  phi - p(5));
    }
  }
  for (const auto* l : sys.lines()) {
    std::printf("  line %-16s tension_a %14.6g N  tension_b %14.6g N  suspended %10.3f m\n",
                l->name().c_str(), l->tension_a(result.q), l->tension_b(result.q),
                l->suspended_length(result.q));
    if (const auto m = l->end_moment_a(result.q)) std::printf("%24s moment_a %14.6g N m\n", "", *m);
    if (const auto m = l->end_moment_b(result.q)) std::printf("%24s moment_b %14.6g N m\n", "", *m);
  }
  for (const auto* s : sys.springs()) {
    std::printf("  connection %-10s tension %14.6g N\n", s->name().c_str(),
                s->tension(result.q, zero));
  }
  for (const auto& n : result.neutral)
    std::printf("  note: %s has no restoring; held\n", n.c_str());
  return kOk;
}

}  // namespace floatsweep::scheduler::cli
