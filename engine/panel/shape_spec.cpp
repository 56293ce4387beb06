#include "engine/panel/shape_spec.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "engine/panel/shapes.hpp"

namespace floatsweep::engine::panel {

namespace {

std::string list(const std::vector<double>& v) {
  std::ostringstream s;
  for (std::size_t i = 0; i < v.size(); ++i) s << (i ? " " : "") << v[i];
  return s.str();
}

int panels_for(double length_m, double size_m) {
  return std::max(1, static_cast<int>(std::ceil(length_m / size_m - 1e-9)));
}

ShipParticulars ship_of(const std::vector<double>& d) {
  return {d[0], d[1], d[2], d[3], d[4]};
}

}  // namespace

std::size_t shape_dimension_count(Shape shape) {
  switch (shape) {
    case Shape::box:
      return 3;
    case Shape::cylinder:
      return 2;
    case Shape::hemisphere:
      return 1;
    case Shape::ship:
      return 5;
  }
  return 0;
}

const char* shape_dimensions(Shape shape) {
  switch (shape) {
    case Shape::box:
      return "L B T (m)";
    case Shape::cylinder:
      return "R T (m)";
    case Shape::hemisphere:
      return "R (m)";
    case Shape::ship:
      return "L_pp B T (m) C_b C_m (-)";
  }
  return "";
}

std::string shape_problem(const ShapeSpec& s) {
  const std::size_t n = shape_dimension_count(s.shape);
  bool positive = s.dims.size() == n;
  for (std::size_t i = 0; positive && i < n; ++i)
    positive = s.dims[i] > 0 && std::isfinite(s.dims[i]);
  if (s.shape == Shape::ship) {
    if (!positive) return "L_pp B T > 0 (m) and 0 < C_b < C_m <= 1";
    const ShipParticulars p = ship_of(s.dims);
    if (!(p.c_m <= 1) || !(p.c_b < p.c_m)) return "L_pp B T > 0 (m) and 0 < C_b < C_m <= 1";
    if (!(ship_bilge_radius(p) <= std::min(p.b_m / 2, p.t_m)))
      return "C_m large enough for a bilge radius within B/2 and T";
    return "";
  }
  if (!positive) {
    switch (s.shape) {
      case Shape::box:
        return "L B T > 0 (m)";
      case Shape::cylinder:
        return "R T > 0 (m)";
      default:
        return "R > 0 (m)";
    }
  }
  return "";
}

Mesh shape_mesh(const ShapeSpec& s) {
  if (const std::string p = shape_problem(s); !p.empty())
    throw std::invalid_argument("shape_mesh: expected " + p + ", found " + list(s.dims));
  const auto& d = s.dims;
  const double size = s.size_m;
  switch (s.shape) {
    case Shape::box:
      return box_mesh(d[0], d[1], d[2], size > 0 ? size : std::min({d[0], d[1], d[2]}) / 8);
    case Shape::cylinder:
      return cylinder_mesh(
          d[0], d[1], size > 0 ? std::max(3, panels_for(2 * std::numbers::pi * d[0], size)) : 48);
    case Shape::hemisphere: {
      const int around = size > 0 ? std::max(3, panels_for(2 * std::numbers::pi * d[0], size)) : 64;
      return hemisphere_mesh(d[0], around, std::max(1, around / 4));
    }
    case Shape::ship: {
      const ShipParticulars p = ship_of(d);
      const double h = size > 0 ? size : p.t_m / 4;
      return ship_mesh(p, std::max(2, panels_for(p.l_pp_m, h)),
                       std::max(3, panels_for(p.b_m / 2 + p.t_m, h)));
    }
  }
  throw std::invalid_argument("shape_mesh: unknown shape");
}

std::string shape_description(const ShapeSpec& s) {
  switch (s.shape) {
    case Shape::box:
      return "box " + list(s.dims) + " m";
    case Shape::cylinder:
      return "vertical cylinder R T " + list(s.dims) + " m";
    case Shape::hemisphere:
      return "hemisphere R " + list(s.dims) + " m";
    case Shape::ship:
      return "ship L_pp B T C_b C_m " + list(s.dims);
  }
  return "";
}

}  // namespace floatsweep::engine::panel
