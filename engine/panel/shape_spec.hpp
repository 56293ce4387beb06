#pragma once
// A hull named by its shape and principal dimensions, as `floatsweep hydro mesh` and the
// bodies file of `hydro solve` give it, and the mesh of shapes.hpp it stands for, with the
// default panel sizes of docs/usage.md.

#include <string>
#include <vector>

#include "engine/panel/mesh.hpp"

namespace floatsweep::engine::panel {

enum class Shape { box, cylinder, hemisphere, ship };

struct ShapeSpec {
  Shape shape = Shape::box;
  /// box: L B T; cylinder: R T; hemisphere: R (m); ship: L_pp B T (m), C_b C_m (-)
  std::vector<double> dims;
  double size_m = 0.0;  ///< target panel size; 0: a default from the dimensions
};

/// The number of dimensions of a shape (3, 2, 1, 5) and their names with units.
std::size_t shape_dimension_count(Shape shape);
const char* shape_dimensions(Shape shape);  ///< "L B T (m)" ...

/// What the dimensions should be when they are not acceptable ("L B T > 0 (m)"), else "".
std::string shape_problem(const ShapeSpec& spec);

/// The mesh (throws std::invalid_argument when shape_problem is not empty). Default sizes:
/// box min(L, B, T) / 8; cylinder 48 panels round; hemisphere 64 round, 16 down; ship T / 4.
Mesh shape_mesh(const ShapeSpec& spec);

/// "vertical cylinder R T 18.595 198.12 m" ...
std::string shape_description(const ShapeSpec& spec);

}  // namespace floatsweep::engine::panel
