// The dissertation's turret FPSO in 6,000 ft (chapter V) as shipped:
// campaigns/examples/fpso-turret.yaml and the hurricane of campaigns/bench/fpso-hurricane.yaml.
// Checked against references the engine does not compute: the design pretension of the
// dissertation's table 5.2 (1,201 kN, which fixed the anchor radius by an elastic catenary
// worked outside the engine, docs/validation.md); the symmetries of the 4 x 3 line pattern;
// the roll and pitch periods in closed form from the case's own mass, added mass, hydrostatics
// and damping; and a short run in the hurricane.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "engine/analysis/run_case.hpp"
#include "engine/analysis/statics.hpp"
#include "engine/build/build_system.hpp"
#include "io/case_reader.hpp"
#include "io/hydro_library.hpp"

namespace fs = floatsweep;

namespace {

const std::string kRoot = std::string(FLOATSWEEP_SOURCE_DIR) + "/campaigns";
constexpr double kPretension_n = 1201.0e3;  // the dissertation's table 5.2

// A shipped case with its analysis (the file's last top-level key) replaced.
fs::model::Case shipped(const std::string& folder, const std::string& file,
                        const std::string& analysis) {
  std::ifstream in(kRoot + "/" + folder + "/" + file);
  std::stringstream text;
  text << in.rdbuf();
  std::string yaml = text.str();
  const auto at = yaml.find("\nanalysis:");
  EXPECT_NE(at, std::string::npos) << file;
  yaml = yaml.substr(0, at + 1) + "analysis: " + analysis + "\n";
  return fs::io::parse_case(yaml, file, kRoot + "/" + folder);
}

fs::model::Case example(const std::string& analysis) {
  return shipped("examples", "fpso-turret.yaml", analysis);
}

double rel(double a, double b) {
  return std::abs(a - b) / std::abs(b);
}

TEST(FpsoTurret, StaticPretensionAndTheLinesSymmetry) {
  const auto c = example("{type: static}");
  ASSERT_EQ(c.lines.size(), 12u);
  const auto sys = fs::engine::build::build_system(c);
  const auto res = fs::engine::analysis::solve_statics(sys, sys.initial_q());
  const auto& lines = sys.lines();
  std::printf("[fpso] statics in %d iterations; fairlead tensions (kN):", res.iterations);
  for (const auto& l : lines) std::printf(" %.2f", l->tension_b(res.q) / 1e3);
  std::printf("\n");
  for (const auto& l : lines) EXPECT_LT(rel(l->tension_b(res.q), kPretension_n), 0.01) << l->name();

  // Lines e1 e2 e3, n1 ..., w1 ..., s1 ...: group g, line k at (90 g + 5 (k - 1)) deg.
  auto t = [&](int g, int k) { return lines[3 * g + k]->tension_b(res.q); };
  for (int g = 0; g < 4; ++g) {
    // the lines 5 deg either side of a group's centre mirror each other about its axis
    // (E and W about the hull's centre line; N and S about the turret's athwartship line
    // only as far as the hull's trim, below, allows)
    if (g == 0 || g == 2) {
      EXPECT_LT(rel(t(g, 0), t(g, 2)), 1e-9) << g;
    }
    // every group carries the same: the turret moves only by the hull's small trim
    for (int k = 0; k < 3; ++k) EXPECT_LT(rel(t(g, k), t(0, 1)), 1e-4) << g << " " << k;
  }
  // N and S are mirror images about the centre line: n1 = s3, n2 = s2, n3 = s1
  for (int k = 0; k < 3; ++k) EXPECT_LT(rel(t(1, k), t(3, 2 - k)), 1e-9) << k;
  // the pattern's symmetry about the centre line: no sway, roll or turntable yaw
  EXPECT_LT(std::abs(res.q(1)), 1e-6);
  EXPECT_LT(std::abs(res.q(3)), 1e-9);
  EXPECT_LT(std::abs(res.q(6)), 1e-9);
  // the lines' pull sinks the hull: ~14 MN on a water plane of 1.35e8 N/m (~0.1 m)
  EXPECT_LT(res.q(2), -0.05);
  EXPECT_GT(res.q(2), -0.2);
}

// The decay's mean period (s) of `dof` released from `offset_deg`.
double decay_period_s(const std::string& dof, double offset_deg, double duration_s) {
  const auto c =
      example("{type: decay, body: fpso, dof: " + dof + ", offset: " + std::to_string(offset_deg) +
              ", duration: " + std::to_string(duration_s) + ", time_step: 0.1}");
  const auto out = fs::engine::analysis::run_case(c, fs::io::load_hydro(c), "fpso");
  EXPECT_EQ(out.results.status, fs::core::CaseStatus::done) << out.results.error;
  for (const auto& t : out.results.tables)
    for (const auto& s : t.scalars)
      if (t.path == "decay" && s.name == "mean_period") return s.values.front();
  ADD_FAILURE() << "no decay table";
  return 0.0;
}

// Roll and pitch in closed form, T = 2 pi sqrt(I/C) / sqrt(1 - zeta^2), from the case's own
// numbers. I: the inertia about the reference point (the cog's m z_G^2 included) plus the
// added inertia, less what the free surge or sway takes of it through the cog's height (the
// 2 x 2 sway-roll or surge-pitch system with no horizontal stiffness: (m z_G)^2 / (m + A)).
// C: the hydrostatic matrix, the weight's -m g z_G at the cog, and the lines' vertical pull
// F_v acting at the turret's depth d below the reference point (F_v d, as a weight hung
// there), F_v = -C33 z from the static sinkage (buoyancy equals weight). zeta: the linear
// damping B / (2 sqrt(C I)). The line stiffness and the trim's couplings are left out (well
// under the 0.5 % allowed).
TEST(FpsoTurret, RollAndPitchPeriodsMatchTheClosedForms) {
  const auto c = example("{type: static}");
  const auto& b = c.bodies.front();
  const double m = b.mass_kg, g = c.environment.gravity_m_s2, zg = b.cog_m.z();
  const auto sys = fs::engine::build::build_system(c);
  const auto res = fs::engine::analysis::solve_statics(sys, sys.initial_q());
  const double fv = -b.hydrostatic_matrix(2, 2) * res.q(2);
  const double depth = -b.turret->point_m.z();
  struct Mode {
    const char* dof;
    int i, horizontal;
    double offset_deg, duration_s;
  };
  for (const Mode& k : {Mode{"roll", 3, 1, 3.0, 120.0}, Mode{"pitch", 4, 0, 1.0, 90.0}}) {
    const double inertia = b.inertia_cog_kg_m2(k.i - 3, k.i - 3) + m * zg * zg +
                           b.added_mass(k.i, k.i) -
                           (m * zg) * (m * zg) / (m + b.added_mass(k.horizontal, k.horizontal));
    const double restoring = b.hydrostatic_matrix(k.i, k.i) - m * g * zg + fv * depth;
    const double zeta = b.linear_damping(k.i, k.i) / (2.0 * std::sqrt(restoring * inertia));
    const double closed =
        2.0 * std::numbers::pi * std::sqrt(inertia / restoring) / std::sqrt(1.0 - zeta * zeta);
    const double decay = decay_period_s(k.dof, k.offset_deg, k.duration_s);
    std::printf("[fpso] %s period %.3f s, closed form %.3f s (zeta %.3f)\n", k.dof, decay, closed,
                zeta);
    EXPECT_LT(rel(decay, closed), 0.005) << k.dof;
  }
}

// Surge: the period of a small decay against 2 pi sqrt((m + A11) / K11), K11 the secant
// stiffness of the case's own offset test over the decay's amplitude (the lines' mass and
// added mass, about 1 % of the hull's, left out).
TEST(FpsoTurret, SurgePeriodMatchesTheOffsetStiffness) {
  const double amplitude_m = 5.0;
  const auto offset = example("{type: offset, body: fpso, dof: surge, offsets: [0, 5]}");
  const auto out =
      fs::engine::analysis::run_case(offset, fs::io::load_hydro(offset), "fpso-offset");
  ASSERT_EQ(out.results.status, fs::core::CaseStatus::done) << out.results.error;
  std::vector<double> force;
  for (const auto& t : out.results.tables)
    for (const auto& col : t.columns)
      if (t.path == "offset" && col.name == "restoring_force") force = col.values;
  ASSERT_EQ(force.size(), 2u);
  const double k11 = (force[1] - force[0]) / amplitude_m;
  const auto& b = offset.bodies.front();
  const double closed = 2.0 * std::numbers::pi * std::sqrt((b.mass_kg + b.added_mass(0, 0)) / k11);
  const auto c = example(
      "{type: decay, body: fpso, dof: surge, offset: 5, duration: 3000, "
      "time_step: 0.5}");
  const auto decay = fs::engine::analysis::run_case(c, fs::io::load_hydro(c), "fpso-surge");
  ASSERT_EQ(decay.results.status, fs::core::CaseStatus::done) << decay.results.error;
  double period = 0.0;
  for (const auto& t : decay.results.tables)
    for (const auto& s : t.scalars)
      if (t.path == "decay" && s.name == "mean_period") period = s.values.front();
  std::printf("[fpso] surge K11 %.1f N/m, period %.1f s, closed form %.1f s\n", k11, period,
              closed);
  EXPECT_LT(rel(period, closed), 0.01);
}

// 60 s of the 3-hour hurricane bench: the hull yawed to its static heading in the wind and
// current, the turntable held by its lines (they do not twist with the hull), the mooring
// lines' tensions under their breaking loads, the 13 risers' mean top tensions in the
// 900-4,400 kN the dissertation's risers span (fpso-6000ft.md).
TEST(FpsoTurret, HurricaneRunsAMinute) {
  const auto c = shipped("bench", "fpso-hurricane.yaml",
                         "{type: dynamic, duration: 60, time_step: 0.1, ramp: 30}");
  ASSERT_EQ(c.lines.size(), 25u);
  const auto out = fs::engine::analysis::run_case(c, fs::io::load_hydro(c), "fpso-hurricane");
  ASSERT_EQ(out.results.status, fs::core::CaseStatus::done) << out.results.error;
  double hull_yaw = 0.0, turntable_yaw = 1.0, max_mooring = 0.0;
  double riser_low = 1e12, riser_high = 0.0;
  int risers = 0;
  for (const auto& ch : out.results.channels) {
    const auto& st = ch.statistics;
    if (ch.name == "bodies/fpso/yaw") hull_yaw = st.mean;
    if (ch.name == "bodies/fpso/turret_yaw") turntable_yaw = std::abs(st.mean);
    if (ch.name.rfind("lines/", 0) != 0 || ch.name.find("/tension_b") == std::string::npos)
      continue;
    if (ch.name[6] == 'r') {  // risers r01 ... r13
      ++risers;
      riser_low = std::min(riser_low, st.mean);
      riser_high = std::max(riser_high, st.mean);
    } else {
      max_mooring = std::max(max_mooring, st.max);
    }
  }
  std::printf(
      "[fpso] hurricane minute: hull yaw %.2f deg, turntable %.4f deg, mooring max %.0f kN, "
      "riser means %.0f-%.0f kN\n",
      hull_yaw * 180 / std::numbers::pi, turntable_yaw * 180 / std::numbers::pi, max_mooring / 1e3,
      riser_low / 1e3, riser_high / 1e3);
  EXPECT_GT(std::abs(hull_yaw), 0.02);  // the hull turned (about 7 deg)
  EXPECT_LT(turntable_yaw, 0.1 * std::abs(hull_yaw));
  EXPECT_GT(max_mooring, kPretension_n);
  EXPECT_LT(max_mooring, 6.421e6);  // the polyester's MBL, the lowest of the line
  EXPECT_EQ(risers, 13);
  EXPECT_GT(riser_low, 900e3);
  EXPECT_LT(riser_high, 4400e3);
}

}  // namespace
