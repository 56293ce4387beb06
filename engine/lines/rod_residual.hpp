#pragma once
// The residual of one rod element alone, fast: what modified Newton evaluates in every
// iteration between factorisations. rod_element.hpp integrates the same terms (rod_terms.hpp)
// together with its six 15 x 15 tangents; this kernel integrates them at all Gauss points at
// once. The Hermite and Lagrange shape values at the Gauss points depend only on the element
// length and are precomputed, and each position component uses only its 4 Hermite unknowns
// instead of 3 x 15 matrices.

#include <array>

#include "engine/lines/rod_element.hpp"

namespace floatsweep::engine::lines {

/// Shape values at the Gauss points of an element of one unstretched length.
struct ElementShapes {
  explicit ElementShapes(double length_m);
  double length_m;
  std::array<std::array<double, 4>, kGaussPoints> a, a1, a2;  ///< A_l, A_l', A_l'' (1, 1/m, 1/m^2)
  std::array<std::array<double, 3>, kGaussPoints> p;          ///< P_m
  std::array<double, kGaussPoints> wl;                        ///< Gauss weight x L, m
  // The same by shape function, then Gauss point ([l][g]): the residual kernel works on all
  // Gauss points at once, a loop the compiler turns into vector instructions.
  std::array<std::array<double, kGaussPoints>, 4> at, a1t, a2t;
  std::array<std::array<double, kGaussPoints>, 3> pt;
};

/// residual_static + residual_dynamic of rod_element (only the static part when
/// !dynamics), with the same units per row.
ElementVector rod_element_residual(const ElementShapes& shapes, const RodProperties& rod,
                                   const SeabedContact& seabed, const ElementState& state,
                                   const FluidAtGauss* fluid, bool dynamics);

}  // namespace floatsweep::engine::lines
