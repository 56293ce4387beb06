// Radiation memory on real data (OC3 spar): K(t) transformed back reproduces B(w), and A_inf
// from Ogilvie's relation agrees with the file's infinite-frequency (PER = 0) row. And the
// interaction modes: which blocks of a 6N x 6N matrix each one keeps.
#include <gtest/gtest.h>

#include <filesystem>

#include "engine/hydro/hydro_component.hpp"
#include "engine/hydro/retardation.hpp"
#include "io/wamit_reader.hpp"

namespace fh = floatsweep::engine::hydro;

namespace {

const std::string kSpar = FLOATSWEEP_SHARED_DATA_DIR "/hydro/oc3_hywind_spar/spar";

TEST(RadiationData, Oc3RetardationTransformsBackToDamping) {
  if (!std::filesystem::exists(kSpar + ".1")) GTEST_SKIP() << "shared data not found: " << kSpar;
  const auto db = floatsweep::io::read_wamit(kSpar, 1.0, 1025.0, 9.80665);
  const auto k = fh::retardation_functions(db.omega_rad_s, db.damping, 0.02, 120.0);
  // Over the band that carries wave energy (up to 2 rad/s); above it the damping of the
  // slender spar falls to a few thousandths of its peak and a 2 % check measures round-off.
  for (std::size_t f = 5; f < db.omega_rad_s.size() && db.omega_rad_s[f] <= 2.0; f += 5) {
    const Eigen::MatrixXd b = fh::damping_from_retardation(k, db.omega_rad_s[f]);
    for (int m : {0, 2, 4}) {  // surge, heave, pitch
      const double scale = db.damping[f](m, m) + 1e-3 * db.damping[f].diagonal().maxCoeff();
      EXPECT_NEAR(b(m, m), db.damping[f](m, m), 0.02 * scale)
          << "w = " << db.omega_rad_s[f] << " mode " << m;
    }
  }
}

TEST(RadiationData, Oc3OgilvieMatchesInfiniteFrequencyRow) {
  if (!std::filesystem::exists(kSpar + ".1")) GTEST_SKIP() << "shared data not found: " << kSpar;
  const auto db = floatsweep::io::read_wamit(kSpar, 1.0, 1025.0, 9.80665);
  ASSERT_TRUE(db.added_mass_inf_freq.has_value());
  const auto k = fh::retardation_functions(db.omega_rad_s, db.damping, 0.02, 200.0);
  // A_inf estimated at every frequency should be nearly constant and equal to the file's row.
  for (std::size_t f = 10; f < db.omega_rad_s.size(); f += 15) {
    const Eigen::MatrixXd a =
        fh::ogilvie_infinite_added_mass(k, db.added_mass[f], db.omega_rad_s[f]);
    for (int m : {0, 2, 4}) {
      EXPECT_NEAR(a(m, m) / (*db.added_mass_inf_freq)(m, m), 1.0, 0.02)
          << "w = " << db.omega_rad_s[f] << " mode " << m;
    }
  }
}

TEST(InteractionModes, CombinedKeepsCouplingNoneKeepsOwnBlocks) {
  Eigen::MatrixXd full(12, 12);
  for (int i = 0; i < 12; ++i)
    for (int j = 0; j < 12; ++j) full(i, j) = 100.0 * i + j;
  std::vector<fh::HydroLink> links(2);
  links[0].set_body = 1;  // the case's first body is the set's second: blocks are remapped
  links[1].set_body = 0;
  const auto combined = fh::select_blocks(full, links, floatsweep::model::Interaction::combined);
  const auto none = fh::select_blocks(full, links, floatsweep::model::Interaction::none);
  EXPECT_EQ(combined(0, 0), full(6, 6));
  EXPECT_EQ(combined(0, 6), full(6, 0));
  EXPECT_EQ(combined(6, 0), full(0, 6));
  EXPECT_EQ(none(0, 0), full(6, 6));
  EXPECT_EQ(none(11, 11), full(5, 5));
  EXPECT_TRUE(none.topRightCorner(6, 6).isZero());
  EXPECT_TRUE(none.bottomLeftCorner(6, 6).isZero());
  EXPECT_EQ(combined.topRightCorner(6, 6), full.block(6, 0, 6, 6));
}

}  // namespace
