// Airy kinematics. References: the field equations themselves, by finite differences —
// Laplace (div u = 0), irrotationality, the linear kinematic surface condition
// d eta/dt = w at z = 0, the sea-floor condition w = 0 at z = -h, deep-water decay e^{kz} —
// plus the amplitudes of a regular wave, and Wheeler stretching's defining property.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "engine/environment/wave_components.hpp"
#include "engine/environment/wave_kinematics.hpp"

namespace fe = floatsweep::engine::environment;
namespace fm = floatsweep::model;
using floatsweep::core::Vec3;

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kG = 9.80665;

// A short irregular sea in intermediate depth (k h from 0.6 to 9), travelling at 30 deg.
fe::WaveField irregular(double depth = 60.0, double heading = 30.0) {
  fm::Waves w;
  w.spectrum = fm::WaveSpectrum::jonswap;
  w.hs_m = 3.0;
  w.tp_s = 9.0;
  w.gamma = 2.0;
  w.omega_min_rad_s = 0.3;
  w.omega_max_rad_s = 1.2;
  w.components = 25;
  w.seed = 9;
  return fe::WaveField(fe::discretise(w, depth, kG), heading, depth);
}

fe::WaveField regular(double height, double period, double depth, double heading = 0.0) {
  fm::Waves w;
  w.spectrum = fm::WaveSpectrum::regular;
  w.height_m = height;
  w.period_s = period;
  return fe::WaveField(fe::discretise(w, depth, kG), heading, depth);
}

TEST(WaveKinematics, LaplaceAndIrrotational) {
  const auto f = irregular();
  const double h = 1e-3, t = 37.0;
  for (double z : {-55.0, -20.0, -3.0, -0.5}) {
    const double x = 12.0, y = -7.0;
    auto v = [&](double dx, double dy, double dz) {
      return f.linear_velocity(x + dx, y + dy, z + dz, t);
    };
    // Central differences: truncation error (k h)^2/6 relative, about 1e-7 here.
    const double dudx = (v(h, 0, 0).x() - v(-h, 0, 0).x()) / (2 * h);
    const double dvdy = (v(0, h, 0).y() - v(0, -h, 0).y()) / (2 * h);
    const double dwdz = (v(0, 0, h).z() - v(0, 0, -h).z()) / (2 * h);
    const double scale = std::abs(dudx) + std::abs(dvdy) + std::abs(dwdz);
    EXPECT_LT(std::abs(dudx + dvdy + dwdz), 1e-6 * scale) << "z " << z;
    const double dudz = (v(0, 0, h).x() - v(0, 0, -h).x()) / (2 * h);
    const double dwdx = (v(h, 0, 0).z() - v(-h, 0, 0).z()) / (2 * h);
    EXPECT_LT(std::abs(dudz - dwdx), 1e-6 * (std::abs(dudz) + std::abs(dwdx))) << "z " << z;
  }
}

TEST(WaveKinematics, KinematicSurfaceConditionAndAcceleration) {
  const auto f = irregular();
  const double x = -40.0, y = 25.0, dt = 1e-4;
  for (double t : {0.0, 13.3, 250.0}) {
    const double deta = (f.elevation(x, y, t + dt) - f.elevation(x, y, t - dt)) / (2 * dt);
    const Vec3 v = f.linear_velocity(x, y, 0.0, t);
    EXPECT_NEAR(deta, v.z(), 1e-7 * (std::abs(deta) + 1e-3)) << t;
    // Acceleration is the time derivative of the velocity at a fixed point.
    const double z = -4.0;
    const Vec3 dv =
        (f.linear_velocity(x, y, z, t + dt) - f.linear_velocity(x, y, z, t - dt)) / (2 * dt);
    EXPECT_LT((dv - f.linear_acceleration(x, y, z, t)).norm(), 1e-7 * (dv.norm() + 1e-3));
  }
}

TEST(WaveKinematics, SeaFloorAndBelow) {
  const auto f = irregular(60.0);
  for (double t : {1.0, 50.0}) {
    EXPECT_EQ(f.linear_velocity(3.0, 4.0, -60.0, t).z(), 0.0);
    EXPECT_EQ(f.velocity(3.0, 4.0, -60.0, t).z(), 0.0);
    EXPECT_NE(f.velocity(3.0, 4.0, -60.0, t).x(), 0.0);  // horizontal flow at the floor
    EXPECT_EQ(f.velocity(3.0, 4.0, -60.001, t), Vec3::Zero());
    EXPECT_EQ(f.acceleration(3.0, 4.0, -61.0, t), Vec3::Zero());
  }
}

TEST(WaveKinematics, DeepWaterDecaysLikeExpKz) {
  // T = 8 s in 1500 m: k h = 94, the exact factors equal e^{kz} to rounding, without overflow.
  const auto f = regular(2.0, 8.0, 1500.0);
  const double k = f.components()[0].wavenumber_rad_m, omega = 2.0 * kPi / 8.0;
  for (double z : {0.0, -5.0, -30.0, -200.0, -1499.0}) {
    // At t = 0, x = 0 the horizontal velocity is at its crest maximum a omega e^{kz}.
    const Vec3 v = f.linear_velocity(0.0, 0.0, z, 0.0);
    EXPECT_NEAR(v.x(), 1.0 * omega * std::exp(k * z), 1e-13 * omega) << z;
    EXPECT_TRUE(std::isfinite(v.norm()));
  }
}

TEST(WaveKinematics, RegularWaveAmplitudesPhaseAndHeading) {
  const double a = 1.5, period = 11.0, h = 40.0;
  const auto f = regular(2 * a, period, h, 90.0);  // travelling towards +y
  const double omega = 2 * kPi / period, k = f.components()[0].wavenumber_rad_m;
  // eta(0, 0, t) = a cos(omega t): crest at t = 0, zero up-crossing at t = -T/4.
  EXPECT_NEAR(f.elevation(0, 0, 0), a, 1e-14);
  EXPECT_NEAR(f.elevation(0, 0, -period / 4), 0.0, 1e-14);
  // A crest at y reaches y + c t: eta(x, y, t) = a cos(omega t - k y).
  EXPECT_NEAR(f.elevation(100.0, 20.0, 3.0), a * std::cos(omega * 3.0 - k * 20.0), 1e-13);
  const Vec3 v0 = f.linear_velocity(0, 0, 0.0, 0.0);  // under the crest
  EXPECT_NEAR(v0.x(), 0.0, 1e-14);
  EXPECT_NEAR(v0.y(), a * omega / std::tanh(k * h), 1e-13);
  EXPECT_NEAR(v0.z(), 0.0, 1e-14);
  const Vec3 v1 = f.linear_velocity(0, 0, -10.0, -period / 4);  // at the up-crossing: w max
  EXPECT_NEAR(v1.z(), a * omega * std::sinh(k * (h - 10.0)) / std::sinh(k * h), 1e-13);
  const Vec3 a1 = f.linear_acceleration(0, 0, -10.0, -period / 4);  // horizontal acc. max
  EXPECT_NEAR(a1.y(), a * omega * omega * std::cosh(k * (h - 10.0)) / std::sinh(k * h), 1e-13);
}

TEST(WaveKinematics, WheelerStretching) {
  const auto f = irregular(60.0);
  for (double t : {5.0, 20.0, 33.0, 71.0}) {
    const double x = 8.0, y = 3.0, eta = f.elevation(x, y, t);
    // At the instantaneous surface: the linear theory's kinematics at z = 0, exactly.
    EXPECT_EQ(f.velocity(x, y, eta, t), f.linear_velocity(x, y, 0.0, t));
    EXPECT_EQ(f.acceleration(x, y, eta, t), f.linear_acceleration(x, y, 0.0, t));
    // Above it, in air: nothing.
    EXPECT_EQ(f.velocity(x, y, eta + 1e-6, t), Vec3::Zero());
    // Inside: z' = h (z - eta) / (h + eta).
    const double z = 0.5 * (eta - 60.0), zs = 60.0 * (z - eta) / (60.0 + eta);
    EXPECT_LT((f.velocity(x, y, z, t) - f.linear_velocity(x, y, zs, t)).norm(), 1e-14);
    const auto both = f.kinematics(x, y, z, t);
    EXPECT_EQ(both.velocity, f.velocity(x, y, z, t));
    EXPECT_EQ(both.acceleration, f.acceleration(x, y, z, t));
  }
  // Calm water: zero everywhere.
  const fe::WaveField calm;
  EXPECT_EQ(calm.elevation(1, 2, 3), 0.0);
  EXPECT_EQ(calm.velocity(1, 2, -3, 4), Vec3::Zero());
}

}  // namespace
