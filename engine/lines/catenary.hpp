#pragma once
// The elastic catenary (Irvine 1981; the equations of MAP++ and MoorPy) of a line of one or
// more segments in series, hanging in a vertical plane from an anchor to a fairlead, with
// optional frictionless contact on a flat sea floor through the anchor. It gives the exact
// static shape of a line without bending stiffness: the reference the rod FE converges to,
// and the Newton start of line statics.
//
// Plane coordinates: x horizontal from the anchor towards the fairlead, z up from the anchor;
// s the unstretched arc length from the anchor. H (> 0) and V are the horizontal and vertical
// components of the force the line exerts on the fairlead, pulling it towards the anchor and
// down: the tension there is sqrt(H^2 + V^2). Per segment (w, EA, length l), with V_b and
// V_t the vertical force at its lower and upper ends (V_t = V_b + w l), a = V_t/H, b = V_b/H:
//   suspended:  x = H/w [asinh a - asinh b] + H l / EA
//               z = H/w [sqrt(1 + a^2) - sqrt(1 + b^2)] + (V_b l + w l^2 / 2) / EA
//   touching the floor (V_b < 0 < V_t, contact allowed): grounded length l_g = l - V_t / w,
//               x = l_g + H/w asinh a + H l / EA,  z = H/w [sqrt(1 + a^2) - 1] + V_t^2/(2 w EA)
//   fully grounded (V_t <= 0): x = l (1 + H / EA), z = 0.
// The unknowns (H, V) solve sum x = horizontal span, sum z = vertical span by Newton on the
// analytic (symmetric) Jacobian with a backtracking line search.

#include <string>
#include <vector>

namespace floatsweep::engine::lines {

/// Largest mean strain a line may need to span its ends (30 %, beyond the break strain of any
/// mooring material): beyond it the line is "too short to reach its ends".
inline constexpr double kCatenaryMaxStrain = 0.30;

/// One segment of a catenary, numbered from the anchor.
struct CatenarySegment {
  double length_m = 0.0;        ///< unstretched length, m (> 0)
  double wet_weight_n_m = 0.0;  ///< weight in water per unstretched length, N/m (> 0)
  double ea_n = 0.0;            ///< axial stiffness, N (> 0)
};

/// A catenary problem in its vertical plane.
struct CatenaryProblem {
  std::string name;                       ///< the line, for messages
  double horizontal_span_m = 0.0;         ///< fairlead minus anchor, horizontal distance, m (>= 0)
  double vertical_span_m = 0.0;           ///< fairlead z minus anchor z, m
  std::vector<CatenarySegment> segments;  ///< from the anchor to the fairlead
  /// The anchor lies on the sea floor and the line may rest on it (frictionless). Requires
  /// vertical_span_m >= 0.
  bool seabed_contact = true;
};

/// The solution: fairlead forces, anchor forces, the grounded length.
struct CatenarySolution {
  double h_n = 0.0;                 ///< horizontal force at the fairlead (and everywhere), N
  double v_n = 0.0;                 ///< vertical force on the fairlead, N (down when > 0)
  double anchor_v_n = 0.0;          ///< vertical force on the anchor, N (up when > 0)
  double fairlead_tension_n = 0.0;  ///< sqrt(H^2 + V^2), N
  double anchor_tension_n = 0.0;    ///< sqrt(H^2 + anchor_v^2), N
  double grounded_length_m = 0.0;   ///< unstretched length resting on the floor, m
  int iterations = 0;               ///< Newton iterations used
};

/// A point of the solved line, at unstretched arc length s from the anchor.
struct CatenaryPoint {
  double x_m = 0.0;        ///< horizontal distance from the anchor, m
  double z_m = 0.0;        ///< height above the anchor, m
  double dx_ds = 0.0;      ///< dx/ds = (H / T)(1 + T / EA)
  double dz_ds = 0.0;      ///< dz/ds = (V(s) / T)(1 + T / EA)
  double tension_n = 0.0;  ///< true tension T, N
  double ea_n = 0.0;       ///< EA of the segment the point is in, N
};

/// Solves the catenary. Throws std::invalid_argument for non-positive lengths, weights or EA,
/// or contact with the fairlead below the anchor; core::NumericalError (t = 0, component
/// "line <name>") when the line is too short to reach its ends (see kCatenaryMaxStrain) or
/// Newton fails from every start.
CatenarySolution solve_catenary(const CatenaryProblem& problem);

/// The solved line at arc length s_m in [0, total length] from the anchor.
CatenaryPoint catenary_point(const CatenaryProblem& problem, const CatenarySolution& solution,
                             double s_m);

}  // namespace floatsweep::engine::lines
