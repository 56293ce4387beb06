// WAMIT reader and hydrodynamic database: hand-made files with hand-computed values, then the
// shared data sets against published or independent numbers (references.md, PROVENANCE.md).

#include "io/wamit_reader.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>
#include <string>

#include "engine/core/errors.hpp"
#include "engine/hydro/hydro_describe.hpp"
#include "engine/hydro/hydro_interpolation.hpp"
#include "tests/input_files.hpp"

namespace {

namespace fs = std::filesystem;
namespace hydro = floatsweep::engine::hydro;
using floatsweep::core::FileError;
using floatsweep::core::InputError;
using floatsweep::io::read_wamit;

constexpr double kPi = std::numbers::pi;
constexpr double kRho = 1000.0;  // kg/m^3, synthetic files
constexpr double kG = 9.81;      // m/s^2, synthetic files
constexpr double kUlen = 2.0;    // m: makes every ULEN power visible

using floatsweep::testing::expect_input_error;
using floatsweep::testing::TempDir;
using floatsweep::testing::write_file;

/// The shared data folder of one set, or "" (the caller skips) when it is not there.
std::string data_root(const std::string& folder, const std::string& stem) {
  const fs::path dir = fs::path(FLOATSWEEP_SHARED_DATA_DIR) / "hydro" / folder;
  return fs::is_directory(dir) ? (dir / stem).string() : std::string();
}

#define REQUIRE_DATA(root, folder) \
  if ((root).empty())              \
  GTEST_SKIP() << "shared data not found at " FLOATSWEEP_SHARED_DATA_DIR "/hydro/" << (folder)

// Two periods in descending order, a header line, sparse entries, PER = -1 and 0 rows.
const char* const kRadiation =
    " WAMIT Numeric Output -- synthetic\n"
    "  10.0   1   1   2.0   3.0\n"
    "  10.0   1   5   0.5   0.25\n"
    "  10.0   5   5   4.0   1.0\n"
    "   5.0   1   1   1.2   2.0\n"
    "   5.0   5   5   3.0   0.5\n"
    "  -1.0   1   1   2.1\n"
    "  -1.0   5   5   4.2\n"
    "   0.0   1   1   1.1\n"
    "   0.0   5   5   2.9\n";

constexpr double kW10 = 0.6283185307179586;  // 2 pi / 10 s
constexpr double kW5 = 1.2566370614359172;   // 2 pi / 5 s

TEST(WamitSynthetic, RadiationUlenPowersAndOmegaFactor) {
  const TempDir tmp;
  const fs::path& dir = tmp.path;
  write_file(dir / "s.1", kRadiation);
  const auto db = read_wamit((dir / "s").string(), kUlen, kRho, kG);
  ASSERT_EQ(db.body_count, 1);
  ASSERT_EQ(db.omega_rad_s.size(), 2u);
  EXPECT_NEAR(db.omega_rad_s[0], kW10, 1e-15);  // ascending although the file descends
  EXPECT_NEAR(db.omega_rad_s[1], kW5, 1e-15);
  const auto& a = db.added_mass;
  const auto& b = db.damping;
  // A = rho L^k Abar (k = 3, 4, 5); B = rho omega L^k Bbar.
  EXPECT_DOUBLE_EQ(a[0](0, 0), 16000.0);              // 1000 * 8 * 2
  EXPECT_DOUBLE_EQ(a[0](0, 4), 8000.0);               // 1000 * 16 * 0.5
  EXPECT_DOUBLE_EQ(a[0](4, 4), 128000.0);             // 1000 * 32 * 4
  EXPECT_DOUBLE_EQ(a[1](0, 0), 9600.0);               // 1000 * 8 * 1.2
  EXPECT_NEAR(b[0](0, 0), 15079.644737231007, 1e-9);  // 1000 * 0.6283 * 8 * 3
  EXPECT_NEAR(b[0](0, 4), 2513.2741228718346, 1e-9);  // 1000 * 0.6283 * 16 * 0.25
  EXPECT_NEAR(b[0](4, 4), 20106.192982974677, 1e-9);  // 1000 * 0.6283 * 32 * 1
  EXPECT_NEAR(b[1](0, 0), 20106.192982974677, 1e-9);  // 1000 * 1.2566 * 8 * 2
  EXPECT_EQ(a[0](4, 0), 0.0);                         // sparse: omitted means zero
  EXPECT_EQ(a[0](1, 1), 0.0);
  ASSERT_TRUE(db.added_mass_zero_freq && db.added_mass_inf_freq);
  EXPECT_DOUBLE_EQ((*db.added_mass_zero_freq)(0, 0), 16800.0);  // same rho L^k factor
  EXPECT_DOUBLE_EQ((*db.added_mass_zero_freq)(4, 4), 134400.0);
  EXPECT_DOUBLE_EQ((*db.added_mass_inf_freq)(0, 0), 8800.0);
  EXPECT_DOUBLE_EQ((*db.added_mass_inf_freq)(4, 4), 92800.0);
  EXPECT_TRUE(db.notes.empty());
  EXPECT_FALSE(db.excitation || db.hydrostatics || db.mean_drift || db.difference_qtf);
}

TEST(WamitSynthetic, SwappedLimitCodesAreDetected) {
  const TempDir tmp;
  const fs::path& dir = tmp.path;
  std::string text = kRadiation;
  text = text.substr(0, text.find("  -1.0")) +
         "  -1.0   1   1   1.1\n  -1.0   5   5   2.9\n   0.0   1   1   2.1\n   0.0   5   5   4.2\n";
  write_file(dir / "s.1", text);
  const auto db = read_wamit((dir / "s").string(), kUlen, kRho, kG);
  EXPECT_DOUBLE_EQ((*db.added_mass_zero_freq)(0, 0), 16800.0);
  EXPECT_DOUBLE_EQ((*db.added_mass_inf_freq)(0, 0), 8800.0);
  ASSERT_EQ(db.notes.size(), 1u);
  EXPECT_NE(db.notes[0].find("Capytaine"), std::string::npos);
}

TEST(WamitSynthetic, TruncatedLineIsAnInputErrorAtItsLine) {
  const TempDir tmp;
  const fs::path& dir = tmp.path;
  write_file(dir / "s.1", " header\n  10.0 1 1 2.0 3.0\n  5.0 1 1 1.2\n");
  const InputError e = expect_input_error([&] { read_wamit((dir / "s").string(), 1, kRho, kG); });
  EXPECT_EQ(e.where().file, (dir / "s.1").string());
  EXPECT_EQ(e.where().line, 3);
  EXPECT_NE(e.expected().find("5 fields"), std::string::npos);
  EXPECT_EQ(e.found(), "4 fields");
}

TEST(WamitSynthetic, NonNumberIsAnInputErrorAtItsField) {
  const TempDir tmp;
  const fs::path& dir = tmp.path;
  write_file(dir / "s.1", "  10.0 1 1 2.0 3.0\n  5.0 1 1 1.2O 2.0\n");
  const InputError e = expect_input_error([&] { read_wamit((dir / "s").string(), 1, kRho, kG); });
  EXPECT_EQ(e.where().file, (dir / "s.1").string());
  EXPECT_EQ(e.where().line, 2);
  EXPECT_EQ(e.where().column, 11);
  EXPECT_EQ(e.where().key_path, "Abar");
  EXPECT_EQ(e.found(), "'1.2O'");
}

TEST(WamitSynthetic, ModeIndexBeyondTheBodiesIsAnInputError) {
  const TempDir tmp;
  const fs::path& dir = tmp.path;
  write_file(dir / "s.1", "  10.0 1 1 2.0 3.0\n  10.0 3 3 1.0 1.0\n  10.0 13 13 1.0 1.0\n");
  const InputError e = expect_input_error([&] { read_wamit((dir / "s").string(), 1, kRho, kG); });
  EXPECT_EQ(e.where().line, 3);
  EXPECT_EQ(e.found(), "13");
  EXPECT_NE(e.expected().find("1 body"), std::string::npos);
  // The same check in the other files: mode 7 in the .3 of a one-body set.
  write_file(dir / "s.1", "  10.0 1 1 2.0 3.0\n");
  write_file(dir / "s.3", "  10.0 0.0 1 1 0 1 0\n  10.0 0.0 7 1 0 1 0\n");
  const InputError e3 = expect_input_error([&] { read_wamit((dir / "s").string(), 1, kRho, kG); });
  EXPECT_EQ(e3.where().file, (dir / "s.3").string());
  EXPECT_EQ(e3.where().line, 2);
  EXPECT_EQ(e3.found(), "7");
}

TEST(WamitSynthetic, MissingDotOneIsAFileError) {
  const TempDir tmp;
  const fs::path& dir = tmp.path;
  write_file(dir / "s.3", "  10.0 0.0 1 1 0 1 0\n");
  try {
    read_wamit((dir / "s").string(), 1, kRho, kG);
    FAIL() << "no FileError";
  } catch (const FileError& e) {
    EXPECT_EQ(e.path(), (dir / "s.1").string());
    EXPECT_NE(std::string(e.what()).find("missing"), std::string::npos);
  }
}

TEST(WamitSynthetic, RadiationInterpolationIsLinearInOmegaAndClamped) {
  const TempDir tmp;
  const fs::path& dir = tmp.path;
  write_file(dir / "s.1", kRadiation);
  const auto db = read_wamit((dir / "s").string(), kUlen, kRho, kG);
  const auto mid = hydro::interpolate_radiation(db, 0.5 * (kW10 + kW5));
  EXPECT_FALSE(mid.clamped);
  EXPECT_DOUBLE_EQ(mid.added_mass(0, 0), 12800.0);  // (16000 + 9600) / 2
  EXPECT_NEAR(mid.damping(0, 0), 0.5 * (15079.644737231007 + 20106.192982974677), 1e-9);
  const auto quarter = hydro::interpolate_radiation(db, kW10 + 0.25 * (kW5 - kW10));
  EXPECT_DOUBLE_EQ(quarter.added_mass(4, 4), 120000.0);  // 128000 + 0.25 (96000 - 128000)
  const auto high = hydro::interpolate_radiation(db, 3.0);
  EXPECT_TRUE(high.clamped);
  EXPECT_DOUBLE_EQ(high.added_mass(0, 0), 9600.0);
  EXPECT_TRUE(hydro::interpolate_radiation(db, 0.1).clamped);
}

// Headings -90, 0, 90, 180: the closing gap 180 -> 270 equals the step, so they wrap.
// Every mode at every (PER, BETA), as WAMIT writes them; rows out of WAMIT's order.
const char* const kExcitation =
    " WAMIT Numeric Output -- synthetic\n"
    "  10.0  -90.0  1  0 0  1.0  0.5\n"
    "  10.0    0.0  1  0 0  2.0  0.5\n"
    "  10.0   90.0  1  0 0  3.0  0.5\n"
    "  10.0  180.0  1  0 0  5.0  0.5\n"
    "  10.0    0.0  5  0 0  1.0 -1.0\n"
    "  10.0  -90.0  5  0 0  0.0  0.0\n"
    "  10.0   90.0  5  0 0  0.0  0.0\n"
    "  10.0  180.0  5  0 0  0.0  0.0\n"
    "   5.0  -90.0  1  0 0  2.0  1.0\n"
    "   5.0  -90.0  5  0 0  0.0  0.0\n"
    "   5.0    0.0  1  0 0  4.0  1.0\n"
    "   5.0    0.0  5  0 0  0.0  0.0\n"
    "   5.0   90.0  1  0 0  6.0  1.0\n"
    "   5.0   90.0  5  0 0  0.0  0.0\n"
    "   5.0  180.0  1  0 0 10.0  1.0\n"
    "   5.0  180.0  5  0 0  0.0  0.0\n";

TEST(WamitSynthetic, ExcitationFactorsAndHeadingWrapAround) {
  const TempDir tmp;
  const fs::path& dir = tmp.path;
  write_file(dir / "s.1", kRadiation);
  write_file(dir / "s.3", kExcitation);
  const auto db = read_wamit((dir / "s").string(), kUlen, kRho, kG);
  ASSERT_TRUE(db.excitation);
  const auto& ex = *db.excitation;
  EXPECT_EQ(ex.source, hydro::ExcitationSource::diffraction);
  ASSERT_EQ(ex.headings_deg.size(), 4u);
  const double f = kRho * kG * 4.0;  // rho g L^2 for forces
  EXPECT_EQ(ex.x[0][1](0), std::complex<double>(2.0 * f, 0.5 * f));
  EXPECT_EQ(ex.x[0][1](4), std::complex<double>(2.0 * f, -2.0 * f));  // L^3 for moments
  EXPECT_EQ(ex.x[0][0](4), std::complex<double>(0.0, 0.0));
  const auto x = [&](double w, double beta) {
    return hydro::interpolate_excitation(ex, w, beta).x(0) / f;
  };
  EXPECT_NEAR(std::abs(x(kW10, 45.0) - std::complex<double>(2.5, 0.5)), 0.0, 1e-12);
  // 225 deg = -135 deg: half way between 180 (5.0) and 270 = -90 (1.0).
  EXPECT_NEAR(std::abs(x(kW10, 225.0) - std::complex<double>(3.0, 0.5)), 0.0, 1e-12);
  EXPECT_NEAR(std::abs(x(kW10, -135.0) - std::complex<double>(3.0, 0.5)), 0.0, 1e-12);
  EXPECT_NEAR(std::abs(x(kW10, 360.0 + 90.0) - std::complex<double>(3.0, 0.5)), 0.0, 1e-12);
  // Linear in omega: half way between 10 s (2.0 + 0.5i) and 5 s (4.0 + 1.0i) at 0 deg.
  EXPECT_NEAR(std::abs(x(0.5 * (kW10 + kW5), 0.0) - std::complex<double>(3.0, 0.75)), 0.0, 1e-12);
  EXPECT_TRUE(hydro::interpolate_excitation(ex, 9.0, 0.0).clamped);
}

TEST(WamitSynthetic, HeadingOutsideANonSpanningSetIsAnInputError) {
  const TempDir tmp;
  const fs::path& dir = tmp.path;
  write_file(dir / "s.1", kRadiation);
  write_file(dir / "s.2", "  10.0 0.0 1 0 0 1 0\n  10.0 30.0 1 0 0 2 0\n");
  const auto db = read_wamit((dir / "s").string(), kUlen, kRho, kG);
  const auto& ex = *db.excitation;
  EXPECT_EQ(ex.source, hydro::ExcitationSource::haskind);  // no .3: the .2 is used
  EXPECT_NEAR(hydro::interpolate_excitation(ex, kW10, 390.0).x(0).real(), 2 * kRho * kG * 4, 1e-9);
  const InputError e = expect_input_error([&] { hydro::interpolate_excitation(ex, kW10, 60.0); });
  EXPECT_EQ(e.where().file, (dir / "s.2").string());
  EXPECT_EQ(e.found(), "60 deg");
}

/// A one-body .hst as WAMIT writes it, every (I, J) on a row: `given` ("I J" -> Cbar), the
/// rest 0; the first `rows` rows only (a truncated file) when rows >= 0.
std::string full_hst(const std::map<std::string, std::string>& given, int rows = -1) {
  std::string text = " WAMIT -- Force Output File\n";
  int written = 0;
  for (int i = 1; i <= 6; ++i)
    for (int j = 1; j <= 6; ++j) {
      if (rows >= 0 && written == rows) return text;
      const std::string key = std::to_string(i) + " " + std::to_string(j);
      const auto it = given.find(key);
      text += " " + key + " " + (it == given.end() ? "0.0" : it->second) + "\n";
      ++written;
    }
  return text;
}

TEST(WamitSynthetic, EmptyHstIsAnInputErrorAtLineOne) {
  const TempDir tmp;
  write_file(tmp.path / "s.1", kRadiation);
  write_file(tmp.path / "s.hst", "");
  const InputError e =
      expect_input_error([&] { read_wamit((tmp.path / "s").string(), 1, kRho, kG); });
  EXPECT_EQ(e.where().file, (tmp.path / "s.hst").string());
  EXPECT_EQ(e.where().line, 1);
  EXPECT_EQ(e.found(), "an empty file");
  EXPECT_NE(e.expected().find("36 rows"), std::string::npos) << e.expected();
}

TEST(WamitSynthetic, TruncatedHstNamesItsEndAndTheFirstMissingPair) {
  const TempDir tmp;
  write_file(tmp.path / "s.1", kRadiation);
  write_file(tmp.path / "s.hst", full_hst({{"3 3", "1.5"}}, 20));  // 20 of 36 rows
  const InputError e =
      expect_input_error([&] { read_wamit((tmp.path / "s").string(), 1, kRho, kG); });
  EXPECT_EQ(e.where().file, (tmp.path / "s.hst").string());
  EXPECT_EQ(e.where().line, 22);  // header + 20 rows, then the end
  // row 21 would be I = 4, J = 3 (six J per I)
  EXPECT_NE(e.found().find("20 ("), std::string::npos) << e.found();
  EXPECT_NE(e.found().find("I = 4, J = 3"), std::string::npos) << e.found();
}

TEST(WamitSynthetic, TruncatedExcitationNamesTheMissingModesOrHeading) {
  const TempDir tmp;
  write_file(tmp.path / "s.1", kRadiation);
  // the last (PER, BETA) cut short: mode 5 missing at 5 s, 180 deg (line 10)
  std::string text = kExcitation;
  text = text.substr(0, text.rfind("   5.0  180.0  5"));
  write_file(tmp.path / "s.3", text);
  const InputError e =
      expect_input_error([&] { read_wamit((tmp.path / "s").string(), 1, kRho, kG); });
  EXPECT_EQ(e.where().file, (tmp.path / "s.3").string());
  EXPECT_EQ(e.where().line, 16);
  EXPECT_NE(e.found().find("no I = 5 at PER = 5 s, BETA = 180 deg"), std::string::npos)
      << e.found();
  // cut at a heading: 5 s has no 180 deg at all; the error is at that period's last row
  text = text.substr(0, text.rfind("   5.0  180.0  1"));
  write_file(tmp.path / "s.3", text);
  const InputError h =
      expect_input_error([&] { read_wamit((tmp.path / "s").string(), 1, kRho, kG); });
  EXPECT_EQ(h.where().line, 15);
  EXPECT_NE(h.found().find("none at PER = 5 s, BETA = 180 deg"), std::string::npos) << h.found();
}

TEST(WamitSynthetic, HydrostaticsPowers) {
  const TempDir tmp;
  const fs::path& dir = tmp.path;
  write_file(dir / "s.1", kRadiation);
  write_file(dir / "s.hst",
             full_hst({{"3 3", "1.5"}, {"3 5", "0.25"}, {"4 4", "-1.0"}, {"5 5", "2.0"}}));
  const auto db = read_wamit((dir / "s").string(), kUlen, kRho, kG);
  ASSERT_TRUE(db.hydrostatics);
  const auto& c = *db.hydrostatics;
  EXPECT_DOUBLE_EQ(c(2, 2), kRho * kG * 4.0 * 1.5);   // L^2
  EXPECT_DOUBLE_EQ(c(2, 4), kRho * kG * 8.0 * 0.25);  // L^3
  EXPECT_DOUBLE_EQ(c(3, 3), -kRho * kG * 16.0);       // L^4, sign as in the file
  EXPECT_DOUBLE_EQ(c(4, 4), kRho * kG * 16.0 * 2.0);
  EXPECT_EQ(c(4, 2), 0.0);
}

// One triangle (PER_i <= PER_j) of a difference QTF, plus a bidirectional row.
const char* const kQtf =
    " WAMIT Numeric Output -- synthetic\n"
    "  5.0  5.0  0.0  0.0  1  0 0  4.0  0.0\n"
    "  5.0 10.0  0.0  0.0  1  0 0  2.0  1.0\n"
    " 10.0 10.0  0.0  0.0  1  0 0  1.0  0.0\n"
    "  5.0 10.0  0.0  0.0  5  0 0  1.0  1.0\n"
    "  5.0 10.0  0.0 90.0  1  0 0  9.0  9.0\n";

TEST(WamitSynthetic, QtfSymmetryFactorsAndBilinearInterpolation) {
  const TempDir tmp;
  const fs::path& dir = tmp.path;
  write_file(dir / "s.1", kRadiation);
  write_file(dir / "s.12d", kQtf);
  write_file(dir / "s.12s", kQtf);
  const auto db = read_wamit((dir / "s").string(), kUlen, kRho, kG);
  ASSERT_TRUE(db.difference_qtf && db.sum_qtf);
  const auto& d = *db.difference_qtf;
  ASSERT_EQ(d.omega_rad_s.size(), 2u);
  ASSERT_EQ(d.headings_deg.size(), 1u);                  // the (0, 90) row is skipped
  const double f1 = kRho * kG * kUlen, f2 = f1 * kUlen;  // L^1 forces, L^2 moments
  using C = std::complex<double>;
  // Index 0 is omega(10 s), index 1 omega(5 s): the file's (5, 10) row is q(1, 0).
  EXPECT_EQ(d.q[0][0](1, 0), C(2.0 * f1, 1.0 * f1));
  EXPECT_EQ(d.q[0][0](0, 1), C(2.0 * f1, -1.0 * f1));  // Hermitian fill
  EXPECT_EQ(d.q[0][4](0, 1), C(1.0 * f2, -1.0 * f2));
  EXPECT_EQ(db.sum_qtf->q[0][0](0, 1), C(2.0 * f1, 1.0 * f1));  // plain symmetry
  const auto at = [&](double wi, double wj) { return hydro::interpolate_qtf(d, 0.0, wi, wj); };
  EXPECT_EQ(at(kW5, kW10).q(0), C(2.0 * f1, 1.0 * f1));
  const double wm = 0.5 * (kW10 + kW5);
  // Bilinear at the centre: the mean of the four corners (1 + 4 + (2+i) + (2-i)) / 4.
  EXPECT_NEAR(std::abs(at(wm, wm).q(0) - C(2.25 * f1, 0.0)), 0.0, 1e-9);
  EXPECT_TRUE(at(3.0, kW10).clamped);
  const InputError e = expect_input_error([&] { hydro::interpolate_qtf(d, 90.0, kW5, kW5); });
  EXPECT_EQ(e.where().file, (dir / "s.12d").string());
  const auto md = hydro::mean_drift_from_difference_qtf(d);
  EXPECT_DOUBLE_EQ(md.f[0][0](0), 1.0 * f1);
  EXPECT_DOUBLE_EQ(md.f[1][0](0), 4.0 * f1);
  EXPECT_FALSE(db.notes.empty());  // the bidirectional rows were reported
}

TEST(WamitSynthetic, MeanDriftFactorsAndSource) {
  const TempDir tmp;
  const fs::path& dir = tmp.path;
  write_file(dir / "s.1", kRadiation);
  write_file(dir / "s.8",
             " 10.0 0.0 0.0 1 0 0 3.0 0.0\n 10.0 0.0 0.0 6 0 0 -2.0 0.0\n"
             " 10.0 0.0 45.0 1 0 0 7.0 7.0\n");
  auto db = read_wamit((dir / "s").string(), kUlen, kRho, kG);
  ASSERT_TRUE(db.mean_drift);
  EXPECT_EQ(db.mean_drift->source, hydro::MeanDriftSource::momentum);
  EXPECT_DOUBLE_EQ(db.mean_drift->f[0][0](0), kRho * kG * 2.0 * 3.0);   // L^1
  EXPECT_DOUBLE_EQ(db.mean_drift->f[0][0](5), -kRho * kG * 4.0 * 2.0);  // L^2
  EXPECT_EQ(hydro::interpolate_mean_drift(*db.mean_drift, kW10, 0.0).f(0), kRho * kG * 2.0 * 3.0);
  write_file(dir / "s.9", " 10.0 0.0 0.0 3 0 0 1.0 0.0\n");
  db = read_wamit((dir / "s").string(), kUlen, kRho, kG);
  EXPECT_EQ(db.mean_drift->source, hydro::MeanDriftSource::pressure);  // .9 preferred
}

// ---- Shared data sets --------------------------------------------------------------------

// The NREL sets were run with the HydroDyn values rho = 1025 kg/m^3, g = 9.80665 m/s^2.
constexpr double kRhoSea = 1025.0;
constexpr double kGSea = 9.80665;

/// Finite-depth wavenumber (rad/m): omega^2 = g k tanh(k h), by Newton.
double wavenumber(double omega, double depth_m, double g) {
  double k = std::max(omega * omega / g, omega / std::sqrt(g * depth_m));
  for (int i = 0; i < 50; ++i) {
    const double th = std::tanh(k * depth_m);
    const double f = g * k * th - omega * omega;
    k -= f / (g * th + g * k * depth_m * (1.0 - th * th));
  }
  return k;
}

TEST(WamitOc3Spar, HydrostaticsAddedMassSymmetryAndHeadings) {
  const std::string root = data_root("oc3_hywind_spar", "spar");
  REQUIRE_DATA(root, "oc3_hywind_spar");
  const auto db = read_wamit(root, 1.0, kRhoSea, kGSea);
  EXPECT_EQ(db.body_count, 1);
  EXPECT_TRUE(db.notes.empty());
  ASSERT_TRUE(db.hydrostatics && db.added_mass_inf_freq && db.added_mass_zero_freq);
  EXPECT_NEAR((*db.hydrostatics)(2, 2), 332941.0, 1e-3 * 332941.0);      // Jonkman (2010)
  EXPECT_NEAR((*db.added_mass_inf_freq)(0, 0), 7.76e6, 0.01 * 7.76e6);   // PROVENANCE
  EXPECT_NEAR((*db.added_mass_zero_freq)(0, 0), 7.98e6, 0.01 * 7.98e6);  // PROVENANCE
  // A15 = A51 up to the panel-method noise of this file (6.4e-6 relative at worst, above
  // its 7-digit print): 1e-5 relative at every frequency and both limits.
  std::vector<Eigen::MatrixXd> all = db.added_mass;
  all.push_back(*db.added_mass_inf_freq);
  all.push_back(*db.added_mass_zero_freq);
  for (const auto& a : all) EXPECT_NEAR(a(0, 4), a(4, 0), 1e-5 * std::abs(a(0, 4)));
  ASSERT_EQ(db.omega_rad_s.size(), 100u);
  EXPECT_NEAR(db.omega_rad_s.front(), 0.05, 1e-5);  // periods printed to 6 digits
  EXPECT_NEAR(db.omega_rad_s.back(), 5.0, 1e-4);
  ASSERT_TRUE(db.excitation);
  const auto& h = db.excitation->headings_deg;
  ASSERT_EQ(h.size(), 37u);
  for (std::size_t i = 0; i < h.size(); ++i) EXPECT_DOUBLE_EQ(h[i], -180.0 + 10.0 * i);
  // -180 and 180 are one direction: the interpolation gives the same either way.
  const auto x_minus = hydro::interpolate_excitation(*db.excitation, 0.7, -180.0).x;
  const auto x_plus = hydro::interpolate_excitation(*db.excitation, 0.7, 180.0).x;
  EXPECT_LT((x_minus - x_plus).norm(), 1e-6 * x_plus.norm());
}

TEST(WamitOc3Spar, HeaveExcitationLongWaveLimit) {
  const std::string root = data_root("oc3_hywind_spar", "spar");
  REQUIRE_DATA(root, "oc3_hywind_spar");
  const auto db = read_wamit(root, 1.0, kRhoSea, kGSea);
  const auto& ex = *db.excitation;
  const std::size_t h0 = 18;  // beta = 0
  ASSERT_DOUBLE_EQ(ex.headings_deg[h0], 0.0);
  const double c33 = (*db.hydrostatics)(2, 2);
  // X3 -> rho g A_wp = C33 as omega -> 0; at 0.05 rad/s in 320 m of water the pressure at the
  // 120 m draft is still 2.5 % down, so the ratio is 0.95 and rising as omega falls.
  const double r0 = std::abs(ex.x[0][h0](2)) / c33, r1 = std::abs(ex.x[1][h0](2)) / c33;
  EXPECT_GT(r0, r1);
  EXPECT_NEAR(r0, 1.0, 0.06);
  // Sharper: Froude-Krylov heave force with the finite-depth pressure (ka ~ 0.004, so
  // diffraction is negligible). Geometry (PROVENANCE): 9.4 m below z = -12 m, 6.5 m above
  // z = -4 m, linear taper between, draft 120 m, depth 320 m.
  const double depth = 320.0, w = ex.omega_rad_s[0], k = wavenumber(w, depth, kGSea);
  const auto p = [&](double z) { return std::cosh(k * (z + depth)) / std::cosh(k * depth); };
  const double r_top = 3.25, r_bot = 4.7;
  double taper = 0.0;
  const int steps = 2000;
  for (int i = 0; i < steps; ++i) {
    const double r = r_top + (i + 0.5) * (r_bot - r_top) / steps;
    const double z = -4.0 - 8.0 * (r - r_top) / (r_bot - r_top);
    taper += p(z) * 2.0 * kPi * r * (r_bot - r_top) / steps;
  }
  const double f3 = kRhoSea * kGSea * (kPi * r_bot * r_bot * p(-120.0) - taper);
  EXPECT_NEAR(std::abs(ex.x[0][h0](2)), f3, 0.01 * f3);
}

TEST(WamitOc3Spar, DescribeHeaveNaturalPeriod) {
  const std::string root = data_root("oc3_hywind_spar", "spar");
  REQUIRE_DATA(root, "oc3_hywind_spar");
  const auto db = read_wamit(root, 1.0, kRhoSea, kGSea);
  Eigen::MatrixXd m = Eigen::MatrixXd::Zero(6, 6);
  m(2, 2) = 8066048.0;  // system mass, Jonkman (2010)
  const auto periods = hydro::estimate_natural_periods(db, m);
  ASSERT_EQ(periods.size(), 1u);  // only C33 > 0 in a buoyancy-only .hst
  EXPECT_EQ(periods[0].mode, 2);
  EXPECT_TRUE(periods[0].converged);
  EXPECT_FALSE(periods[0].outside_range);
  EXPECT_NEAR(1.0 / periods[0].period_s, 0.0324, 0.03 * 0.0324);  // published heave
  const std::string text = hydro::describe(db, m);
  EXPECT_NE(text.find("body 1 heave: T = "), std::string::npos) << text;
  EXPECT_NE(text.find("37 headings"), std::string::npos) << text;
  EXPECT_NE(text.find("spar.hst"), std::string::npos) << text;
}

TEST(WamitHemisphere, HulmeHeaveAddedMassAndDamping) {
  const std::string root = data_root("wecsim_hemisphere", "sphere");
  REQUIRE_DATA(root, "wecsim_hemisphere");
  const double rho = 1000.0, g = 9.81, a = 5.0;  // WAMIT run: g = 9.81, ULEN = 1
  const auto db = read_wamit(root, 1.0, rho, g);
  const double volume = 2.0 / 3.0 * kPi * a * a * a;
  const double omega = std::sqrt(g / a);  // K a = omega^2 a / g = 1
  const auto r = hydro::interpolate_radiation(db, omega);
  EXPECT_FALSE(r.clamped);
  // Heave coefficients are independent of the reference point (origin 2 m below SWL).
  EXPECT_NEAR(r.added_mass(2, 2) / (rho * volume), 0.4284, 0.02 * 0.4284);       // Hulme
  EXPECT_NEAR(r.damping(2, 2) / (rho * volume * omega), 0.2484, 0.02 * 0.2484);  // Hulme
  ASSERT_TRUE(db.added_mass_inf_freq);
  EXPECT_NEAR((*db.added_mass_inf_freq)(2, 2) / (rho * volume), 0.5, 0.02 * 0.5);
}

TEST(WamitRm3TwoBody, CoupledTwelveByTwelve) {
  const std::string root = data_root("wecsim_rm3_two_body", "rm3");
  REQUIRE_DATA(root, "wecsim_rm3_two_body");
  const double rho = 1000.0;  // WEC-Sim's value; ULEN = 1 (PROVENANCE)
  const auto db = read_wamit(root, 1.0, rho, 9.81);
  ASSERT_EQ(db.body_count, 2);
  EXPECT_EQ(db.added_mass.front().rows(), 12);
  EXPECT_EQ(db.hydrostatics->rows(), 12);
  ASSERT_TRUE(db.excitation);
  EXPECT_EQ(db.excitation->x.front().front().size(), 12);
  EXPECT_EQ(db.excitation->headings_deg, std::vector<double>{0.0});
  std::size_t f = db.omega_rad_s.size();
  for (std::size_t i = 0; i < db.omega_rad_s.size(); ++i)
    if (std::abs(2.0 * kPi / db.omega_rad_s[i] - 8.055368) < 1e-5) f = i;
  ASSERT_LT(f, db.omega_rad_s.size());
  // Heave-heave across bodies: k = 3, factor rho L^3; the file's -1.670366E+02 and
  // -1.673710E+02 come back to all their digits, unsymmetrised.
  EXPECT_NEAR(db.added_mass[f](2, 8), -167.0366 * rho, 1e-9);
  EXPECT_NEAR(db.added_mass[f](8, 2), -167.3710 * rho, 1e-9);
  EXPECT_NEAR(db.damping[f](2, 8), -341.1922 * rho * db.omega_rad_s[f], 1e-8);
  EXPECT_NEAR((*db.added_mass_inf_freq)(8, 8), 8918.8 * rho, 1e-5 * 8918.8 * rho);
  EXPECT_NEAR((*db.added_mass_zero_freq)(2, 8), -358.7 * rho, 2e-4 * 358.7 * rho);
}

TEST(WamitOc4Semi, QtfSymmetryAndDiagonalMeanDrift) {
  const std::string root = data_root("oc4_deepcwind_semi", "marin_semi");
  REQUIRE_DATA(root, "oc4_deepcwind_semi");
  const auto db = read_wamit(root, 1.0, kRhoSea, kGSea);
  EXPECT_FALSE(db.excitation);  // marin_semi.3 is not in the set
  EXPECT_FALSE(db.mean_drift);  // nor a .8 / .9
  ASSERT_TRUE(db.difference_qtf && db.sum_qtf);
  const auto& d = *db.difference_qtf;
  ASSERT_EQ(d.omega_rad_s.size(), 56u);
  EXPECT_EQ(d.headings_deg, std::vector<double>{0.0});
  // Off the diagonal the fill is exact; the diagonal is as the file gives it.
  for (std::size_t k = 0; k < 6; ++k) {
    const auto& q = d.q[0][k];
    const auto& s = db.sum_qtf->q[0][k];
    for (Eigen::Index i = 0; i < q.rows(); ++i)
      for (Eigen::Index j = 0; j < i; ++j) {
        ASSERT_EQ(q(j, i), std::conj(q(i, j))) << "difference, mode " << k + 1;
        ASSERT_EQ(s(j, i), s(i, j)) << "sum, mode " << k + 1;
      }
  }
  // The diagonal is the mean drift: real (the file's Im there is float noise, 1e-7 of the
  // non-dimensional value) and, for surge, the values PROVENANCE quotes from this file.
  const auto md = hydro::mean_drift_from_difference_qtf(d);
  const Eigen::VectorXcd diag = d.q[0][0].diagonal();
  EXPECT_LT(diag.imag().cwiseAbs().maxCoeff(), 1e-6 * diag.real().cwiseAbs().maxCoeff());
  const double unit = kRhoSea * kGSea;  // F / (rho g A^2 L), L = 1
  const struct {
    double period_s, surge, tol;
  } checks[] = {
      {25.133, 0.43, 0.005}, {6.2832, 3.1, 0.05}, {4.488, 10.8, 0.05}, {2.0944, 11.2, 0.06}};
  for (const auto& c : checks) {
    const double w = 2.0 * kPi / c.period_s;
    std::size_t i = 0;
    for (std::size_t j = 0; j < d.omega_rad_s.size(); ++j)
      if (std::abs(d.omega_rad_s[j] - w) < std::abs(d.omega_rad_s[i] - w)) i = j;
    EXPECT_NEAR(md.f[i][0](0) / unit, c.surge, c.tol) << "T = " << c.period_s;
    EXPECT_DOUBLE_EQ(hydro::interpolate_qtf(d, 0.0, d.omega_rad_s[i], d.omega_rad_s[i]).q(0).real(),
                     md.f[i][0](0));
  }
}

/// Mean drift by pressure integration from a WAMIT .out log: period (s) -> Re F / (rho g A^2 L^m)
/// of modes 1..6 (Mod cos Pha of the first pair of columns).
std::vector<std::pair<double, std::vector<double>>> out_file_drift(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::pair<double, std::vector<double>>> out;
  std::string line;
  double period = 0.0;
  bool in_block = false;
  std::vector<double> values;
  while (std::getline(in, line)) {
    if (const auto at = line.find("Wave period (sec) ="); at != std::string::npos) {
      period = std::stod(line.substr(at + 19));
    } else if (line.find("DRIFT FORCES (Pressure Integration)") != std::string::npos) {
      in_block = true;
      values.clear();
    } else if (in_block) {
      std::istringstream fields(line);
      int mode = 0;
      double mod = 0.0, pha = 0.0;
      if (!(fields >> mode >> mod >> pha) || mode != static_cast<int>(values.size()) + 1) continue;
      values.push_back(mod * std::cos(pha * kPi / 180.0));
      if (values.size() == 6) {
        out.emplace_back(period, values);
        in_block = false;
      }
    }
  }
  return out;
}

TEST(WamitIea15Semi, QtfDiagonalMatchesTheLogsPressureDrift) {
  const std::string root = data_root("iea15_umaine_volturnus_semi", "IEA-15-240-RWT-UMaineSemi");
  REQUIRE_DATA(root, "iea15_umaine_volturnus_semi");
  const auto db = read_wamit(root, 1.0, kRhoSea, kGSea);
  ASSERT_TRUE(db.difference_qtf && db.excitation && db.hydrostatics);
  EXPECT_EQ(db.excitation->headings_deg.size(), 37u);
  const auto& d = *db.difference_qtf;
  const auto log = out_file_drift(root + "_2ndOrder.out.wamit");
  ASSERT_EQ(log.size(), d.omega_rad_s.size());
  const double unit = kRhoSea * kGSea;
  for (const auto& [period, f] : log) {
    // The nearest tabulated frequency: the .12d prints periods to 5 digits only, and the
    // QTF varies fast enough at short periods for that to matter when interpolating.
    const double w = 2.0 * kPi / period;
    std::size_t i = 0;
    for (std::size_t j = 0; j < d.omega_rad_s.size(); ++j)
      if (std::abs(d.omega_rad_s[j] - w) < std::abs(d.omega_rad_s[i] - w)) i = j;
    ASSERT_NEAR(d.omega_rad_s[i], w, 1e-4 * w);
    const auto ii = static_cast<Eigen::Index>(i);
    Eigen::VectorXcd q(6);
    for (int k = 0; k < 6; ++k) q(k) = d.q[0][static_cast<std::size_t>(k)](ii, ii);
    // Surge, heave, pitch (sway, roll, yaw vanish by symmetry); both files print 6 digits.
    for (int k : {0, 2, 4})
      EXPECT_NEAR(q(k).real() / unit, f[static_cast<std::size_t>(k)],
                  1e-4 * std::abs(f[static_cast<std::size_t>(k)]) + 1e-4)
          << "T = " << period << " s, mode " << k + 1;
  }
}

}  // namespace
