#pragma once
// One finite element of Garrett's extensible rod (docs/line-model.md), as a pure function
// of its unknowns. Everything the line model assembles comes from here. The terms below are
// written once, at a point, in rod_terms.hpp; rod_element integrates them with their tangents,
// rod_element_residual (rod_residual.hpp) the residual alone.
//
// ---------------------------------------------------------------- unknowns (15), in order
//   0 x1   1 x1'   2 y1   3 y1'   4 z1   5 z1'   6 lambda1      node 1 (s = 0)
//   7 lambda_mid                                               mid-element (s = L/2)
//   8 x2   9 x2'  10 y2  11 y2'  12 z2  13 z2'  14 lambda2      node 2 (s = L)
// (the FEAMooring order). A line of N_E elements numbers its 8 (N_E + 1) - 1 unknowns node by
// node: node n starts at 8 n, the mid lambda of element e sits at 8 e + 7, and element e
// touches the 15 consecutive unknowns 8 e ... 8 e + 14 (RodLayout below).
// s is the UNSTRETCHED arc length (m); ' = d/ds, so |r'| = 1 + strain. Global axes, z up,
// the mean free surface at z = 0 and the sea floor at z = -depth.
//
// ---------------------------------------------------------------- interpolation, xi = s / L
//   r_i = A_l U_il, A = {1 - 3xi^2 + 2xi^3, L(xi - 2xi^2 + xi^3), 3xi^2 - 2xi^3, L(xi^3 - xi^2)}
//   lambda = P_m lambda_m, P = {1 - 3xi + 2xi^2, 4xi(1 - xi), xi(2xi - 1)}
//
// ---------------------------------------------------------------- residual (sign convention)
//   R_il = int [ EI r_i'' A_l'' + lambda r_i' A_l' + (M r_tt)_i A_l - q_i A_l ] ds
//   G_m  = int P_m [ |r'| (1 - lambda / EA) - 1 ] ds
// R is the weak form "internal minus external": at equilibrium the assembled R at an end node
// equals the force (N) the support exerts ON the line there, so the line pulls its fairlead
// with -R. The section force is lambda r' (B = 0), hence the TRUE tension T = lambda |r'|;
// lambda is not the tension (it differs by the factor 1 + strain).
//
// ---------------------------------------------------------------- the constraint
// Garrett's 1/2 (r'.r' - 1) = lambda / EA is a small-strain law. We impose instead the law
// of the line, T = EA e with e = |r'| - 1 and T = lambda |r'|:
//   (|r'| - 1) - lambda |r'| / EA = 0   <=>   g = |r'| (1 - lambda / EA) - 1 = 0,
// weighted by P_m. Newton terms, with tau = r' / |r'| and d|r'| / dr' = tau:
//   dG_m / dU_jk    =  int P_m (1 - lambda / EA) tau_j A_k' ds
//   dG_m / dlambda_n = -int P_m P_n |r'| / EA ds
//   dR_il / dlambda_n = int P_n r_i' A_l' ds      (unchanged from Garrett)
// The tangent is not symmetric (dG/dU != (dR/dlambda)^T): assemble for a general solver.
// Bending (EI) keeps Garrett's lambda = T - EI kappa^2 out of the law: exact for EI = 0.
//
// ---------------------------------------------------------------- loads q (N per m of s)
//   weight:  -w e_z (wet weight w, N/m, per unstretched length)
//   fluid inertia (Froude-Krylov + added mass, area A_c = pi d^2 / 4):
//            rho_w A_c [(1 + Ca_n) N + (1 + Ca_t) tau tau^T] a_fluid,  N = I - tau tau^T
//   added mass in M: M = m I + rho_w A_c [Ca_n N + Ca_t tau tau^T]
//   drag (relative velocity v = u_fluid - r_t, v_n = N v, v_t = tau tau^T v):
//            1/2 rho_w d Cd_n |v_n| v_n + 1/2 rho_w pi d Cd_t |v_t| v_t   (MoorDyn's convention)
//   sea floor, penetration delta = -depth - z > 0, contact width d:
//            e_z d (k delta - c z_t delta / delta_w)   (k Pa/m, c Pa s/m; Hunt and
//            Crossley's damping, c at the penetration delta_w = w / (k d) of the wet weight w)
//   sea-floor friction (dynamics), regularised Coulomb on the horizontal velocity v_h:
//            -mu N v_h / sqrt(|v_h|^2 + v_e^2),  N = k d delta,  v_e = kFrictionSpeed_m_s
//            (full Coulomb force above a few v_e, viscous below it; none in statics)
// Hydrodynamic loads act per unstretched length (strain < a few per cent). Fluid kinematics
// are given at the Gauss points and held fixed: their gradient is left out of dR/dU. The
// floor's spring, damper and friction are integrated over the part of the element below the
// plane; all three vanish at that part's ends, so their motion with U adds nothing to dR/dU.
// (A damper switched on at delta = 0 jumps there: where a line lies tangent to the floor its
// integral is not differentiable in U, and Newton cycled at grounded nodes.)
//
// ---------------------------------------------------------------- quadrature
// 4-point Gauss-Legendre (exact to degree 7): it integrates every polynomial term exactly
// (K0, K1 and lambda r' A_l' of degree 6, M with constant tau). |r'| (in the constraint) and
// the drag are smooth but not polynomial; FEAMooring takes 6 points for them, but 6 changed
// no statics figure of tests/engine/lines_statics_test.cpp beyond 1e-7 relative and costs
// half as much again in every residual. The sea-floor terms are integrated exactly: 4 points
// for the spring (degree 6) and 5 for the damper (degree 9) on each sub-interval below the
// floor plane, split at the roots of the cubic height, so quadrature does not blur the touchdown
// kink (the cubic interpolation across it still limits the accuracy there: docs/line-model.md).

#include <Eigen/Dense>
#include <array>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "engine/core/types.hpp"
#include "engine/model/model.hpp"

namespace floatsweep::engine::lines {

/// Where the element's unknowns sit (the numbering above), in an element and along a line:
/// what a line of these elements needs to know of them, as compile-time constants.
struct RodLayout {
  /// unknowns from one node to the next along a line: the node's x, x', y, y', z, z', lambda
  /// and the mid lambda of the element that starts there
  static constexpr int kNodeStride = 8;
  static constexpr int kElementUnknowns = 15;  ///< an element's, from its first node's x on
  /// of a line's Newton block: an element couples kElementUnknowns consecutive unknowns
  static constexpr int kHalfBandwidth = kElementUnknowns - 1;

  /// unknowns of a line of `elements` elements
  static constexpr int line_unknowns(int elements) { return kNodeStride * (elements + 1) - 1; }
  /// the first unknown of element e (node e's x)
  static constexpr int element_first(int e) { return kNodeStride * e; }
  /// node n's position component i (0 x, 1 y, 2 z), m, and its tangent component (d/ds), -
  static constexpr int position(int n, int i) { return kNodeStride * n + 2 * i; }
  static constexpr int tangent(int n, int i) { return kNodeStride * n + 2 * i + 1; }
  /// node n's lambda and element e's mid lambda, N
  static constexpr int node_lambda(int n) { return kNodeStride * n + 6; }
  static constexpr int mid_lambda(int e) { return kNodeStride * e + 7; }

  enum class Kind { position, tangent, multiplier };
  /// What unknown k of a line is (of an element too: an element starts at a node). The
  /// lambdas are the multipliers of the constraint: unknowns in N, their rows in m.
  static constexpr Kind kind(int k) {
    const int r = k % kNodeStride;
    if (r >= 6) return Kind::multiplier;
    return r % 2 == 0 ? Kind::position : Kind::tangent;
  }
  static constexpr bool is_multiplier(int k) { return kind(k) == Kind::multiplier; }
  /// the component (0 x, 1 y, 2 z) of a position or tangent unknown k
  static constexpr int component(int k) { return (k % kNodeStride) / 2; }
  /// "node 3 z'", "element 2 lambda_mid": unknown k of a line
  static std::string name(int k);
};

inline constexpr int kElementDofs = RodLayout::kElementUnknowns;  ///< unknowns per element
inline constexpr int kGaussPoints = 4;  ///< Gauss-Legendre points per element

using core::Vec3;  // the one Vec3 (core/types.hpp)
using ElementVector = Eigen::Matrix<double, kElementDofs, 1>;
using ElementMatrix = Eigen::Matrix<double, kElementDofs, kElementDofs>;

/// Element index of position component i (0 x, 1 y, 2 z) and Hermite function l (0 r(0),
/// 1 r'(0), 2 r(L), 3 r'(L)).
constexpr int position_index(int i, int l) {
  return l % 2 == 0 ? RodLayout::position(l / 2, i) : RodLayout::tangent(l / 2, i);
}
/// Element index of lambda at P-node m (0 node 1, 1 mid, 2 node 2).
constexpr int lambda_index(int m) {
  return m == 1 ? RodLayout::mid_lambda(0) : RodLayout::node_lambda(m / 2);
}
static_assert(position_index(2, 3) == 13 && lambda_index(0) == 6 && lambda_index(1) == 7 &&
              lambda_index(2) == kElementDofs - 1);

/// The shape functions of the interpolation above at xi in [0, 1], element length length_m:
/// A_l (the r' functions in m), A_l' (1/m for the r functions), A_l'' (1/m^2, 1/m) for
/// l = r(0), r'(0), r(L), r'(L), and P_m (-) for lambda at node 1, mid, node 2.
struct ShapeValues {
  std::array<double, 4> a, a1, a2;
  std::array<double, 3> p;
};
constexpr ShapeValues shape_values(double length_m, double xi) {
  const double x2 = xi * xi, x3 = x2 * xi, L = length_m;
  return {{1 - 3 * x2 + 2 * x3, L * (xi - 2 * x2 + x3), 3 * x2 - 2 * x3, L * (x3 - x2)},
          {(-6 * xi + 6 * x2) / L, 1 - 4 * xi + 3 * x2, (6 * xi - 6 * x2) / L, 3 * x2 - 2 * xi},
          {(-6 + 12 * xi) / (L * L), (-4 + 6 * xi) / L, (6 - 12 * xi) / (L * L), (6 * xi - 2) / L},
          {1 - 3 * xi + 2 * x2, 4 * xi * (1 - xi), xi * (2 * xi - 1)}};
}

/// Section and hydrodynamic properties of a rod (one line type in water).
struct RodProperties {
  double ea_n = 0.0;                  ///< axial stiffness EA, N (> 0)
  double ei_n_m2 = 0.0;               ///< bending stiffness EI, N m^2 (>= 0)
  double mass_per_length_kg_m = 0.0;  ///< dry mass per unstretched length, kg/m
  double wet_weight_n_m = 0.0;        ///< weight minus buoyancy per unstretched length, N/m
  double diameter_m = 0.0;            ///< hydrodynamic (volume-equivalent) diameter, m
  double cd_normal = 0.0;             ///< drag coefficient on d, normal flow (-)
  double cd_tangential = 0.0;         ///< drag coefficient on pi d, axial flow (-)
  double ca_normal = 0.0;             ///< added-mass coefficient, normal (-)
  double ca_tangential = 0.0;         ///< added-mass coefficient, axial (-)
  double water_density_kg_m3 = 1025.0;
};

/// Rod properties of a line type: wet weight from the type when given, else
/// (m - rho_w pi d^2 / 4) g. Throws std::invalid_argument for EA <= 0, EI < 0, d <= 0.
RodProperties rod_properties(const model::LineType& type, double water_density_kg_m3,
                             double gravity_m_s2);

/// Speed below which sea-floor friction is regularised (viscous), m/s: a hundredth of the
/// ~1 m/s of a sliding chain's touchdown, so the Coulomb force is reached at slow drift.
inline constexpr double kFrictionSpeed_m_s = 0.01;

/// The sea floor as an elastic foundation under the plane z = -depth_m.
struct SeabedContact {
  bool enabled = true;
  double depth_m = 0.0;             ///< water depth, m (floor at z = -depth_m)
  double stiffness_pa_per_m = 0.0;  ///< per unit contact area (diameter x length), Pa/m
  double damping_pa_s_per_m = 0.0;  ///< per unit contact area, Pa s/m
  double friction = 0.0;            ///< Coulomb coefficient mu (-), >= 0
};

/// Fluid velocity (m/s) and acceleration (m/s^2) at the element's Gauss points, global axes.
/// Default-constructed: still water.
struct FluidAtGauss {
  // Eigen's vectors are not zeroed by value-initialisation: fill them explicitly
  FluidAtGauss() {
    velocity.fill(Vec3::Zero());
    acceleration.fill(Vec3::Zero());
  }
  std::array<Vec3, kGaussPoints> velocity;
  std::array<Vec3, kGaussPoints> acceleration;
};

/// The element's unknowns U (m, -, N), their rates and second rates.
struct ElementState {
  ElementVector u = ElementVector::Zero();
  ElementVector u_dot = ElementVector::Zero();
  ElementVector u_ddot = ElementVector::Zero();
};

/// Residual and tangents. The full residual is residual_static + residual_dynamic and
/// dR/dU = stiffness_static + stiffness_dynamic. Units per row: position rows N, tangent rows
/// N m, constraint rows m.
struct ElementOutput {
  ElementVector residual_static;    ///< internal forces, weight, floor spring; constraint G
  ElementVector residual_dynamic;   ///< inertia, added mass, fluid inertia, drag, floor damper
  ElementMatrix stiffness_static;   ///< d residual_static / dU
  ElementMatrix stiffness_dynamic;  ///< d residual_dynamic / dU (through tau)
  ElementMatrix damping;            ///< d residual / dU_dot
  ElementMatrix mass;               ///< d residual / dU_ddot
  double tension_start_n = 0.0;     ///< true tension lambda |r'| at s = 0, N
  double tension_end_n = 0.0;       ///< true tension lambda |r'| at s = L, N
};

/// Gauss abscissae xi in (0, 1) and weights (summing to 1).
const std::array<double, kGaussPoints>& gauss_xi();
const std::array<double, kGaussPoints>& gauss_weights();

/// Global positions (m) of the Gauss points, for evaluating the fluid kinematics.
std::array<Vec3, kGaussPoints> gauss_positions(double length_m, const ElementVector& u);

/// Position r (m) and tangent r' at xi in [0, 1] of an element of length length_m.
Vec3 element_position(double length_m, const ElementVector& u, double xi);
Vec3 element_tangent(double length_m, const ElementVector& u, double xi);
/// lambda (N) at xi in [0, 1].
double element_lambda(const ElementVector& u, double xi);

/// At most two parts of an element below a plane: a cubic height has at most three roots.
/// A fixed array, not a heap vector: it is asked for in every residual evaluation.
class ContactIntervals {
 public:
  using Interval = std::pair<double, double>;
  void push(double xi0, double xi1) {
    if (n_ == 2) throw std::logic_error("a cubic is below a plane in at most two parts");
    parts_[static_cast<std::size_t>(n_++)] = {xi0, xi1};
  }
  bool empty() const { return n_ == 0; }
  int size() const { return n_; }
  const Interval* begin() const { return parts_.data(); }
  const Interval* end() const { return parts_.data() + n_; }
  const Interval& front() const { return parts_[0]; }
  const Interval& back() const { return parts_[static_cast<std::size_t>(n_ - 1)]; }
  Interval& back() { return parts_[static_cast<std::size_t>(n_ - 1)]; }

 private:
  std::array<Interval, 2> parts_{};
  int n_ = 0;
};

/// The parts [xi0, xi1] of the element below the floor plane z = -depth_m (exact roots of the
/// cubic height), in increasing order.
ContactIntervals contact_intervals(double length_m, const ElementVector& u, double depth_m);

/// Evaluates one element of unstretched length length_m (> 0). fluid == nullptr: still water.
/// dynamics == false: the dynamic residual and the damping/mass/dynamic-stiffness tangents
/// are left zero (statics). Throws std::invalid_argument for a negative friction.
ElementOutput rod_element(double length_m, const RodProperties& rod, const SeabedContact& seabed,
                          const ElementState& state, const FluidAtGauss* fluid = nullptr,
                          bool dynamics = true);

/// The sea-floor foundation terms of one element (part of rod_element): added to `out`'s
/// static and dynamic residuals and tangents, and/or to `residual` (their sum), either may be
/// null. Assumes seabed.enabled.
/// The floor damper alone, added to `residual` (dynamics; rod_element_residual's element
/// lying wholly on the floor takes its spring and friction at its own Gauss points).
/// `parts`: contact_intervals of the element.
void add_floor_damper(double length_m, const RodProperties& rod, const SeabedContact& seabed,
                      const ElementState& state, const ContactIntervals& parts,
                      ElementVector& residual);

void add_seabed(double length_m, const RodProperties& rod, const SeabedContact& seabed,
                const ElementState& state, bool dynamics, ElementOutput* out,
                ElementVector* residual = nullptr);

}  // namespace floatsweep::engine::lines
