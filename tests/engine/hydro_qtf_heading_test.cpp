// The full difference-frequency QTF follows the body's relative heading. Small synthetic WAMIT
// data sets (ROOT.1, ROOT.3 round the whole circle, ROOT.12d at two to four headings) are
// written by the test (ULEN = 1, rho g = 1e4 exactly) and read by the product's reader; the
// QTF in them is a closed-form function of the two frequencies and the heading, bilinear in
// the frequencies and linear in heading between the tabulated headings, so that the value at
// any relative heading is known by hand. References (docs/validation.md):
// - F2(t) = Re sum_j sum_k A_j conj(A_k) Q(w_j, w_k, beta_rel) e^{i (w_j - w_k) t}, the double
//   sum written here over the closed form, at a relative heading between tabulated ones, at
//   the start and after update_heading has moved it across a tabulated heading;
// - its time average sum_j |A_j|^2 Re Q(w_j, w_j, beta_rel), which is also mean();
// - a relative heading outside the tabulated range is an InputError naming the .12d file;
// - a QTF constant in frequency at each heading makes Newman's approximation exact at any
//   interpolated heading;
// - a table round the circle wraps; a table of one heading holds within
//   kQtfLoneHeadingTolDeg of it and refuses beyond.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <functional>
#include <numbers>
#include <sstream>

#include "engine/core/errors.hpp"
#include "engine/environment/wave_components.hpp"
#include "engine/hydro/hydro_interpolation.hpp"
#include "engine/hydro/wave_loads.hpp"
#include "io/wamit_reader.hpp"
#include "tests/input_files.hpp"

namespace fh = floatsweep::engine::hydro;
namespace fm = floatsweep::model;
using floatsweep::core::InputError;
using floatsweep::engine::environment::WaveComponent;
using floatsweep::testing::expect_input_error;

namespace {

using Complex = std::complex<double>;
constexpr double kRho = 1000.0, kG = 10.0, kRhoG = kRho * kG;  // N/m^3: Q = 1e4 Qbar
constexpr double kPi = std::numbers::pi;
constexpr double kRad = kPi / 180.0;

/// Q(w_i, w_j, beta) of one mode (0-based), N/m^2 or N m/m^2, at heading beta (deg).
using QtfFunction = std::function<Complex(int mode, double wi, double wj, double beta_deg)>;

/// The QTF's frequencies 0.2, 0.4 ... 1.6 rad/s (also those of ROOT.1 and ROOT.3).
std::vector<double> omegas() {
  std::vector<double> w;
  for (int a = 1; a <= 8; ++a) w.push_back(0.2 * a);
  return w;
}

/// Writes ROOT.1, ROOT.3 and ROOT.12d (the QTF at `headings`) in `dir`; returns ROOT.
std::string write_set(const std::filesystem::path& dir, const std::vector<double>& headings,
                      const QtfFunction& qtf) {
  std::ostringstream one, three, twelve;
  for (auto* s : {&one, &three, &twelve}) {
    s->precision(17);
    *s << " WAMIT Numeric Output -- synthetic\n";
  }
  const auto w = omegas();
  const auto period = [](double omega) { return 2.0 * kPi / omega; };
  for (double wa : w) {
    one << period(wa) << " 1 1 1.0 1.0\n" << period(wa) << " 6 6 1.0 1.0\n";
    for (double beta : {-180.0, -90.0, 0.0, 90.0, 180.0})
      three << period(wa) << " " << beta << " 1 1.0 0.0 1.0 0.0\n";
  }
  // One triangle, PER_i <= PER_j (w_i >= w_j), as WAMIT writes .12d; the reader fills the rest.
  for (double beta : headings)
    for (double wi : w)
      for (double wj : w) {
        if (wi < wj) continue;
        for (int m = 0; m < 6; ++m) {
          const Complex q = qtf(m, wi, wj, beta) / kRhoG;
          twelve << period(wi) << " " << period(wj) << " " << beta << " " << beta << " " << m + 1
                 << " " << std::abs(q) << " " << std::arg(q) / kRad << " " << q.real() << " "
                 << q.imag() << "\n";
        }
      }
  floatsweep::testing::write_file(dir / "s.1", one.str());
  floatsweep::testing::write_file(dir / "s.3", three.str());
  floatsweep::testing::write_file(dir / "s.12d", twelve.str());
  return (dir / "s").string();
}

fh::HydroDatabase read(const std::string& root) {
  return floatsweep::io::read_wamit(root, 1.0, kRho, kG);
}

/// Linear in heading (heave: zero up to 0 deg, then growing, so that an unloaded mode at
/// one tabulated heading meets a loaded one at the next), bilinear in the frequencies, and
/// Hermitian: the real part symmetric in (w_i, w_j), the imaginary part odd.
Complex linear_qtf(int mode, double wi, double wj, double beta) {
  const double s = 1.0 + wi + wj, d = wi - wj;
  switch (mode) {
    case 0:
      return kRhoG * Complex(s * (1.0 + beta / 90.0), 0.3 * d * (2.0 - beta / 60.0));
    case 1:
      return kRhoG * Complex(-0.5 * s * (1.0 - beta / 45.0), 0.2 * d * beta / 30.0);
    case 2:
      return kRhoG * Complex(beta > 0.0 ? (wi + wj) * beta / 60.0 : 0.0, 0.0);
    case 5:
      return kRhoG *
             Complex(3.0 * (2.0 - 0.5 * (wi + wj)) * (1.0 - beta / 180.0), 0.1 * d * beta / 30.0);
    default:
      return 0.0;
  }
}

/// Constant in frequency at each heading ("diagonal-constant"), positive, linear in heading.
Complex flat_qtf(int mode, double, double, double beta) {
  return kRhoG * (mode + 1) * (1.0 + beta / 90.0);
}

/// Headings -30, 0, 60 deg: covers -30 ... 60 only.
const std::vector<double> kThreeHeadings = {-30.0, 0.0, 60.0};

/// Twelve components at multiples of dw = 0.05 rad/s (0.35 ... 1.45 rad/s): the record is
/// periodic in 2 pi / dw, and over one period sampled kSamples times every difference
/// frequency k dw (0 < |k| <= 22) averages out exactly.
constexpr double kDw = 0.05;
constexpr int kSamples = 512;
std::vector<WaveComponent> record() {
  std::vector<WaveComponent> c;
  for (int j = 0; j < 12; ++j) {
    WaveComponent k;
    k.omega_rad_s = kDw * (7 + 2 * j);
    k.amplitude_m = 0.4 + 0.05 * j;
    k.phase_rad = 0.3 + 0.9 * j;
    k.wavenumber_rad_m = k.omega_rad_s * k.omega_rad_s / kG;
    c.push_back(k);
  }
  return c;
}

/// The reference: the direct double sum over the components with the closed-form QTF.
Eigen::VectorXd direct_f2(const std::vector<WaveComponent>& comps, const QtfFunction& q,
                          double beta, double t) {
  Eigen::VectorXd f = Eigen::VectorXd::Zero(6);
  for (const auto& a : comps) {
    const Complex za = std::polar(a.amplitude_m, a.omega_rad_s * t + a.phase_rad);
    for (const auto& b : comps) {
      const Complex zb = std::polar(b.amplitude_m, b.omega_rad_s * t + b.phase_rad);
      for (int m = 0; m < 6; ++m)
        f(m) += (za * std::conj(zb) * q(m, a.omega_rad_s, b.omega_rad_s, beta)).real();
    }
  }
  return f;
}

/// sum_j a_j^2 Re Q(w_j, w_j, beta).
Eigen::VectorXd direct_mean(const std::vector<WaveComponent>& comps, const QtfFunction& q,
                            double beta) {
  Eigen::VectorXd f = Eigen::VectorXd::Zero(6);
  for (const auto& a : comps)
    for (int m = 0; m < 6; ++m)
      f(m) += a.amplitude_m * a.amplitude_m * q(m, a.omega_rad_s, a.omega_rad_s, beta).real();
  return f;
}

void expect_near(const Eigen::VectorXd& got, const Eigen::VectorXd& ref, const std::string& what) {
  const double tol = 1e-9 * ref.cwiseAbs().maxCoeff();
  for (int m = 0; m < 6; ++m) EXPECT_NEAR(got(m), ref(m), tol) << what << ", mode " << m;
}

/// The loads' F2(t) at a few instants and their mean() against the closed form at beta.
void expect_loads_at(const fh::WaveLoads& loads, const QtfFunction& q, double beta) {
  const auto comps = record();
  Eigen::VectorXd f1, f2;
  for (double t : {0.0, 13.7, 250.0, 1234.5}) {
    loads.evaluate(t, f1, f2);
    expect_near(f2, direct_f2(comps, q, beta, t), "F2 at beta " + std::to_string(beta));
  }
  expect_near(loads.mean(), direct_mean(comps, q, beta), "mean at beta " + std::to_string(beta));
}

fh::WaveLoads loads(const fh::HydroDatabase& db, double heading_deg, double initial_yaw_deg,
                    fm::WaveDrift drift = fm::WaveDrift::full_qtf) {
  return fh::WaveLoads(db, {0}, {Eigen::Vector2d::Zero()}, record(), heading_deg, drift, {},
                       {initial_yaw_deg * kRad});
}

TEST(QtfHeading, ReaderKeepsTheHeadingsAndInterpolatesBetweenThem) {
  const floatsweep::testing::TempDir dir("floatsweep_qtf_");
  const auto db = read(write_set(dir.path, kThreeHeadings, linear_qtf));
  ASSERT_TRUE(db.difference_qtf);
  EXPECT_EQ(db.difference_qtf->headings_deg, kThreeHeadings);
  for (double beta : {-30.0, -10.0, 20.0, 60.0}) {
    const auto s = fh::interpolate_qtf(*db.difference_qtf, beta, 0.5, 1.37);
    for (int m = 0; m < 6; ++m)
      EXPECT_NEAR(std::abs(s.q(m) - linear_qtf(m, 0.5, 1.37, beta)), 0.0, 1e-9 * kRhoG)
          << "beta " << beta << " mode " << m;
  }
}

TEST(QtfHeading, FullQtfBetweenTabulatedHeadingsEqualsTheDirectSum) {
  const floatsweep::testing::TempDir dir("floatsweep_qtf_");
  const auto db = read(write_set(dir.path, kThreeHeadings, linear_qtf));
  // beta_rel = 20 deg, between 0 and 60: once from the wave heading, once from the yaw.
  expect_loads_at(loads(db, 20.0, 0.0), linear_qtf, 20.0);
  expect_loads_at(loads(db, 50.0, 30.0), linear_qtf, 20.0);
}

TEST(QtfHeading, FullQtfFollowsTheYawAcrossATabulatedHeading) {
  const floatsweep::testing::TempDir dir("floatsweep_qtf_");
  const auto db = read(write_set(dir.path, kThreeHeadings, linear_qtf));
  auto l = loads(db, 20.0, 0.0);
  l.update_heading(0, 30.0 * kRad);  // beta_rel 20 -> -10: across the tabulated 0
  expect_loads_at(l, linear_qtf, -10.0);
  l.update_heading(0, 30.3 * kRad);  // within kHeadingRefreshDeg: nothing is re-interpolated
  expect_loads_at(l, linear_qtf, -10.0);
  l.update_heading(0, -25.0 * kRad);  // beta_rel 45, back across 0
  expect_loads_at(l, linear_qtf, 45.0);
}

TEST(QtfHeading, TimeAverageEqualsTheMeanAtTheNewHeading) {
  const floatsweep::testing::TempDir dir("floatsweep_qtf_");
  const auto db = read(write_set(dir.path, kThreeHeadings, linear_qtf));
  const auto comps = record();
  for (auto drift : {fm::WaveDrift::full_qtf, fm::WaveDrift::newman}) {
    auto l = loads(db, 20.0, 0.0, drift);
    l.update_heading(0, 30.0 * kRad);  // beta_rel -10
    Eigen::VectorXd f1, f2, sum = Eigen::VectorXd::Zero(6);
    const double period = 2.0 * kPi / kDw;
    for (int n = 0; n < kSamples; ++n) {
      l.evaluate(period * n / kSamples, f1, f2);
      sum += f2;
    }
    const Eigen::VectorXd ref = direct_mean(comps, linear_qtf, -10.0);
    expect_near(sum / kSamples, ref, "time average, model " + std::to_string(int(drift)));
    expect_near(l.mean(), ref, "mean(), model " + std::to_string(int(drift)));
  }
}

TEST(QtfHeading, OutsideTheTabulatedRangeIsALocatedError) {
  const floatsweep::testing::TempDir dir("floatsweep_qtf_");
  const std::string root = write_set(dir.path, kThreeHeadings, linear_qtf);
  const auto db = read(root);
  const InputError at_start = expect_input_error([&] { loads(db, 75.0, 0.0); });
  EXPECT_EQ(at_start.where().file, root + ".12d");
  EXPECT_NE(at_start.expected().find("tabulated range"), std::string::npos) << at_start.expected();
  auto l = loads(db, 0.0, 0.0);
  const InputError moved =
      expect_input_error([&] { l.update_heading(0, 45.0 * kRad); });  // -45 deg
  EXPECT_EQ(moved.where().file, root + ".12d");
  EXPECT_NE(moved.found().find("-45"), std::string::npos) << moved.found();
}

TEST(QtfHeading, NewmanEqualsFullQtfAtAnInterpolatedHeading) {
  const floatsweep::testing::TempDir dir("floatsweep_qtf_");
  const auto db = read(write_set(dir.path, kThreeHeadings, flat_qtf));
  auto newman = loads(db, 20.0, 0.0, fm::WaveDrift::newman);
  auto full = loads(db, 20.0, 0.0, fm::WaveDrift::full_qtf);
  expect_loads_at(full, flat_qtf, 20.0);
  Eigen::VectorXd f1, fn, ff;
  for (double yaw : {0.0, 30.0}) {  // beta_rel 20, then -10
    newman.update_heading(0, yaw * kRad);
    full.update_heading(0, yaw * kRad);
    for (double t = 0.0; t < 500.0; t += 7.3) {
      newman.evaluate(t, f1, fn);
      full.evaluate(t, f1, ff);
      expect_near(fn, ff, "t = " + std::to_string(t) + ", yaw " + std::to_string(yaw));
    }
    expect_near(newman.mean(), full.mean(), "mean, yaw " + std::to_string(yaw));
  }
}

TEST(QtfHeading, TableRoundTheCircleWraps) {
  const floatsweep::testing::TempDir dir("floatsweep_qtf_");
  const auto circle = [](int m, double wi, double wj, double beta) {
    return kRhoG * (m + 1) *
           Complex((1.0 + wi + wj) * (2.0 + std::cos(beta * kRad)),
                   0.2 * (wi - wj) * std::sin(beta * kRad));
  };
  const auto db = read(write_set(dir.path, {0.0, 90.0, 180.0, 270.0}, circle));
  // beta_rel -30 deg = 330 deg: two thirds of the way from 270 to 360 (the first heading).
  const auto at_330 = [&](int m, double wi, double wj, double) {
    return circle(m, wi, wj, 270.0) / 3.0 + 2.0 * circle(m, wi, wj, 0.0) / 3.0;
  };
  expect_loads_at(loads(db, 330.0, 0.0), at_330, 0.0);
  auto l = loads(db, 0.0, 30.0);
  expect_loads_at(l, at_330, 0.0);
  l.update_heading(0, -60.0 * kRad);  // beta_rel 60: back across 0 into 0 ... 90
  const auto at_60 = [&](int m, double wi, double wj, double) {
    return circle(m, wi, wj, 0.0) / 3.0 + 2.0 * circle(m, wi, wj, 90.0) / 3.0;
  };
  expect_loads_at(l, at_60, 0.0);
}

TEST(QtfHeading, LoneHeadingHoldsWithinTheToleranceAndRefusesBeyond) {
  const floatsweep::testing::TempDir dir("floatsweep_qtf_");
  const std::string root = write_set(dir.path, {0.0}, linear_qtf);
  const auto db = read(root);
  const double tol = fh::kQtfLoneHeadingTolDeg;
  for (auto drift : {fm::WaveDrift::full_qtf, fm::WaveDrift::newman, fm::WaveDrift::mean}) {
    auto l = loads(db, 0.6 * tol, 0.0, drift);
    if (drift == fm::WaveDrift::full_qtf) expect_loads_at(l, linear_qtf, 0.0);  // the held QTF
    l.update_heading(0, 1.4 * tol * kRad);  // beta_rel -0.8 tol, on the other side
    if (drift == fm::WaveDrift::full_qtf) expect_loads_at(l, linear_qtf, 0.0);
    const InputError e =
        expect_input_error([&] { l.update_heading(0, 1.8 * tol * kRad); });  // -1.2
    EXPECT_EQ(e.where().file, root + ".12d") << "model " << static_cast<int>(drift);
    const InputError at_start = expect_input_error([&] { loads(db, 1.1 * tol, 0.0, drift); });
    EXPECT_EQ(at_start.where().file, root + ".12d");
  }
}

}  // namespace
