// WAMIT writer (io/wamit_writer): what it writes, io::read_wamit (itself checked against
// hand-made files and published numbers in wamit_reader_test) reads back unchanged; and the
// panel method's hemisphere written, read back and compared with WAMIT's run of
// ../shared/data/hydro/wecsim_hemisphere within the tolerances of docs/validation.md
// (PanelRadiation / PanelDiffraction: heave extrapolated in the panel size 2 %, surge 3 %,
// pitch excitation 1.5 %, A(inf) 4 %).

#include "io/wamit_writer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <random>
#include <string>

#include "engine/hydro/hydro_interpolation.hpp"
#include "engine/hydro/panel_database.hpp"
#include "engine/panel/coefficient_set.hpp"
#include "engine/panel/shapes.hpp"
#include "io/wamit_reader.hpp"
#include "tests/input_files.hpp"

namespace {

namespace hydro = floatsweep::engine::hydro;
namespace pn = floatsweep::engine::panel;
using floatsweep::io::read_wamit;
using floatsweep::io::write_wamit;
using floatsweep::testing::TempDir;

constexpr double kPi = std::numbers::pi;

/// A full 12 x 12 matrix whose entries span several decades and both signs.
Eigen::MatrixXd spread(std::mt19937& gen, int n) {
  std::uniform_real_distribution<double> u(-1.0, 1.0), e(-3.0, 6.0);
  Eigen::MatrixXd m(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) m(i, j) = u(gen) * std::pow(10.0, e(gen));
  return m;
}

double relative(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return ((a - b).array().abs() / b.array().abs().max(1e-300)).maxCoeff();
}

TEST(WamitWriter, RoundTripThroughTheReader) {
  // two bodies, ULEN = 2.5 (every power of ULEN differs), unsorted-free ascending omega
  std::mt19937 gen(7);
  hydro::HydroDatabase db;
  db.ulen_m = 2.5;
  db.rho_kg_m3 = 1025.0;
  db.g_m_s2 = 9.80665;
  db.body_count = 2;
  const int n = 12;
  db.omega_rad_s = {0.2, 0.55, 1.3, 2.0 * kPi / 3.0};
  for (std::size_t f = 0; f < db.omega_rad_s.size(); ++f) {
    db.added_mass.push_back(spread(gen, n));
    db.damping.push_back(spread(gen, n));
  }
  // A(0) and A(inf) near A at the lowest and highest frequencies, as the reader checks
  db.added_mass_zero_freq = 1.01 * db.added_mass.front();
  db.added_mass_inf_freq = 0.99 * db.added_mass.back();
  db.hydrostatics = spread(gen, n);
  hydro::Excitation ex;
  ex.omega_rad_s = {0.3, 0.9};
  ex.headings_deg = {-90.0, 0.0, 45.0, 180.0};
  for (std::size_t f = 0; f < 2; ++f) {
    ex.x.emplace_back();
    for (std::size_t h = 0; h < 4; ++h) {
      const Eigen::MatrixXd re = spread(gen, n), im = spread(gen, n);
      ex.x.back().push_back(re.col(0).cast<std::complex<double>>() +
                            std::complex<double>(0, 1) * im.col(1).cast<std::complex<double>>());
    }
  }
  db.excitation = ex;

  TempDir dir("floatsweep_wamit_writer_");
  const std::string root = (dir.path / "set").string();
  write_wamit(root, db);
  EXPECT_FALSE(std::filesystem::exists(root + ".1.part"));
  const auto back = read_wamit(root, db.ulen_m, db.rho_kg_m3, db.g_m_s2);
  EXPECT_TRUE(back.notes.empty()) << back.notes.front();
  ASSERT_EQ(back.body_count, 2);
  ASSERT_EQ(back.omega_rad_s.size(), db.omega_rad_s.size());
  constexpr double kTol = 1e-14;  // 17 significant digits written; omega via 2 pi / PER
  for (std::size_t f = 0; f < db.omega_rad_s.size(); ++f) {
    EXPECT_NEAR(back.omega_rad_s[f], db.omega_rad_s[f], kTol * db.omega_rad_s[f]);
    EXPECT_LT(relative(back.added_mass[f], db.added_mass[f]), kTol) << f;
    EXPECT_LT(relative(back.damping[f], db.damping[f]), kTol) << f;
  }
  ASSERT_TRUE(back.added_mass_zero_freq && back.added_mass_inf_freq && back.hydrostatics);
  EXPECT_LT(relative(*back.added_mass_zero_freq, *db.added_mass_zero_freq), kTol);
  EXPECT_LT(relative(*back.added_mass_inf_freq, *db.added_mass_inf_freq), kTol);
  EXPECT_LT(relative(*back.hydrostatics, *db.hydrostatics), kTol);
  ASSERT_TRUE(back.excitation);
  EXPECT_EQ(back.excitation->source, hydro::ExcitationSource::diffraction);
  ASSERT_EQ(back.excitation->headings_deg, ex.headings_deg);
  ASSERT_EQ(back.excitation->omega_rad_s.size(), 2u);
  for (std::size_t f = 0; f < 2; ++f)
    for (std::size_t h = 0; h < 4; ++h)
      for (int i = 0; i < n; ++i) {
        const auto a = back.excitation->x[f][h](i), b = ex.x[f][h](i);
        EXPECT_NEAR(a.real(), b.real(), kTol * std::abs(b.real())) << f << h << i;
        EXPECT_NEAR(a.imag(), b.imag(), kTol * std::abs(b.imag())) << f << h << i;
      }

  // the modulus and phase columns agree with Re and Im (the reader reads only the latter)
  std::ifstream three(root + ".3");
  std::string line;
  std::getline(three, line);
  double per = 0, beta = 0, mod = 0, pha = 0, re = 0, im = 0;
  int mode = 0;
  three >> per >> beta >> mode >> mod >> pha >> re >> im;
  EXPECT_NEAR(mod, std::hypot(re, im), 1e-15 * mod);
  EXPECT_NEAR(pha, std::atan2(im, re) * 180.0 / kPi, 1e-12);
}

TEST(WamitWriter, RefusesAnInconsistentDatabase) {
  hydro::HydroDatabase db;
  db.body_count = 1;
  db.omega_rad_s = {1.0};
  db.added_mass = {Eigen::MatrixXd::Zero(6, 6)};
  db.damping = {Eigen::MatrixXd::Zero(5, 5)};
  TempDir dir("floatsweep_wamit_writer_");
  EXPECT_THROW(write_wamit((dir.path / "x").string(), db), std::invalid_argument);
  EXPECT_FALSE(std::filesystem::exists(dir.path / "x.1"));
}

TEST(WamitWriter, PanelHemisphereReadBackAgainstWamit) {
  const std::string root =
      std::string(FLOATSWEEP_SHARED_DATA_DIR) + "/hydro/wecsim_hemisphere/sphere";
  if (!std::filesystem::exists(root + ".1")) GTEST_SKIP() << root << ".1 absent";
  constexpr double kA = 5.0, kG = 9.81, kRho = 1000.0;  // WAMIT's run: g = 9.81, ULEN = 1
  const double volume = 2.0 / 3.0 * kPi * kA * kA * kA;
  const auto wamit = read_wamit(root, 1.0, kRho, kG);
  const double ka = 1.0, omega = std::sqrt(ka * kG / kA);

  pn::CoefficientRequest rq;
  rq.omega_rad_s = {omega};
  rq.headings_rad = {0.0};
  rq.g_m_s2 = kG;
  rq.rho_kg_m3 = kRho;
  rq.reference_points_m = {{0.0, 0.0, -2.0}};  // WAMIT's XBODY
  TempDir dir("floatsweep_wamit_writer_");
  std::vector<hydro::HydroDatabase> ours;
  for (const int m : {2, 3}) {
    const auto mesh = pn::hemisphere_mesh(kA, 16 * m, 4 * m);
    const auto set = pn::solve_coefficients(mesh, rq);
    const std::string out = (dir.path / ("m" + std::to_string(m))).string();
    write_wamit(out, hydro::panel_database(set, rq));
    ours.push_back(read_wamit(out, 1.0, kRho, kG));
  }
  // extrapolated in the panel size at the order of the A33(inf) error (exact: rho V / 2)
  auto inf_error = [&](const hydro::HydroDatabase& d) {
    return (*d.added_mass_inf_freq)(2, 2) / (kRho * volume) - 0.5;
  };
  const double r = std::pow(1.5, std::log(inf_error(ours[0]) / inf_error(ours[1])) / std::log(1.5));
  auto extrapolate = [&](auto coarse, auto fine) { return fine + (fine - coarse) / (r - 1.0); };

  const auto w = hydro::interpolate_radiation(wamit, omega);
  const auto c = hydro::interpolate_radiation(ours[0], omega);
  const auto f = hydro::interpolate_radiation(ours[1], omega);
  for (const int k : {2, 0}) {
    const double tol = k == 2 ? 0.02 : 0.03;
    const double a = extrapolate(c.added_mass(k, k), f.added_mass(k, k));
    const double b = extrapolate(c.damping(k, k), f.damping(k, k));
    std::printf("[wamit writer] mode %d: A %.5g (WAMIT %.5g), B %.5g (%.5g)\n", k + 1, a,
                w.added_mass(k, k), b, w.damping(k, k));
    EXPECT_NEAR(a, w.added_mass(k, k), tol * std::abs(w.added_mass(k, k))) << k;
    EXPECT_NEAR(b, w.damping(k, k), tol * std::abs(w.damping(k, k))) << k;
  }
  const auto xw = hydro::interpolate_excitation(*wamit.excitation, omega, 0.0).x;
  const auto xc = hydro::interpolate_excitation(*ours[0].excitation, omega, 0.0).x;
  const auto xf = hydro::interpolate_excitation(*ours[1].excitation, omega, 0.0).x;
  const std::complex<double> x3 = extrapolate(xc(2), xf(2));
  EXPECT_LT(std::abs(x3 - xw(2)), 0.02 * std::abs(xw(2)));
  for (const int k : {0, 4}) EXPECT_LT(std::abs(xf(k) - xw(k)), 0.015 * std::abs(xw(k))) << k;
  // A(inf) (WAMIT's PER = 0 row, depth 10 a) and the hydrostatics about XBODY
  for (const int k : {0, 2}) {
    const double a =
        extrapolate((*ours[0].added_mass_inf_freq)(k, k), (*ours[1].added_mass_inf_freq)(k, k));
    std::printf("[wamit writer] A(inf) mode %d: %.5g, %.5g, extrapolated %.5g (WAMIT %.5g)\n",
                k + 1, (*ours[0].added_mass_inf_freq)(k, k), (*ours[1].added_mass_inf_freq)(k, k),
                a, (*wamit.added_mass_inf_freq)(k, k));
    EXPECT_NEAR(a, (*wamit.added_mass_inf_freq)(k, k), 0.04 * (*wamit.added_mass_inf_freq)(k, k))
        << k;
  }
  // the polygonal water plane of 48 sides holds 0.29 % less than the circle
  for (const int k : {2, 3, 4})
    EXPECT_NEAR((*ours[1].hydrostatics)(k, k), (*wamit.hydrostatics)(k, k),
                0.01 * (*wamit.hydrostatics)(k, k))
        << k;
}

}  // namespace
