// The OC3 spar on its three FE chains, every DOF free, through the offset test and decays
// (issue 12). Offset test:
// the mooring stiffness of the report (Jonkman 2010, NREL/TP-500-47535: K11 = 41,180 N/m,
// K33 = 11,940 N/m, linearised with the platform's other motions suppressed) from small
// offsets with the body's other DOFs held; in heave the water plane's rho g A_wp (the spar's
// 6.5 m column at the surface) adds to it. The case is the shipped example
// campaigns/examples/oc3-spar-moored.yaml with its analysis replaced. The touchdown's
// discretisation makes the FE surge stiffness converge to the report's as the elements
// shorten (20 elements: 1.7 % high; 40: 0.5 %; 80: 0.1 %): the test checks the convergence.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>

#include "engine/analysis/run_case.hpp"
#include "io/case_reader.hpp"
#include "io/hydro_library.hpp"

namespace fs = floatsweep;

namespace {

const std::string kExamples = std::string(FLOATSWEEP_SOURCE_DIR) + "/campaigns/examples";
const std::string kData = FLOATSWEEP_SHARED_DATA_DIR;

// The example with `analysis` in place of its own, parsed relative to its folder.
fs::model::Case oc3_case(const std::string& analysis, int elements = 20) {
  std::ifstream in(kExamples + "/oc3-spar-moored.yaml");
  std::stringstream text;
  text << in.rdbuf();
  std::string yaml = text.str();
  const auto at = yaml.find("\nanalysis:");
  yaml = yaml.substr(0, at + 1) + "analysis: " + analysis + "\n";
  const std::string count = "elements: " + std::to_string(elements);
  for (auto p = yaml.find("elements: 20"); p != std::string::npos;
       p = yaml.find("elements: 20", p + count.size()))
    yaml.replace(p, 12, count);
  return fs::io::parse_case(yaml, "oc3-spar-moored.yaml", kExamples);
}

// The restoring force at each offset of the offset table.
std::vector<double> restoring(const fs::model::Case& c) {
  const auto out = fs::engine::analysis::run_case(c, fs::io::load_hydro(c), "oc3");
  EXPECT_EQ(out.results.status, fs::core::CaseStatus::done) << out.results.error;
  for (const auto& t : out.results.tables)
    for (const auto& col : t.columns)
      if (t.path == "offset" && col.name == "restoring_force") return col.values;
  ADD_FAILURE() << "no offset table";
  return {};
}

bool have_data() {
  return std::filesystem::exists(kData + "/hydro/oc3_hywind_spar/spar.hst");
}

TEST(CoupledOffset, Oc3SurgeStiffnessMatchesTheReport) {
  if (!have_data()) GTEST_SKIP() << "shared data not found at " << kData;
  double error = 1.0;
  for (const int elements : {20, 40, 80}) {
    // central differences about the equilibrium
    const auto f =
        restoring(oc3_case("{type: offset, body: spar, dof: surge, offsets: [-0.1, 0, 0.1], "
                           "hold: [sway, heave, roll, pitch, yaw]}",
                           elements));
    ASSERT_EQ(f.size(), 3u);
    const double k11 = (f[2] - f[0]) / 0.2;
    std::printf("OC3 K11 %.1f N/m at %d elements (report 41,180)\n", k11, elements);
    const double e = std::abs(k11 - 41180.0) / 41180.0;
    EXPECT_LT(e, error) << "converging as the elements shorten";
    error = e;
  }
  EXPECT_LT(error, 0.01);
}

TEST(CoupledOffset, Oc3HeaveStiffnessMatchesTheReportPlusTheWaterPlane) {
  if (!have_data()) GTEST_SKIP() << "shared data not found at " << kData;
  const auto f =
      restoring(oc3_case("{type: offset, body: spar, dof: heave, offsets: [0, 0.1], "
                         "hold: [surge, sway, roll, pitch, yaw]}"));
  ASSERT_EQ(f.size(), 2u);
  const double k33 = (f[1] - f[0]) / 0.1;
  const double water_plane = 1025.0 * 9.80665 * std::numbers::pi * 6.5 * 6.5 / 4;
  std::printf("OC3 K33 %.1f N/m (report 11,940 + rho g A_wp %.1f)\n", k33, water_plane);
  EXPECT_NEAR(k33, 11940.0 + water_plane, 0.01 * (11940.0 + water_plane));
}

// The decays with lines and radiation memory: the offset DOF held while the rest finds its
// equilibrium, then released; the report's natural frequencies (surge 0.0080, heave 0.0324,
// pitch 0.0343, yaw 0.1210 Hz); the yaw inertia with the turbine's (the example's header).
double decay_frequency_hz(const std::string& dof, double offset, double duration_s) {
  const auto c =
      oc3_case("{type: decay, body: spar, dof: " + dof + ", offset: " + std::to_string(offset) +
               ", duration: " + std::to_string(duration_s) + ", time_step: 0.1}");
  const auto out = fs::engine::analysis::run_case(c, fs::io::load_hydro(c), "oc3");
  EXPECT_EQ(out.results.status, fs::core::CaseStatus::done) << out.results.error;
  for (const auto& t : out.results.tables)
    for (const auto& s : t.scalars)
      if (t.path == "decay" && s.name == "mean_period") return 1.0 / s.values.front();
  ADD_FAILURE() << "no decay table";
  return 0.0;
}

TEST(CoupledDecay, Oc3PeriodsMatchTheReport) {
  if (!have_data()) GTEST_SKIP() << "shared data not found at " << kData;
  struct Case {
    const char* dof;
    double offset, duration_s, report_hz;
  };
  for (const Case& k : {Case{"surge", 10.0, 1000.0, 0.0080}, Case{"heave", 2.0, 200.0, 0.0324},
                        Case{"pitch", 1.0, 300.0, 0.0343}, Case{"yaw", 5.0, 100.0, 0.1210}}) {
    const double f = decay_frequency_hz(k.dof, k.offset, k.duration_s);
    std::printf("OC3 %s decay %.5f Hz (report %.4f)\n", k.dof, f, k.report_hz);
    EXPECT_NEAR(f, k.report_hz, 0.03 * k.report_hz) << k.dof;
  }
}

}  // namespace
