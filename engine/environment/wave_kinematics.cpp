#include "engine/environment/wave_kinematics.hpp"

#include <cmath>
#include <numbers>
#include <string>
#include <utility>

#include "engine/core/errors.hpp"

namespace floatsweep::engine::environment {

namespace {

/// cosh k(z+h) / sinh kh and sinh k(z+h) / sinh kh for z >= -h, written with exponentials of
/// non-positive arguments (for z <= 0) so that deep water neither overflows nor cancels:
///   cosh k(z+h)/sinh kh = (e^{kz} + e^{-k(z+2h)}) / (1 - e^{-2kh}),
///   sinh k(z+h)/sinh kh = e^{kz} (1 - e^{-2k(z+h)}) / (1 - e^{-2kh}).
struct DepthFactors {
  double cosh_ratio;
  double sinh_ratio;
};

DepthFactors depth_factors(double k, double z, double h) {
  const double e_kz = std::exp(k * z);
  if (std::isinf(h)) return {e_kz, e_kz};
  const double denominator = -std::expm1(-2.0 * k * h);
  const double cosh_ratio = (e_kz + std::exp(-k * (z + 2.0 * h))) / denominator;
  const double sinh_ratio = -e_kz * std::expm1(-2.0 * k * (z + h)) / denominator;
  return {cosh_ratio, sinh_ratio};
}

}  // namespace

WaveField::WaveField(std::vector<WaveComponent> components, double heading_deg,
                     double water_depth_m)
    : components_(std::move(components)), heading_deg_(heading_deg), depth_m_(water_depth_m) {
  if (!(water_depth_m > 0.0))
    throw core::InputError({{}, 0, 0, "environment.water_depth"}, "a positive water depth",
                           std::to_string(water_depth_m));
  const double beta = heading_deg * std::numbers::pi / 180.0;
  cos_heading_ = std::cos(beta);
  sin_heading_ = std::sin(beta);
}

double WaveField::elevation(double x_m, double y_m, double t_s) const {
  const double along = x_m * cos_heading_ + y_m * sin_heading_;
  double eta = 0.0;
  for (const auto& c : components_)
    eta += c.amplitude_m * std::cos(c.omega_rad_s * t_s - c.wavenumber_rad_m * along + c.phase_rad);
  return eta;
}

void WaveField::linear_kinematics(double x_m, double y_m, double z_m, double t_s,
                                  core::Vec3* velocity, core::Vec3* acceleration) const {
  const double along = x_m * cos_heading_ + y_m * sin_heading_;
  double u_h = 0.0, w = 0.0, a_h = 0.0, a_w = 0.0;
  for (const auto& c : components_) {
    const double theta = c.omega_rad_s * t_s - c.wavenumber_rad_m * along + c.phase_rad;
    const double cos_t = std::cos(theta), sin_t = std::sin(theta);
    const auto f = depth_factors(c.wavenumber_rad_m, z_m, depth_m_);
    const double a_omega = c.amplitude_m * c.omega_rad_s;
    const double a_omega2 = a_omega * c.omega_rad_s;
    u_h += a_omega * f.cosh_ratio * cos_t;
    w -= a_omega * f.sinh_ratio * sin_t;
    a_h -= a_omega2 * f.cosh_ratio * sin_t;
    a_w -= a_omega2 * f.sinh_ratio * cos_t;
  }
  if (velocity) *velocity = core::Vec3(u_h * cos_heading_, u_h * sin_heading_, w);
  if (acceleration) *acceleration = core::Vec3(a_h * cos_heading_, a_h * sin_heading_, a_w);
}

bool WaveField::stretched_z(double x_m, double y_m, double z_m, double t_s,
                            double* z_stretched) const {
  if (z_m < -depth_m_) return false;
  const double eta = elevation(x_m, y_m, t_s);
  if (z_m > eta) return false;
  if (std::isinf(depth_m_)) {
    *z_stretched = z_m - eta;
    return true;
  }
  const double column = depth_m_ + eta;
  if (!(column > 0.0)) return false;  // a trough below the sea floor: no water here
  // h * ((z - eta) / (h + eta)): the ratio is exactly -1 at z = -h and 0 at z = eta.
  *z_stretched = depth_m_ * ((z_m - eta) / column);
  return true;
}

core::Vec3 WaveField::velocity(double x_m, double y_m, double z_m, double t_s) const {
  double zs = 0.0;
  if (calm() || !stretched_z(x_m, y_m, z_m, t_s, &zs)) return core::Vec3::Zero();
  core::Vec3 v;
  linear_kinematics(x_m, y_m, zs, t_s, &v, nullptr);
  return v;
}

core::Vec3 WaveField::acceleration(double x_m, double y_m, double z_m, double t_s) const {
  double zs = 0.0;
  if (calm() || !stretched_z(x_m, y_m, z_m, t_s, &zs)) return core::Vec3::Zero();
  core::Vec3 a;
  linear_kinematics(x_m, y_m, zs, t_s, nullptr, &a);
  return a;
}

Kinematics WaveField::kinematics(double x_m, double y_m, double z_m, double t_s) const {
  Kinematics out;
  double zs = 0.0;
  if (calm() || !stretched_z(x_m, y_m, z_m, t_s, &zs)) return out;
  linear_kinematics(x_m, y_m, zs, t_s, &out.velocity, &out.acceleration);
  return out;
}

core::Vec3 WaveField::linear_velocity(double x_m, double y_m, double z_m, double t_s) const {
  if (calm() || z_m < -depth_m_) return core::Vec3::Zero();
  core::Vec3 v;
  linear_kinematics(x_m, y_m, z_m, t_s, &v, nullptr);
  return v;
}

core::Vec3 WaveField::linear_acceleration(double x_m, double y_m, double z_m, double t_s) const {
  if (calm() || z_m < -depth_m_) return core::Vec3::Zero();
  core::Vec3 a;
  linear_kinematics(x_m, y_m, z_m, t_s, nullptr, &a);
  return a;
}

WaveField make_wave_field(const model::Environment& env) {
  return WaveField(discretise(env.waves, env.water_depth_m, env.gravity_m_s2),
                   env.waves.heading_deg, env.water_depth_m);
}

}  // namespace floatsweep::engine::environment
