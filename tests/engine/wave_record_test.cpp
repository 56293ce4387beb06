// The recorded wave elevation of a run (environment/wave_elevation) has the target spectrum.
// Reference: JONSWAP (DNV-RP-C205) evaluated here, its variance Hs^2/16, and the Welch
// estimate of the record against the spectrum near the peak.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>

#include "engine/analysis/run_case.hpp"
#include "engine/environment/wave_spectrum.hpp"
#include "io/hydro_library.hpp"
#include "tests/engine/case_text.hpp"

namespace {

const std::string kSpar = FLOATSWEEP_SHARED_DATA_DIR "/hydro/oc3_hywind_spar/spar";

TEST(WaveRecord, RecordedElevationHasTheTargetSpectrum) {
  if (!std::filesystem::exists(kSpar + ".1")) GTEST_SKIP() << "shared data not found: " << kSpar;
  const std::string yaml = R"(floatsweep: 1
name: storm
environment:
  water_depth: 320
  waves: {spectrum: jonswap, hs: 6.0, tp: 10.0, gamma: 3.3, heading: 30,
          omega_min: 0.25, omega_max: 2.0, components: 200, seed: 4}
hydro:
  - {name: spar, wamit: )" +
                           kSpar + R"(}
bodies:
  - {name: spar, hydro: {set: spar, body: 1}, mass: 7466330, cog: [0, 0, -89.9155],
     inertia: [[4.22923e9, 0, 0], [0, 4.22923e9, 0], [0, 0, 1.6423e8]], hydrostatics: wamit,
     stiffness: [41180, 41180, 11940, 0, 0, 9.834e7],
     damping: {linear: [1.0e5, 1.0e5, 1.3e5, 0, 0, 1.3e7]}}
analysis: {type: dynamic, duration: 7200, time_step: 0.25, ramp: 50, output_interval: 0.5}
)";
  const auto c = floatsweep::testing::case_from_yaml(yaml);
  const auto out = floatsweep::engine::analysis::run_case(c, floatsweep::io::load_hydro(c), "case");
  ASSERT_EQ(out.results.status, floatsweep::core::CaseStatus::done) << out.results.error;
  const floatsweep::core::ChannelSummary* eta = nullptr;
  for (const auto& c : out.results.channels)
    if (c.name == "environment/wave_elevation") eta = &c;
  ASSERT_NE(eta, nullptr);
  const double hs = 6.0, tp = 10.0, wp = 2.0 * std::numbers::pi / tp;
  // Variance: Hs^2/16 within 6 % (a 2-hour record of a 10 s sea: about 3 % sampling scatter).
  EXPECT_NEAR(eta->statistics.std * eta->statistics.std / (hs * hs / 16.0), 1.0, 0.06);
  // Spectrum: the band 0.8..1.25 w_p of the Welch estimate against the target, 10 %.
  double est = 0.0, target = 0.0;
  const floatsweep::engine::environment::JonswapSpectrum jonswap(
      hs, tp, 3.3, floatsweep::model::WaveNormalisation::exact);  // the case's default
  const auto& sp = eta->spectrum;
  for (std::size_t i = 0; i < sp.omega_rad_s.size(); ++i) {
    const double w = sp.omega_rad_s[i];
    if (w < 0.8 * wp || w > 1.25 * wp) continue;
    est += sp.density[i];
    target += jonswap(w);
  }
  std::printf("wave record: variance / (Hs^2/16) = %.4f, peak band estimate / target = %.4f\n",
              eta->statistics.std * eta->statistics.std / (hs * hs / 16.0), est / target);
  EXPECT_NEAR(est / target, 1.0, 0.10);
}

}  // namespace
