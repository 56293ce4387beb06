#pragma once
// Static equilibrium of ONE line with both ends fixed (an anchor and a given fairlead point),
// by the rod FE of rod_element.hpp. The algorithm (docs/line-model.md):
//   1. start from the elastic catenary of the line (catenary.hpp), per node r, r', lambda;
//   2. assemble the element residuals and tangents over the 8 (N_E + 1) - 1 unknowns (node by
//      node, so the matrix is banded: an element couples 15 consecutive unknowns, half-
//      bandwidth 14); fix the three position unknowns at each end;
//   3. scale: lambda unknowns by a reference tension T_ref (the catenary's fairlead tension),
//      force rows by 1 / T_ref, tangent (moment) rows by 1 / (T_ref L_e), constraint rows by
//      1 / L_e (L_e the mean element length), which brings the OC3 line's Jacobian from
//      ~1e15 to a well-conditioned matrix; factor with Eigen's SparseLU;
//   4. Newton with a backtracking line search on the scaled residual, and gravity (the wet
//      weight) ramped in load steps; a failed step is halved.
// The sea floor is the elastic foundation of the element.

#include <Eigen/Dense>
#include <string>
#include <vector>

#include "engine/lines/rod_element.hpp"

namespace floatsweep::engine::lines {

/// One segment of a line, from end a towards end b.
struct LineSegmentSpec {
  RodProperties rod;      ///< section and hydrodynamic properties
  double length_m = 0.0;  ///< unstretched length, m (> 0)
  int elements = 0;       ///< number of equal elements (> 0)
};

/// A line with both ends fixed in space.
struct LineStaticsProblem {
  std::string name;                       ///< for messages
  std::vector<LineSegmentSpec> segments;  ///< from end a to end b
  Vec3 end_a_m = Vec3::Zero();            ///< end a (s = 0), global, m
  Vec3 end_b_m = Vec3::Zero();            ///< end b (s = total length), global, m
  SeabedContact seabed;                   ///< floor under z = -seabed.depth_m
};

/// Newton controls.
struct LineStaticsOptions {
  double tolerance = 1e-10;  ///< on the scaled residual, max norm (force / T_ref, strain)
  int max_iterations = 50;   ///< Newton iterations per load step
  int load_steps = 1;        ///< initial number of equal gravity steps to full weight
  int max_step_cuts = 8;     ///< halvings of a load step that fails before giving up
};

/// The equilibrium.
struct LineStaticsResult {
  Eigen::VectorXd unknowns;            ///< 8 (N_E + 1) - 1, ordered as in rod_element.hpp
  std::vector<double> node_s_m;        ///< unstretched arc length of each node from end a, m
  std::vector<Vec3> nodes_m;           ///< node positions, m
  std::vector<double> node_tension_n;  ///< true tension lambda |r'| at each node, N
  double tension_a_n = 0.0;            ///< true tension at end a, N
  double tension_b_n = 0.0;            ///< true tension at end b, N
  Vec3 force_on_a_n = Vec3::Zero();    ///< force the line exerts on end a (its reaction), N
  Vec3 force_on_b_n = Vec3::Zero();    ///< force the line exerts on end b (the fairlead), N
  /// Unstretched length below the floor plane z = -depth, m: the touchdown located exactly in
  /// its element (roots of the cubic height).
  double contact_length_m = 0.0;
  /// The rigid-floor equivalent of contact_length_m, m: each touchdown moved back by the
  /// elastic foundation's transition length sqrt(T / (k d)) (docs/line-model.md); compare it
  /// with the catenary's grounded length.
  double grounded_length_m = 0.0;
  double suspended_length_m = 0.0;   ///< total length minus grounded_length_m, m
  double reference_tension_n = 0.0;  ///< T_ref of the scaling, N
  int iterations = 0;                ///< Newton iterations, all load steps
  int load_steps = 0;                ///< load steps taken
};

/// Number of unknowns of a line of `elements` elements: 8 (elements + 1) - 1.
constexpr int line_unknown_count(int elements) {
  return 8 * (elements + 1) - 1;
}

/// The Newton start: the elastic catenary between the ends with the wet weight times
/// load_factor (contact if the lower end is on the floor; falls back to the suspended
/// catenary when the line cannot lie on a frictionless floor), mapped to the unknowns.
/// reference_tension_n receives its largest end tension. Throws std::invalid_argument on bad
/// input and core::NumericalError for impossible geometry (a line too short).
Eigen::VectorXd catenary_start(const LineStaticsProblem& problem, double load_factor,
                               double* reference_tension_n = nullptr);

/// Solves the statics. Throws std::invalid_argument on bad input (no segments, length, EA or
/// element count <= 0), core::NumericalError (t = 0, "line <name>") naming the load step, the
/// iteration and the residual when Newton does not converge.
LineStaticsResult solve_line_statics(const LineStaticsProblem& problem,
                                     const LineStaticsOptions& options = {});

}  // namespace floatsweep::engine::lines
