#include "engine/bodies/rotation.hpp"

#include <cmath>

namespace floatsweep::engine::bodies {
namespace {

// Elementary rotation about axis k (0 = x, 1 = y, 2 = z) by the angle of cosine c and sine s,
// and its derivatives of order n with respect to the angle.
Mat3 elementary(int axis, double c, double s, int order) {
  // Derivatives of (c, s): order 1 -> (-s, c), order 2 -> (-c, -s).
  double cc = c, ss = s;
  if (order == 1) {
    cc = -s;
    ss = c;
  } else if (order == 2) {
    cc = -c;
    ss = -s;
  }
  const double one = order == 0 ? 1.0 : 0.0;
  Mat3 m = Mat3::Zero();
  const int i = (axis + 1) % 3, j = (axis + 2) % 3;
  m(axis, axis) = one;
  m(i, i) = cc;
  m(i, j) = -ss;
  m(j, i) = ss;
  m(j, j) = cc;
  return m;
}

Mat3 elementary(int axis, double angle, int order) {
  return elementary(axis, std::cos(angle), std::sin(angle), order);
}

}  // namespace

Mat3 skew(const core::Vec3& a) {
  Mat3 m;
  m << 0.0, -a.z(), a.y(), a.z(), 0.0, -a.x(), -a.y(), a.x(), 0.0;
  return m;
}

Mat3 rotation_matrix(const EulerAngles& a) {
  return elementary(2, a.yaw, 0) * elementary(1, a.pitch, 0) * elementary(0, a.roll, 0);
}

RotationDerivatives rotation_derivatives(const EulerAngles& a) {
  // R = Rz(yaw) Ry(pitch) Rx(roll); e[axis][order] each factor and its derivatives, from one
  // cosine and sine per angle (this runs at every evaluation of every mounted end).
  const std::array<double, 3> angle = {a.roll, a.pitch, a.yaw};
  std::array<std::array<Mat3, 3>, 3> e;
  for (int ax = 0; ax < 3; ++ax) {
    const double c = std::cos(angle[ax]), s = std::sin(angle[ax]);
    for (int order = 0; order < 3; ++order) e[ax][order] = elementary(ax, c, s, order);
  }
  auto product = [&](const std::array<int, 3>& order) {
    return Mat3(e[2][order[2]] * e[1][order[1]] * e[0][order[0]]);
  };
  RotationDerivatives d;
  d.R = product({0, 0, 0});
  for (int i = 0; i < 3; ++i) {
    std::array<int, 3> o = {0, 0, 0};
    o[i] = 1;
    d.dR[i] = product(o);
  }
  for (int i = 0; i < 3; ++i) {
    for (int j = i; j < 3; ++j) {
      std::array<int, 3> o = {0, 0, 0};
      o[i] += 1;
      o[j] += 1;
      d.d2R[i][j] = product(o);
      d.d2R[j][i] = d.d2R[i][j];
    }
  }
  return d;
}

Mat3 body_rate_matrix(const EulerAngles& a) {
  // omega_b = [phi' - psi' s_theta, theta' c_phi + psi' s_phi c_theta,
  //            -theta' s_phi + psi' c_phi c_theta]
  const double cf = std::cos(a.roll), sf = std::sin(a.roll);
  const double ct = std::cos(a.pitch), st = std::sin(a.pitch);
  Mat3 e;
  e << 1.0, 0.0, -st, 0.0, cf, sf * ct, 0.0, -sf, cf * ct;
  return e;
}

std::array<Mat3, 2> body_rate_matrix_derivatives(const EulerAngles& a) {
  const double cf = std::cos(a.roll), sf = std::sin(a.roll);
  const double ct = std::cos(a.pitch), st = std::sin(a.pitch);
  Mat3 d_roll, d_pitch;
  d_roll << 0.0, 0.0, 0.0, 0.0, -sf, cf * ct, 0.0, -cf, -sf * ct;
  d_pitch << 0.0, 0.0, -ct, 0.0, 0.0, -sf * st, 0.0, 0.0, -cf * st;
  return {d_roll, d_pitch};
}

}  // namespace floatsweep::engine::bodies
