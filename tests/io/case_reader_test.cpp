// io/case_reader: a full valid case lands in the Model; malformed cases fail with the
// right file, line, column, key path and message.

#include "io/case_reader.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "io/text_file.hpp"
#include "tests/io/case_text_edit.hpp"

namespace floatsweep::io {
namespace {

const std::string kDataDir = std::string(FLOATSWEEP_SOURCE_DIR) + "/tests/io/data";
constexpr double kPi = std::numbers::pi;

// A small valid case that the malformed tests below each break in one place.
const std::string kBase = R"(floatsweep: 1
name: small
environment:
  water_depth: 100
bodies:
  - name: fpso
    mass: 1.0e6
    radii_of_gyration: [10, 20, 20]
  - name: shuttle
    mass: 5.0e5
    radii_of_gyration: [5, 10, 10]
line_types:
  - {name: chain, diameter: 0.1, mass_per_length: 100, ea: 1.0e8}
lines:
  - name: ml1
    end_a: {anchor: [300, 0, -100]}
    end_b: {body: fpso, point: [10, 0, -5]}
    segments:
      - {type: chain, length: 350, elements: 10}
connections:
  - name: hawser
    kind: spring
    a: {body: fpso, point: [-50, 0, 2]}
    b: {body: shuttle, point: [50, 0, 2]}
    stiffness: 1868
    unstretched_length: 30
analysis:
  type: dynamic
  duration: 100
  time_step: 0.1
)";

// kBase with the first `from` replaced by `to`.
std::string edit(const std::string& from, const std::string& to, std::string text = kBase) {
  return testing::replaced(std::move(text), from, to);
}

using testing::line_of;
// column of `sub` within the first line containing `needle` (1-based)
int column_of(const std::string& text, const std::string& needle, const std::string& sub) {
  const auto pos = text.find(needle);
  const auto line_start = text.rfind('\n', pos);
  const auto start = line_start == std::string::npos ? 0 : line_start + 1;
  return static_cast<int>(pos - start + needle.find(sub)) + 1;
}

core::InputError error_of(const std::string& text) {
  return testing::case_error_of(text, kDataDir);
}

#define EXPECT_CONTAINS(haystack, needle) \
  EXPECT_NE(std::string(haystack).find(needle), std::string::npos) << "in: " << (haystack)

// ------------------------------------------------------------------ valid cases

TEST(CaseReader, FullCaseLandsInTheModel) {
  const model::Case c = read_case(kDataDir + "/full_case.yaml");
  EXPECT_EQ(c.source_file, kDataDir + "/full_case.yaml");
  EXPECT_EQ(c.source_text, read_text_file(kDataDir + "/full_case.yaml"));
  EXPECT_EQ(c.name, "fpso-shuttle-tandem");

  const auto& env = c.environment;
  EXPECT_DOUBLE_EQ(env.water_depth_m, 1828.8);
  EXPECT_EQ(env.waves.spectrum, model::WaveSpectrum::jonswap);
  EXPECT_DOUBLE_EQ(env.waves.hs_m, 12.19);
  EXPECT_DOUBLE_EQ(env.waves.gamma, 2.5);
  EXPECT_EQ(env.waves.normalisation, model::WaveNormalisation::exact);
  EXPECT_DOUBLE_EQ(env.waves.heading_deg, 180.0);
  EXPECT_DOUBLE_EQ(env.waves.omega_max_rad_s, 1.2);
  EXPECT_EQ(env.waves.components, 100);
  EXPECT_EQ(env.wind.spectrum, model::WindSpectrum::api);
  EXPECT_DOUBLE_EQ(env.wind.speed_m_s, 41.12);
  EXPECT_EQ(env.wind.seed, 2u);
  ASSERT_EQ(env.current.profile.size(), 4u);
  EXPECT_DOUBLE_EQ(env.current.profile[2].depth_m, 91.44);
  EXPECT_DOUBLE_EQ(env.current.profile[2].speed_m_s, 0.0914);

  ASSERT_EQ(c.hydro.size(), 1u);
  EXPECT_EQ(c.hydro[0].wamit_path, kDataDir + "/hydro/tandem");

  ASSERT_EQ(c.bodies.size(), 2u);
  const auto& fpso = c.bodies[0];
  EXPECT_EQ(fpso.hydro.set, "tandem");
  EXPECT_EQ(fpso.hydrostatics, model::HydrostaticsSource::wamit);
  EXPECT_DOUBLE_EQ(fpso.cog_m.z(), -4.77);
  EXPECT_DOUBLE_EQ(fpso.inertia_cog_kg_m2(0, 0), 2.397e8 * 14.77 * 14.77);
  EXPECT_DOUBLE_EQ(fpso.inertia_cog_kg_m2(2, 2), 2.397e8 * 79.30 * 79.30);
  EXPECT_DOUBLE_EQ(fpso.inertia_cog_kg_m2(0, 1), 0.0);
  EXPECT_DOUBLE_EQ(*fpso.displaced_volume_m3, 8029.2);
  EXPECT_EQ(fpso.wind.model, model::HullLoadModel::table);
  EXPECT_EQ(fpso.wind.table_path, kDataDir + "/coeffs/fpso-wind.csv");
  EXPECT_DOUBLE_EQ(fpso.current.draft_m, 20.6);
  EXPECT_DOUBLE_EQ(fpso.stiffness(5, 5), 98340000.0);
  ASSERT_EQ(fpso.loads.size(), 3u);
  EXPECT_EQ(fpso.loads[1].kind, model::AppliedLoadKind::harmonic);
  EXPECT_DOUBLE_EQ(fpso.loads[1].value[0], 1.0e5);
  EXPECT_DOUBLE_EQ(fpso.loads[1].period_s, 100.0);
  EXPECT_EQ(fpso.loads[2].kind, model::AppliedLoadKind::time_series);
  ASSERT_EQ(fpso.loads[2].time_s.size(), 3u);
  EXPECT_DOUBLE_EQ(fpso.loads[2].series[1][5], 2.0e6);

  const auto& shuttle = c.bodies[1];
  EXPECT_EQ(shuttle.where.line, 75);
  EXPECT_EQ(shuttle.where.column, 5);
  EXPECT_EQ(shuttle.where.key_path, "bodies[1]");
  EXPECT_EQ(shuttle.hydro.body, 2);
  EXPECT_DOUBLE_EQ(shuttle.inertia_cog_kg_m2(1, 1), 5.0e11);
  EXPECT_DOUBLE_EQ(shuttle.position[0], -340.0);
  EXPECT_DOUBLE_EQ(shuttle.position[5], kPi);  // 180 deg
  EXPECT_EQ(shuttle.hydrostatics, model::HydrostaticsSource::matrix);
  EXPECT_DOUBLE_EQ(shuttle.hydrostatic_matrix(4, 4), 1.5e11);
  EXPECT_EQ(shuttle.wind.model, model::HullLoadModel::coefficient);
  EXPECT_DOUBLE_EQ(shuttle.wind.coefficient, 2671.6);
  EXPECT_DOUBLE_EQ(shuttle.wind.centre_m.z(), 20.0);
  EXPECT_EQ(shuttle.fixed_dofs, (std::array<bool, 6>{false, false, true, true, true, false}));

  ASSERT_EQ(c.line_types.size(), 2u);
  EXPECT_DOUBLE_EQ(*c.line_types[0].mbl_n, 6.515e6);
  EXPECT_DOUBLE_EQ(c.line_types[0].cd_normal, 2.4);
  EXPECT_FALSE(c.line_types[1].weight_in_water_n_m.has_value());
  EXPECT_DOUBLE_EQ(c.line_types[1].cd_normal, 0.0);  // default
  EXPECT_DOUBLE_EQ(c.line_types[1].ei_n_m2, 0.0);

  ASSERT_EQ(c.lines.size(), 3u);
  EXPECT_EQ(c.lines[0].end_a.kind, model::LineEndKind::anchor);
  EXPECT_DOUBLE_EQ(c.lines[0].end_a.point_m.z(), -1828.8);
  EXPECT_EQ(c.lines[0].end_b.body, "fpso");
  ASSERT_EQ(c.lines[0].segments.size(), 3u);
  EXPECT_EQ(c.lines[0].segments[1].type, "polyester");
  EXPECT_EQ(c.lines[0].segments[1].elements, 20);
  EXPECT_EQ(c.lines[0].segments[1].where.key_path, "lines[0].segments[1]");
  const auto& pres = c.lines[1].end_b;
  EXPECT_EQ(pres.kind, model::LineEndKind::prescribed);
  EXPECT_TRUE(pres.prescribed_harmonic);
  EXPECT_DOUBLE_EQ(pres.amplitude_m.x(), 5.0);
  EXPECT_NEAR(pres.phase_rad, kPi / 6, 1e-15);
  const auto& file_end = c.lines[2].end_b;
  EXPECT_FALSE(file_end.prescribed_harmonic);
  ASSERT_EQ(file_end.time_s.size(), 3u);
  EXPECT_DOUBLE_EQ(file_end.offsets_m[1].z(), 0.1);

  ASSERT_EQ(c.connections.size(), 2u);
  EXPECT_EQ(c.connections[0].b.body, "shuttle");
  EXPECT_TRUE(c.connections[0].tension_only);
  EXPECT_FALSE(c.connections[1].tension_only);
  EXPECT_TRUE(c.connections[1].b.is_anchor);
  EXPECT_DOUBLE_EQ(c.connections[1].b.point_m.x(), -600.0);

  ASSERT_EQ(c.added_mass_coupling.size(), 1u);
  EXPECT_DOUBLE_EQ(c.added_mass_coupling[0].matrix(1, 1), 2.0e6);

  const auto& an = c.analysis;
  EXPECT_EQ(an.type, model::AnalysisType::dynamic);
  EXPECT_DOUBLE_EQ(an.duration_s, 10800.0);
  EXPECT_DOUBLE_EQ(an.output_interval_s, 0.5);
  EXPECT_EQ(an.wave_drift, model::WaveDrift::newman);
  EXPECT_DOUBLE_EQ(an.rho_infinity, 0.8);
  EXPECT_EQ(an.newton_max_iterations, 30);
}

TEST(CaseReader, DefaultsApplied) {
  const model::Case c = parse_case(kBase, "case.yaml", kDataDir);
  EXPECT_EQ(c.source_file, "case.yaml");
  EXPECT_DOUBLE_EQ(c.environment.water_density_kg_m3, 1025.0);
  EXPECT_DOUBLE_EQ(c.environment.gravity_m_s2, 9.80665);
  EXPECT_EQ(c.environment.waves.spectrum, model::WaveSpectrum::none);
  EXPECT_DOUBLE_EQ(c.environment.seabed.stiffness_pa_per_m, 3.0e6);
  EXPECT_TRUE(c.environment.current.profile.empty());
  EXPECT_DOUBLE_EQ(c.bodies[0].inertia_cog_kg_m2(1, 1), 1.0e6 * 400.0);
  EXPECT_EQ(c.bodies[0].hydrostatics, model::HydrostaticsSource::none);
  EXPECT_TRUE(c.bodies[0].position.isZero());
  EXPECT_TRUE(c.connections[0].tension_only);
  EXPECT_DOUBLE_EQ(c.connections[0].damping_n_s_m, 0.0);
  EXPECT_DOUBLE_EQ(model::output_interval_s(c.analysis), 0.1);  // every step
  EXPECT_DOUBLE_EQ(c.analysis.ramp_s, 0.0);
  EXPECT_EQ(c.analysis.interaction, model::Interaction::combined);
  EXPECT_EQ(c.analysis.wave_drift, model::WaveDrift::none);
  // kBase has a line: numerical damping of its axial modes and a Newton tolerance measured
  // against the line's tension by default (1 and 1e-8 without lines)
  ASSERT_FALSE(c.lines.empty());
  EXPECT_DOUBLE_EQ(c.analysis.rho_infinity, 0.8);
  EXPECT_DOUBLE_EQ(c.analysis.newton_tolerance, 1e-6);
  EXPECT_TRUE(c.analysis.newton_reuse_tangent);
  EXPECT_EQ(c.analysis.newton_solver, model::NewtonSolver::arrow);
  EXPECT_EQ(c.analysis.newton_max_iterations, 25);
}

// Without lines: the trapezoidal rule and the bodies' tighter Newton tolerance.
TEST(CaseReader, DefaultsWithoutLines) {
  const std::string lines_block = kBase.substr(
      kBase.find("line_types:"), kBase.find("connections:") - kBase.find("line_types:"));
  const model::Case c = parse_case(edit(lines_block, ""), "case.yaml", kDataDir);
  ASSERT_TRUE(c.lines.empty());
  EXPECT_DOUBLE_EQ(c.analysis.rho_infinity, 1.0);
  EXPECT_DOUBLE_EQ(c.analysis.newton_tolerance, 1e-8);
}

// kBase with Morison strips as the fpso's current load (`strips` is the text of the list).
std::string with_strips(const std::string& strips, const std::string& extra = "") {
  return edit("    radii_of_gyration: [10, 20, 20]\n",
              "    radii_of_gyration: [10, 20, 20]\n    current:\n      model: morison\n" + extra +
                  "      strips:\n" + strips);
}

const std::string kStrips =
    "        - {z_top: 10.0, z_bottom: -4.0, diameter: 6.5, cd: 0.6}\n"
    "        - {z_top: -12.0, z_bottom: -120.0, diameter: 9.4, cd: 0.55}\n";

TEST(CaseReader, MorisonStripsLandInTheModel) {
  const model::Case c =
      parse_case(with_strips(kStrips, "      centre: [1.5, -2]\n"), "case.yaml", kDataDir);
  const auto& h = c.bodies[0].current;
  EXPECT_EQ(h.model, model::HullLoadModel::morison);
  ASSERT_EQ(h.strips.size(), 2u);
  EXPECT_DOUBLE_EQ(h.strips[0].z_top_m, 10.0);
  EXPECT_DOUBLE_EQ(h.strips[0].z_bottom_m, -4.0);
  EXPECT_DOUBLE_EQ(h.strips[1].diameter_m, 9.4);
  EXPECT_DOUBLE_EQ(h.strips[1].cd, 0.55);
  EXPECT_EQ(h.centre_m, core::Vec3(1.5, -2.0, 0.0));
  EXPECT_TRUE(
      parse_case(with_strips(kStrips), "case.yaml", kDataDir).bodies[0].current.centre_m.isZero());
}

TEST(CaseReader, WaveDefaultsByspectrum) {
  const std::string waves =
      "  water_depth: 100\n  waves: {spectrum: jonswap, hs: 5, tp: 10, heading: 90}\n";
  auto c = parse_case(edit("  water_depth: 100\n", waves), "case.yaml", kDataDir);
  EXPECT_DOUBLE_EQ(c.environment.waves.gamma, 3.3);
  EXPECT_EQ(c.environment.waves.normalisation, model::WaveNormalisation::exact);
  EXPECT_DOUBLE_EQ(c.environment.waves.omega_min_rad_s, 0.2);
  EXPECT_DOUBLE_EQ(c.environment.waves.omega_max_rad_s, 2.0);
  EXPECT_EQ(c.environment.waves.components, 100);
  EXPECT_EQ(c.environment.waves.seed, 1u);
  c = parse_case(edit("  water_depth: 100\n",
                      "  water_depth: 100\n  waves: {spectrum: regular, height: 2, period: 12, "
                      "heading: 180}\n"),
                 "case.yaml", kDataDir);
  EXPECT_EQ(c.environment.waves.spectrum, model::WaveSpectrum::regular);
  EXPECT_DOUBLE_EQ(c.environment.waves.period_s, 12.0);
}

TEST(CaseReader, JonswapNormalisationDnv) {
  const auto c = parse_case(edit("  water_depth: 100\n",
                                 "  water_depth: 100\n  waves: {spectrum: jonswap, hs: 5, tp: 10, "
                                 "heading: 90, gamma: 7, normalisation: dnv}\n"),
                            "case.yaml", kDataDir);
  EXPECT_EQ(c.environment.waves.normalisation, model::WaveNormalisation::dnv);
  EXPECT_DOUBLE_EQ(c.environment.waves.gamma, 7.0);
}

TEST(CaseReader, DecayOffsetInDegreesForRotations) {
  const std::string decay = "  type: decay\n  body: shuttle\n  dof: pitch\n  offset: 5\n";
  const auto c = parse_case(edit("  type: dynamic\n", decay), "case.yaml", kDataDir);
  EXPECT_EQ(c.analysis.type, model::AnalysisType::decay);
  EXPECT_EQ(c.analysis.decay_body, "shuttle");
  EXPECT_EQ(c.analysis.decay_dof, 4);
  EXPECT_NEAR(c.analysis.decay_offset, 5.0 * kPi / 180.0, 1e-15);
}

TEST(CaseReader, StaticNeedsNoTime) {
  const auto c =
      parse_case(edit("  type: dynamic\n  duration: 100\n  time_step: 0.1\n", "  type: static\n"),
                 "case.yaml", kDataDir);
  EXPECT_EQ(c.analysis.type, model::AnalysisType::statics);
}

TEST(CaseReader, LinesWithoutBodies) {
  const std::string text = R"(floatsweep: 1
name: one-line
environment: {water_depth: 320}
line_types:
  - {name: chain, diameter: 0.1, mass_per_length: 100, ea: 1.0e8}
lines:
  - name: alone
    end_a: {anchor: [853.87, 0.0, -320.0]}
    end_b: {prescribed: {point: [5.2, 0, -70], harmonic: {amplitude: [5, 0, 0], period: 100}}}
    segments: [{type: chain, length: 902.2, elements: 20}]
analysis: {type: dynamic, duration: 200, time_step: 0.05}
)";
  const auto c = parse_case(text, "case.yaml", kDataDir);
  EXPECT_TRUE(c.bodies.empty());
  EXPECT_DOUBLE_EQ(c.lines[0].end_b.phase_rad, 0.0);
}

// ------------------------------------------------------------------ malformed cases

TEST(CaseReaderErrors, MissingKeyAtTheParentMapping) {
  const std::string text = edit("    mass: 1.0e6\n", "");
  const auto e = error_of(text);
  EXPECT_EQ(e.where().file, "case.yaml");
  EXPECT_EQ(e.where().line, line_of(text, "- name: fpso"));
  EXPECT_EQ(e.where().column, 5);
  EXPECT_EQ(e.where().key_path, "bodies[0]");
  EXPECT_EQ(e.expected(), "key 'mass' (kg)");
  EXPECT_EQ(e.found(), "nothing");
}

TEST(CaseReaderErrors, UnknownKeyWithSuggestion) {
  const std::string text = edit("    mass: 1.0e6", "    mas: 1.0e6");
  const auto e = error_of(text);
  EXPECT_EQ(e.where().line, line_of(text, "mas: 1.0e6"));
  EXPECT_EQ(e.where().column, 5);
  EXPECT_EQ(e.where().key_path, "bodies[0].mas");
  EXPECT_CONTAINS(e.expected(), "one of: name, hydro, mass");
  EXPECT_CONTAINS(e.expected(), "did you mean 'mass'?");
  EXPECT_EQ(e.found(), "'mas'");
}

TEST(CaseReaderErrors, UnknownTopLevelKey) {
  const std::string text = edit("environment:", "enviroment:");
  const auto e = error_of(text);
  EXPECT_EQ(e.where().line, 3);
  EXPECT_EQ(e.where().key_path, "enviroment");
  EXPECT_CONTAINS(e.expected(), "did you mean 'environment'?");
}

TEST(CaseReaderErrors, WrongType) {
  std::string text = edit("mass: 1.0e6", "mass: heavy");
  auto e = error_of(text);
  EXPECT_EQ(e.where().line, line_of(text, "mass: heavy"));
  EXPECT_EQ(e.where().column, column_of(text, "mass: heavy", "heavy"));
  EXPECT_EQ(e.where().key_path, "bodies[0].mass");
  EXPECT_EQ(e.expected(), "a positive number (kg)");
  EXPECT_EQ(e.found(), "'heavy'");
  text = edit("mass: 1.0e6", "mass: [1, 2]");
  EXPECT_EQ(error_of(text).found(), "a list");
}

TEST(CaseReaderErrors, NegativeMass) {
  const std::string text = edit("mass: 5.0e5", "mass: -5");
  const auto e = error_of(text);
  EXPECT_EQ(e.where().line, line_of(text, "mass: -5"));
  EXPECT_EQ(e.where().column, column_of(text, "mass: -5", "-5"));
  EXPECT_EQ(e.where().key_path, "bodies[1].mass");
  EXPECT_CONTAINS(e.expected(), "positive");
  EXPECT_EQ(e.found(), "'-5'");
}

TEST(CaseReaderErrors, NonPositiveTimeStep) {
  const std::string text = edit("time_step: 0.1", "time_step: 0");
  const auto e = error_of(text);
  EXPECT_EQ(e.where().line, line_of(text, "time_step: 0"));
  EXPECT_EQ(e.where().column, 14);
  EXPECT_EQ(e.where().key_path, "analysis.time_step");
  EXPECT_EQ(e.expected(), "a positive number (s)");
}

TEST(CaseReaderErrors, OutputIntervalNotAMultiple) {
  const std::string text =
      edit("  time_step: 0.1\n", "  time_step: 0.1\n  output_interval: 0.25\n");
  const auto e = error_of(text);
  EXPECT_EQ(e.where().line, line_of(text, "output_interval"));
  EXPECT_EQ(e.where().key_path, "analysis.output_interval");
  EXPECT_CONTAINS(e.expected(), "whole multiple of the time step 0.1 s (e.g. 0.2 s or 0.3 s)");
  EXPECT_EQ(e.found(), "0.25 s");
}

TEST(CaseReaderErrors, SpringToAMissingBody) {
  const std::string text = edit("b: {body: shuttle", "b: {body: shutle");
  const auto e = error_of(text);
  EXPECT_EQ(e.where().line, line_of(text, "shutle"));
  EXPECT_EQ(e.where().column, column_of(text, "b: {body: shutle", "shutle"));
  EXPECT_EQ(e.where().key_path, "connections[0].b.body");
  EXPECT_CONTAINS(e.expected(), "the name of a body (fpso, shuttle)");
  EXPECT_CONTAINS(e.expected(), "did you mean 'shuttle'?");
  EXPECT_EQ(e.found(), "'shutle'");
}

TEST(CaseReaderErrors, UnreadableCsvIsLocatedAtItsKey) {
  const std::string text = edit("    radii_of_gyration: [5, 10, 10]\n",
                                "    radii_of_gyration: [5, 10, 10]\n"
                                "    loads:\n      - {time_series: loads/missing.csv}\n");
  const auto e = error_of(text);
  EXPECT_EQ(e.where().file, "case.yaml");
  EXPECT_EQ(e.where().line, line_of(text, "missing.csv"));
  EXPECT_EQ(e.where().column, column_of(text, "{time_series: loads/missing.csv", "loads/"));
  EXPECT_EQ(e.where().key_path, "bodies[1].loads[0].time_series");
  EXPECT_EQ(e.expected(), "a readable CSV file");
  EXPECT_EQ(e.found(), "cannot open '" + kDataDir + "/loads/missing.csv'");
}

TEST(CaseReaderErrors, CsvShortRowIsLocatedInTheCsv) {
  const std::string text = edit("    radii_of_gyration: [5, 10, 10]\n",
                                "    radii_of_gyration: [5, 10, 10]\n"
                                "    loads: [{time_series: short_row.csv}]\n");
  const auto e = error_of(text);
  EXPECT_EQ(e.where().file, kDataDir + "/short_row.csv");
  EXPECT_EQ(e.where().line, 3);
  EXPECT_EQ(e.where().key_path, "bodies[1].loads[0].time_series");
  EXPECT_EQ(e.expected(), "7 numbers");
  EXPECT_CONTAINS(e.found(), "4 values");
}

TEST(CaseReaderErrors, TimeSeriesMustCoverTheRun) {
  const std::string text = edit("  duration: 100", "  duration: 20000",
                                edit("    radii_of_gyration: [5, 10, 10]\n",
                                     "    radii_of_gyration: [5, 10, 10]\n"
                                     "    loads: [{time_series: loads/fpso.csv}]\n"));
  const auto e = error_of(text);
  EXPECT_EQ(e.where().line, line_of(text, "loads/fpso.csv"));
  EXPECT_CONTAINS(e.expected(), "covering 0 to 20000 s");
  EXPECT_CONTAINS(e.found(), "times 0 to 10800 s");
}

TEST(CaseReaderErrors, YamlSyntaxError) {
  const std::string text =
      edit("radii_of_gyration: [10, 20, 20]", "radii_of_gyration: [10, 20, 20");
  const auto e = error_of(text);
  EXPECT_EQ(e.where().file, "case.yaml");
  EXPECT_GE(e.where().line, line_of(text, "[10, 20, 20"));
  EXPECT_GT(e.where().column, 0);
  EXPECT_EQ(e.expected(), "valid YAML");
  EXPECT_FALSE(e.found().empty());
}

TEST(CaseReaderErrors, DuplicateBodyName) {
  const std::string text = edit("name: shuttle", "name: fpso");
  const auto e = error_of(text);
  EXPECT_EQ(e.where().line, 9);
  EXPECT_EQ(e.where().column, 11);
  EXPECT_EQ(e.where().key_path, "bodies[1].name");
  EXPECT_CONTAINS(e.expected(), "used only once");
  EXPECT_EQ(e.found(), "'fpso' again");
}

TEST(CaseReaderErrors, DuplicateKeyInAMapping) {
  const std::string text = edit("    mass: 5.0e5\n", "    mass: 5.0e5\n    mass: 6.0e5\n");
  const auto e = error_of(text);
  EXPECT_EQ(e.where().line, line_of(text, "mass: 6.0e5"));
  EXPECT_EQ(e.where().key_path, "bodies[1].mass");
  EXPECT_EQ(e.expected(), "each key once in a mapping");
  EXPECT_CONTAINS(e.found(), "first at line 10");
}

TEST(CaseReaderErrors, AnchorAboveTheSurface) {
  const std::string text = edit("anchor: [300, 0, -100]", "anchor: [300, 0, 5]");
  const auto e = error_of(text);
  EXPECT_EQ(e.where().line, line_of(text, "[300, 0, 5]"));
  EXPECT_EQ(e.where().column, column_of(text, "[300, 0, 5]", "5]"));
  EXPECT_EQ(e.where().key_path, "lines[0].end_a.anchor[2]");
  EXPECT_CONTAINS(e.expected(), "at or below the sea surface");
  EXPECT_EQ(e.found(), "5 m");
}

TEST(CaseReaderErrors, AnchorBelowTheSeaFloor) {
  const auto e = error_of(edit("anchor: [300, 0, -100]", "anchor: [300, 0, -101]"));
  EXPECT_EQ(e.where().key_path, "lines[0].end_a.anchor[2]");
  EXPECT_CONTAINS(e.expected(), "not below the sea floor");
}

TEST(CaseReaderErrors, LineTooShortBetweenFixedEnds) {
  std::string text =
      edit("end_b: {body: fpso, point: [10, 0, -5]}", "end_b: {anchor: [0, 0, -100]}");
  text = edit("length: 350", "length: 250", text);
  const auto e = error_of(text);
  EXPECT_EQ(e.where().line, line_of(text, "- {type: chain"));  // the list itself
  EXPECT_EQ(e.where().key_path, "lines[0].segments");
  EXPECT_CONTAINS(e.expected(), "fixed ends 300 m apart");
  EXPECT_CONTAINS(e.expected(), "too short to reach its ends");
  EXPECT_CONTAINS(e.expected(), "reaches 275 m");
  EXPECT_EQ(e.found(), "250 m");
}

TEST(CaseReaderErrors, ZeroElements) {
  const std::string text = edit("elements: 10", "elements: 0");
  const auto e = error_of(text);
  EXPECT_EQ(e.where().line, line_of(text, "elements: 0"));
  EXPECT_EQ(e.where().column, column_of(text, "elements: 0", "0"));
  EXPECT_EQ(e.where().key_path, "lines[0].segments[0].elements");
  EXPECT_CONTAINS(e.expected(), "a whole number >= 1");
  EXPECT_EQ(e.found(), "'0'");
}

TEST(CaseReaderErrors, NegativeEA) {
  const std::string text = edit("ea: 1.0e8", "ea: -1.0e8");
  const auto e = error_of(text);
  EXPECT_EQ(e.where().line, 13);
  EXPECT_EQ(e.where().key_path, "line_types[0].ea");
  EXPECT_CONTAINS(e.expected(), "a positive number (N, axial stiffness)");
  EXPECT_EQ(e.found(), "'-1.0e8'");
}

TEST(CaseReaderErrors, UnknownSegmentType) {
  const auto e = error_of(edit("type: chain", "type: chian"));
  EXPECT_EQ(e.where().key_path, "lines[0].segments[0].type");
  EXPECT_CONTAINS(e.expected(), "the name of a line type (chain)");
}

TEST(CaseReaderErrors, UnknownDofInFixedDofs) {
  const std::string text =
      edit("    mass: 5.0e5\n", "    mass: 5.0e5\n    fixed_dofs: [heave, rool]\n");
  const auto e = error_of(text);
  EXPECT_EQ(e.where().line, line_of(text, "rool"));
  EXPECT_EQ(e.where().column, column_of(text, "[heave, rool]", "rool"));
  EXPECT_EQ(e.where().key_path, "bodies[1].fixed_dofs[1]");
  EXPECT_CONTAINS(e.expected(), "one of: surge, sway, heave, roll, pitch, yaw");
  EXPECT_CONTAINS(e.expected(), "did you mean 'roll'?");
}

TEST(CaseReaderErrors, DuplicateFixedDof) {
  const auto e =
      error_of(edit("    mass: 5.0e5\n", "    mass: 5.0e5\n    fixed_dofs: [heave, heave]\n"));
  EXPECT_EQ(e.where().key_path, "bodies[1].fixed_dofs[1]");
  EXPECT_EQ(e.found(), "'heave' again");
}

TEST(CaseReaderErrors, DecayKeysOnADynamicAnalysis) {
  const std::string text = edit("  time_step: 0.1\n", "  time_step: 0.1\n  dof: surge\n");
  const auto e = error_of(text);
  EXPECT_EQ(e.where().line, line_of(text, "dof: surge"));
  EXPECT_EQ(e.where().column, 3);
  EXPECT_EQ(e.where().key_path, "analysis.dof");
  EXPECT_CONTAINS(e.expected(),
                  "in a dynamic analysis (body, dof and offset are for type: decay or offset)");
}

TEST(CaseReaderErrors, DecayWithoutOffset) {
  const std::string text = edit("  type: dynamic\n", "  type: decay\n  body: fpso\n  dof: heave\n");
  const auto e = error_of(text);
  EXPECT_EQ(e.where().line, line_of(text, "type: decay"));
  EXPECT_EQ(e.where().key_path, "analysis");
  EXPECT_EQ(e.expected(), "key 'offset' (m)");
}

TEST(CaseReaderErrors, DecayOfAFixedDof) {
  std::string text =
      edit("  type: dynamic\n", "  type: decay\n  body: fpso\n  dof: heave\n  offset: 1\n");
  text = edit("    mass: 1.0e6\n", "    mass: 1.0e6\n    fixed_dofs: [heave]\n", text);
  const auto e = error_of(text);
  EXPECT_EQ(e.where().key_path, "analysis.dof");
  EXPECT_CONTAINS(e.expected(), "a DOF that is free on 'fpso'");
}

TEST(CaseReaderErrors, WrongFormatVersion) {
  const auto e = error_of(edit("floatsweep: 1", "floatsweep: 2"));
  EXPECT_EQ(e.where().line, 1);
  EXPECT_EQ(e.where().column, 13);
  EXPECT_EQ(e.where().key_path, "floatsweep");
  EXPECT_EQ(e.expected(), "format version 1");
  EXPECT_EQ(e.found(), "'2'");
}

TEST(CaseReaderErrors, NonSymmetricInertia) {
  const std::string text = edit("radii_of_gyration: [10, 20, 20]",
                                "inertia: [[1.0e8, 2.0e6, 0], [0, 4.0e8, 0], [0, 0, 4.0e8]]");
  const auto e = error_of(text);
  EXPECT_EQ(e.where().line, line_of(text, "inertia:"));
  EXPECT_EQ(e.where().key_path, "bodies[0].inertia[1][0]");
  EXPECT_EQ(e.where().column, column_of(text, "[0, 4.0e8, 0]", "0,"));
  EXPECT_CONTAINS(e.expected(), "a symmetric inertia matrix");
  EXPECT_EQ(e.found(), "0");
}

TEST(CaseReaderErrors, InertiaNotPositiveDefinite) {
  const auto e = error_of(
      edit("radii_of_gyration: [10, 20, 20]", "inertia: [[1, 2, 0], [2, 1, 0], [0, 0, 1]]"));
  EXPECT_EQ(e.where().key_path, "bodies[0].inertia");
  EXPECT_CONTAINS(e.expected(), "positive definite");
}

TEST(CaseReaderErrors, BothRadiiAndInertia) {
  const auto e = error_of(edit("    radii_of_gyration: [10, 20, 20]\n",
                               "    radii_of_gyration: [10, 20, 20]\n"
                               "    inertia: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]\n"));
  EXPECT_EQ(e.where().key_path, "bodies[0].inertia");
  EXPECT_EQ(e.found(), "both 'radii_of_gyration' and 'inertia'");
}

TEST(CaseReaderErrors, MissingAnalysis) {
  const std::string text = kBase.substr(0, kBase.find("analysis:"));
  const auto e = error_of(text);
  EXPECT_EQ(e.where().line, 1);
  EXPECT_EQ(e.where().key_path, "");
  EXPECT_CONTAINS(e.expected(), "key 'analysis'");
}

TEST(CaseReaderErrors, KeysForAnotherSpectrum) {
  const std::string text =
      edit("  water_depth: 100\n",
           "  water_depth: 100\n  waves:\n    spectrum: regular\n    height: 2\n    period: 10\n"
           "    heading: 0\n    hs: 3\n");
  const auto e = error_of(text);
  EXPECT_EQ(e.where().line, line_of(text, "hs: 3"));
  EXPECT_EQ(e.where().key_path, "environment.waves.hs");
  EXPECT_CONTAINS(e.expected(), "(keys of regular waves)");
}

TEST(CaseReaderErrors, GammaOutOfRange) {
  const auto e = error_of(edit("  water_depth: 100\n",
                               "  water_depth: 100\n  waves: {spectrum: jonswap, hs: 5, tp: 10, "
                               "heading: 0, gamma: 12}\n"));
  EXPECT_EQ(e.where().key_path, "environment.waves.gamma");
  EXPECT_EQ(e.expected(), "a number from 1 to 10");
}

TEST(CaseReaderErrors, GammaIsForJonswapOnly) {
  const auto e = error_of(edit("  water_depth: 100\n",
                               "  water_depth: 100\n  waves: {spectrum: pierson_moskowitz, hs: 5, "
                               "tp: 10, heading: 0, gamma: 2}\n"));
  EXPECT_EQ(e.where().key_path, "environment.waves.gamma");
  EXPECT_CONTAINS(e.expected(), "gamma and normalisation are JONSWAP's");
}

TEST(CaseReaderErrors, NormalisationOtherThanExactOrDnv) {
  const std::string text = edit("  water_depth: 100\n",
                                "  water_depth: 100\n  waves: {spectrum: jonswap, hs: 5, tp: 10, "
                                "heading: 0, normalisation: numerical}\n");
  const auto e = error_of(text);
  EXPECT_EQ(e.where().key_path, "environment.waves.normalisation");
  EXPECT_EQ(e.where().line, line_of(text, "normalisation: numerical"));
  EXPECT_EQ(e.where().column, column_of(text, "normalisation: numerical", "numerical"));
  EXPECT_EQ(e.expected(), "one of: exact, dnv");
}

TEST(CaseReaderErrors, NormalisationIsForJonswapOnly) {
  // Pierson-Moskowitz is exact in both forms; regular waves have no spectrum.
  std::string text = edit("  water_depth: 100\n",
                          "  water_depth: 100\n  waves: {spectrum: pierson_moskowitz, hs: 5, "
                          "tp: 10, heading: 0, normalisation: dnv}\n");
  auto e = error_of(text);
  EXPECT_EQ(e.where().key_path, "environment.waves.normalisation");
  EXPECT_EQ(e.where().line, line_of(text, "normalisation: dnv"));
  EXPECT_CONTAINS(e.expected(), "gamma and normalisation are JONSWAP's");
  text = edit("  water_depth: 100\n",
              "  water_depth: 100\n  waves: {spectrum: regular, height: 2, period: 10, "
              "heading: 0, normalisation: exact}\n");
  e = error_of(text);
  EXPECT_EQ(e.where().key_path, "environment.waves.normalisation");
  EXPECT_CONTAINS(e.expected(), "(keys of regular waves)");
  // The American spelling is not a key; the reader points to the British one.
  e = error_of(edit("  water_depth: 100\n",
                    "  water_depth: 100\n  waves: {spectrum: jonswap, hs: 5, tp: 10, "
                    "heading: 0, normalization: dnv}\n"));
  EXPECT_EQ(e.where().key_path, "environment.waves.normalization");
  EXPECT_CONTAINS(e.expected(), "did you mean 'normalisation'?");
}

TEST(CaseReaderErrors, PeakOutsideTheFrequencyRange) {
  const auto e = error_of(edit("  water_depth: 100\n",
                               "  water_depth: 100\n  waves: {spectrum: jonswap, hs: 5, tp: 40, "
                               "heading: 0}\n"));
  EXPECT_EQ(e.where().key_path, "environment.waves.tp");
  EXPECT_CONTAINS(e.expected(), "inside omega_min..omega_max (0.2 to 2 rad/s)");
}

TEST(CaseReaderErrors, CurrentDepthsNotIncreasing) {
  const std::string text =
      edit("  water_depth: 100\n",
           "  water_depth: 100\n  current:\n    heading: 0\n    profile: [[0, 1], [50, 0.5], "
           "[40, 0.2]]\n");
  const auto e = error_of(text);
  EXPECT_EQ(e.where().key_path, "environment.current.profile[2][0]");
  EXPECT_EQ(e.where().column, column_of(text, "[40, 0.2]", "40"));
  EXPECT_CONTAINS(e.expected(), "strictly increasing");
}

TEST(CaseReaderErrors, HydrostaticsFromWamitNeedsAHydroSet) {
  const auto e = error_of(edit("    mass: 1.0e6\n", "    mass: 1.0e6\n    hydrostatics: wamit\n"));
  EXPECT_EQ(e.where().key_path, "bodies[0].hydrostatics");
  EXPECT_CONTAINS(e.expected(), "a hydro set on this body");
}

TEST(CaseReaderErrors, TimeStepLongerThanDuration) {
  const auto e = error_of(edit("time_step: 0.1", "time_step: 200"));
  EXPECT_EQ(e.where().key_path, "analysis.time_step");
  EXPECT_CONTAINS(e.expected(), "no longer than the duration (100 s)");
}

TEST(CaseReaderErrors, LoadItemsHaveOneKnownKey) {
  auto e = error_of(
      edit("    mass: 5.0e5\n", "    mass: 5.0e5\n    loads: [{constnt: [0, 0, 0, 0, 0, 0]}]\n"));
  EXPECT_EQ(e.where().key_path, "bodies[1].loads[0].constnt");
  EXPECT_CONTAINS(e.expected(), "did you mean 'constant'?");
  e = error_of(
      edit("    mass: 5.0e5\n",
           "    mass: 5.0e5\n    loads: [{constant: [0, 0, 0, 0, 0, 0], time_series: a.csv}]\n"));
  EXPECT_EQ(e.where().key_path, "bodies[1].loads[0].time_series");
  EXPECT_CONTAINS(e.expected(), "one load per list item");
}

TEST(CaseReaderErrors, SpringBetweenTwoAnchors) {
  const auto e =
      error_of(edit("a: {body: fpso, point: [-50, 0, 2]}", "a: {anchor: [0, 0, 0]}",
                    edit("b: {body: shuttle, point: [50, 0, 2]}", "b: {anchor: [1, 0, 0]}")));
  EXPECT_EQ(e.where().key_path, "connections[0].b");
  EXPECT_EQ(e.found(), "two anchors");
}

TEST(CaseReaderErrors, NotACaseFile) {
  EXPECT_EQ(error_of("").found(), "an empty document");
  EXPECT_EQ(error_of("- 1\n- 2\n").found(), "a list");
  auto e = error_of("floatsweep_campaign: 1\nname: x\n");
  EXPECT_CONTAINS(e.found(), "a campaign file");
  e = error_of(kBase + "---\nfloatsweep: 1\n");
  EXPECT_EQ(e.expected(), "one YAML document per file");
}

TEST(CaseReaderErrors, WindTableWithYawMomentNeedsALength) {
  std::string text = read_text_file(kDataDir + "/full_case.yaml");
  text = edit("      length: 310\n      table: coeffs/fpso-wind.csv",
              "      table: coeffs/fpso-wind.csv", text);
  const auto e = error_of(text);
  EXPECT_EQ(e.where().key_path, "bodies[0].wind");
  EXPECT_CONTAINS(e.expected(), "key 'length'");
}

TEST(CaseReaderErrors, MorisonStripsChecked) {
  // No strips at all, and an empty list.
  std::string text = edit("    radii_of_gyration: [10, 20, 20]\n",
                          "    radii_of_gyration: [10, 20, 20]\n    current: {model: morison}\n");
  auto e = error_of(text);
  EXPECT_EQ(e.where().key_path, "bodies[0].current");
  EXPECT_EQ(e.where().line, line_of(text, "current: {model"));
  EXPECT_CONTAINS(e.expected(), "key 'strips'");
  EXPECT_EQ(e.found(), "nothing");
  text = edit("      strips:\n", "      strips: []\n", with_strips(""));
  e = error_of(text);
  EXPECT_EQ(e.where().key_path, "bodies[0].current.strips");
  EXPECT_CONTAINS(e.expected(), "at least one");
  // z_top not above z_bottom: located at z_bottom.
  text = with_strips("        - {z_top: -12.0, z_bottom: -4.0, diameter: 6.5, cd: 0.6}\n");
  e = error_of(text);
  EXPECT_EQ(e.where().key_path, "bodies[0].current.strips[0].z_bottom");
  EXPECT_EQ(e.where().line, line_of(text, "{z_top: -12.0"));
  EXPECT_EQ(e.where().column, column_of(text, "z_bottom: -4.0", "-4.0"));
  EXPECT_CONTAINS(e.expected(), "below z_top = -12");
  EXPECT_EQ(e.found(), "'-4.0'");
  // Diameter and drag coefficient.
  e = error_of(with_strips("        - {z_top: 1, z_bottom: -4, diameter: 0, cd: 0.6}\n"));
  EXPECT_EQ(e.where().key_path, "bodies[0].current.strips[0].diameter");
  EXPECT_CONTAINS(e.expected(), "positive");
  EXPECT_EQ(e.found(), "'0'");
  e = error_of(
      with_strips(kStrips + "        - {z_top: 1, z_bottom: -4, diameter: 2, cd: -0.1}\n"));
  EXPECT_EQ(e.where().key_path, "bodies[0].current.strips[2].cd");
  EXPECT_CONTAINS(e.expected(), "non-negative");
  EXPECT_EQ(e.found(), "'-0.1'");
  // Keys of other models, and a centre that is not [x, y].
  e = error_of(with_strips(kStrips, "      draft: 20\n"));
  EXPECT_EQ(e.where().key_path, "bodies[0].current.draft");
  e = error_of(with_strips(kStrips, "      centre: [0, 0, 0]\n"));
  EXPECT_EQ(e.where().key_path, "bodies[0].current.centre");
  EXPECT_CONTAINS(e.expected(), "a list of 2 numbers");
}

TEST(CaseReaderErrors, WindOnMorisonStripsIsRefused) {
  const std::string text =
      edit("    radii_of_gyration: [10, 20, 20]\n",
           "    radii_of_gyration: [10, 20, 20]\n    wind:\n      model: morison\n");
  const auto e = error_of(text);
  EXPECT_EQ(e.where().key_path, "bodies[0].wind.model");
  EXPECT_EQ(e.where().line, line_of(text, "model: morison"));
  EXPECT_CONTAINS(e.expected(), "table or coefficient");
  EXPECT_CONTAINS(e.expected(), "current loads only");
  EXPECT_EQ(e.found(), "'morison'");
}

TEST(CaseReaderErrors, UnknownHydroSetAndExtension) {
  auto e = error_of(edit("    mass: 1.0e6\n", "    mass: 1.0e6\n    hydro: {set: tandem}\n"));
  EXPECT_EQ(e.where().key_path, "bodies[0].hydro.set");
  EXPECT_CONTAINS(e.expected(), "the name of a hydro set (there are none)");
  e = error_of(edit("bodies:\n", "hydro:\n  - {name: tandem, wamit: hydro/tandem.1}\nbodies:\n"));
  EXPECT_EQ(e.where().key_path, "hydro[0].wamit");
  EXPECT_CONTAINS(e.expected(), "without extension");
}

TEST(CaseReaderErrors, MissingCaseFileIsAFileError) {
  EXPECT_THROW(read_case(kDataDir + "/no-such-case.yaml"), core::FileError);
}

}  // namespace
}  // namespace floatsweep::io
