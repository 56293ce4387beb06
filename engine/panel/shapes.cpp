#include "engine/panel/shapes.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <stdexcept>

namespace floatsweep::engine::panel {

namespace {

using Surface = std::function<core::Vec3(double s, double t)>;

// An ns x nt grid of panels on r(s, t), s, t in [0, 1], oriented so that each normal points
// away from `inside(centroid)` (a point of the body's interior near the panel).
void add_grid(Mesh& m, const Surface& r, int ns, int nt,
              const std::function<core::Vec3(const core::Vec3&)>& inside) {
  const int base = static_cast<int>(m.vertices.size());
  for (int j = 0; j <= nt; ++j)
    for (int i = 0; i <= ns; ++i) m.vertices.push_back(r(double(i) / ns, double(j) / nt));
  auto id = [&](int i, int j) { return base + j * (ns + 1) + i; };
  for (int j = 0; j < nt; ++j) {
    for (int i = 0; i < ns; ++i) {
      PanelIndices p{id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)};
      m.panels.push_back(p);
      const PanelGeometry g = panel_geometry(m, m.size() - 1);
      if (g.area_m2 > 0 && g.normal.dot(g.centroid - inside(g.centroid)) < 0)
        m.panels.back() = {p[0], p[3], p[2], p[1]};
    }
  }
}

int count(double length, double size) {
  return std::max(1, int(std::ceil(length / size - 1e-9)));
}

}  // namespace

Mesh box_mesh(double l, double b, double t, double size) {
  if (!(l > 0 && b > 0 && t > 0 && size > 0)) throw std::invalid_argument("box_mesh: sizes > 0");
  Mesh m;
  const int nx = count(l, size), ny = count(b, size), nz = count(t, size);
  auto inside = [t](const core::Vec3&) { return core::Vec3(0, 0, -t / 2); };
  add_grid(
      m, [&](double s, double u) { return core::Vec3(l * (s - 0.5), b * (u - 0.5), -t); }, nx, ny,
      inside);
  for (const double side : {-1.0, 1.0}) {
    add_grid(
        m, [&](double s, double u) { return core::Vec3(side * l / 2, b * (s - 0.5), -t * u); }, ny,
        nz, inside);
    add_grid(
        m, [&](double s, double u) { return core::Vec3(l * (s - 0.5), side * b / 2, -t * u); }, nx,
        nz, inside);
  }
  m.bodies = {{0, m.size()}};
  return m;
}

Mesh cylinder_mesh(double r, double t, int around) {
  if (!(r > 0 && t > 0 && around >= 3))
    throw std::invalid_argument("cylinder_mesh: r, t > 0, around >= 3");
  Mesh m;
  const double pi = std::numbers::pi;
  const double size = 2 * pi * r / around;
  const int nz = count(t, size), nr = count(r, size);
  auto inside = [t](const core::Vec3& c) {
    return core::Vec3(0, 0, std::max(c.z(), -t) / 2 - t / 4);
  };
  add_grid(
      m,
      [&](double s, double u) {
        return core::Vec3(r * std::cos(2 * pi * s), r * std::sin(2 * pi * s), -t * u);
      },
      around, nz, inside);
  add_grid(
      m,
      [&](double s, double u) {
        return core::Vec3(r * u * std::cos(2 * pi * s), r * u * std::sin(2 * pi * s), -t);
      },
      around, nr, [t](const core::Vec3& c) { return core::Vec3(c.x(), c.y(), -t / 2); });
  m.bodies = {{0, m.size()}};
  return m;
}

namespace {

struct Taper {
  double midbody, entrance, run, p;  // m, m, m, -
};

Taper taper(const ShipParticulars& s) {
  const double cp = s.c_b / s.c_m;
  if (!(cp > 0 && cp < 1)) throw std::invalid_argument("ship_mesh: C_b / C_m must lie in (0, 1)");
  Taper tp;
  if (cp >= 2.0 / 3.0) {
    tp.p = 2.0;
    tp.midbody = s.l_pp_m * (1 - 3 * (1 - cp));
  } else {
    tp.p = cp / (1 - cp);
    tp.midbody = 0.0;
  }
  tp.entrance = 0.4 * (s.l_pp_m - tp.midbody);
  tp.run = 0.6 * (s.l_pp_m - tp.midbody);
  return tp;
}

}  // namespace

double ship_bilge_radius(const ShipParticulars& s) {
  return std::sqrt((1 - s.c_m) * s.b_m * s.t_m / (2 - std::numbers::pi / 2));
}

double ship_breadth_factor(const ShipParticulars& s, double x) {
  const Taper tp = taper(s);
  const double fore = s.l_pp_m / 2 - tp.entrance;  // the midbody's forward end
  const double aft = fore - tp.midbody;            // and its after end
  if (x > fore) return std::max(0.0, 1 - std::pow((x - fore) / tp.entrance, tp.p));
  if (x < aft) return std::max(0.0, 1 - std::pow((aft - x) / tp.run, tp.p));
  return 1.0;
}

Mesh ship_mesh(const ShipParticulars& s, int along, int girth) {
  if (!(s.l_pp_m > 0 && s.b_m > 0 && s.t_m > 0 && s.c_m > 0 && s.c_m <= 1 && s.c_b > 0))
    throw std::invalid_argument("ship_mesh: L, B, T, C_b > 0 and 0 < C_m <= 1");
  if (along < 2 || girth < 3) throw std::invalid_argument("ship_mesh: along >= 2, girth >= 3");
  const double half_b = s.b_m / 2, t = s.t_m, pi = std::numbers::pi;
  const double r = ship_bilge_radius(s);
  if (!(r <= std::min(half_b, t)))
    throw std::invalid_argument("ship_mesh: C_m too small for B and T");
  const double flat = half_b - r, arc = pi * r / 2, side = t - r, g_total = flat + arc + side;
  // the half-section from the keel (y = 0, z = -T) to the waterline, by girth fraction
  auto section = [=](double g) -> std::pair<double, double> {
    const double sg = g * g_total;
    if (sg <= flat) return {sg, -t};
    if (sg <= flat + arc && r > 0) {
      const double phi = (sg - flat) / r;
      return {flat + r * std::sin(phi), -t + r - r * std::cos(phi)};
    }
    return {half_b, -t + r + (sg - flat - arc)};
  };
  Mesh m;
  for (const double sign : {1.0, -1.0}) {
    add_grid(
        m,
        [&](double u, double g) {
          const double x = s.l_pp_m * (u - 0.5);
          const auto [y, z] = section(g);
          return core::Vec3(x, sign * ship_breadth_factor(s, x) * y, z);
        },
        along, girth,
        [&](const core::Vec3& c) {
          return core::Vec3(c.x(), 0.0, std::min(c.z(), -1e-3 * t) * 0.5 - 0.25 * t);
        });
  }
  m.bodies = {{0, m.size()}};
  return m;
}

}  // namespace floatsweep::engine::panel
