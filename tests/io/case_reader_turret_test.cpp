// io/case_reader: a body's turret and the lines on its turntable land in the Model; a turret
// without lines, a turret end on a body without a turret and bad bearing values fail at their
// file, line and key.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "io/case_reader.hpp"
#include "tests/io/case_text_edit.hpp"

namespace floatsweep::io {
namespace {

const std::string kTurret = R"(floatsweep: 1
name: turret
environment:
  water_depth: 100
bodies:
  - name: fpso
    mass: 1.0e6
    radii_of_gyration: [10, 20, 20]
    turret: {point: [40, 0, -8], inertia_zz: 2.0e7,
             bearing: {damping: 3.0e5, friction_moment: 1.0e6, slip_rate: 2.0e-3}}
  - name: shuttle
    mass: 5.0e5
    radii_of_gyration: [5, 10, 10]
line_types:
  - {name: chain, diameter: 0.1, mass_per_length: 100, ea: 1.0e8}
lines:
  - name: ml1
    end_a: {anchor: [300, 0, -100]}
    end_b: {body: fpso, turret: true, point: [5, 0, 0]}
    segments:
      - {type: chain, length: 350, elements: 10}
analysis:
  type: static
)";

std::string edit(const std::string& from, const std::string& to, std::string text = kTurret) {
  return testing::replaced(std::move(text), from, to);
}
using testing::line_of;
core::InputError error_of(const std::string& text) {
  return testing::case_error_of(text);
}

#define EXPECT_CONTAINS(haystack, needle) \
  EXPECT_NE(std::string(haystack).find(needle), std::string::npos) << "in: " << (haystack)

TEST(CaseReaderTurret, TurretAndItsLinesLandInTheModel) {
  const auto c = parse_case(kTurret, "case.yaml", ".");
  ASSERT_TRUE(c.bodies[0].turret.has_value());
  const auto& t = *c.bodies[0].turret;
  EXPECT_EQ(t.point_m, core::Vec3(40, 0, -8));
  EXPECT_DOUBLE_EQ(t.inertia_zz_kg_m2, 2.0e7);
  EXPECT_DOUBLE_EQ(t.damping_n_m_s_rad, 3.0e5);
  EXPECT_DOUBLE_EQ(t.friction_moment_n_m, 1.0e6);
  EXPECT_DOUBLE_EQ(*t.slip_rate_rad_s, 2.0e-3);
  EXPECT_EQ(t.where.key_path, "bodies[0].turret");
  EXPECT_FALSE(c.bodies[1].turret.has_value());
  EXPECT_TRUE(c.lines[0].end_b.turret);
  EXPECT_FALSE(c.lines[0].end_a.turret);
  EXPECT_EQ(c.lines[0].end_b.point_m, core::Vec3(5, 0, 0));  // turntable axes
  // the defaults: no inertia, a free bearing, the engine's slip rate
  const auto d = parse_case(edit(R"(turret: {point: [40, 0, -8], inertia_zz: 2.0e7,
             bearing: {damping: 3.0e5, friction_moment: 1.0e6, slip_rate: 2.0e-3}})",
                                 "turret: {point: [40, 0, -8]}"),
                            "case.yaml", ".");
  EXPECT_DOUBLE_EQ(d.bodies[0].turret->inertia_zz_kg_m2, 0.0);
  EXPECT_DOUBLE_EQ(d.bodies[0].turret->friction_moment_n_m, 0.0);
  EXPECT_FALSE(d.bodies[0].turret->slip_rate_rad_s.has_value());
}

TEST(CaseReaderTurret, TurretWithoutLinesIsLocated) {
  const std::string text = edit("    end_b: {body: fpso, turret: true, point: [5, 0, 0]}",
                                "    end_b: {body: fpso, point: [45, 0, -8]}");
  const auto e = error_of(text);
  EXPECT_EQ(e.where().file, "case.yaml");
  EXPECT_EQ(e.where().line, line_of(text, "turret: {point"));
  EXPECT_EQ(e.where().key_path, "bodies[0].turret");
  EXPECT_CONTAINS(e.expected(), "a line ending on this turret");
  EXPECT_CONTAINS(e.found(), "carries no line");
}

TEST(CaseReaderTurret, TurretEndOnABodyWithoutATurretIsLocated) {
  const std::string text =
      edit("    segments:\n      - {type: chain, length: 350, elements: 10}\nanalysis:",
           "    segments:\n      - {type: chain, length: 350, elements: 10}\n"
           "  - name: ml2\n    end_a: {anchor: [-300, 0, -100]}\n"
           "    end_b: {body: shuttle, turret: true, point: [5, 0, 0]}\n"
           "    segments: [{type: chain, length: 350, elements: 10}]\nanalysis:");
  const auto e = error_of(text);
  EXPECT_EQ(e.where().line, line_of(text, "end_b: {body: shuttle"));
  EXPECT_EQ(e.where().key_path, "lines[1].end_b.turret");
  EXPECT_CONTAINS(e.expected(), "a body with a turret");
  EXPECT_CONTAINS(e.found(), "shuttle");
}

TEST(CaseReaderTurret, TurretOnAnAnchorIsLocated) {
  const std::string text =
      edit("end_a: {anchor: [300, 0, -100]}", "end_a: {anchor: [300, 0, -100], turret: true}");
  const auto e = error_of(text);
  EXPECT_EQ(e.where().key_path, "lines[0].end_a.turret");
  EXPECT_CONTAINS(e.expected(), "a turret end on a body");
}

TEST(CaseReaderTurret, BadBearingValuesAreLocated) {
  {
    const auto e = error_of(edit("friction_moment: 1.0e6", "friction_moment: -1.0e6"));
    EXPECT_EQ(e.where().key_path, "bodies[0].turret.bearing.friction_moment");
  }
  {
    const auto e = error_of(edit("slip_rate: 2.0e-3", "slip_rate: 0"));
    EXPECT_EQ(e.where().key_path, "bodies[0].turret.bearing.slip_rate");
  }
  {
    const auto e = error_of(edit("inertia_zz: 2.0e7", "inertia: 2.0e7"));
    EXPECT_EQ(e.where().key_path, "bodies[0].turret.inertia");
    EXPECT_CONTAINS(e.expected(), "inertia_zz");
  }
  {
    const auto e = error_of(edit("turret: {point: [40, 0, -8], ", "turret: {"));
    EXPECT_EQ(e.where().key_path, "bodies[0].turret");
    EXPECT_CONTAINS(e.expected(), "point");
  }
}

}  // namespace
}  // namespace floatsweep::io
