#pragma once
// The Model: an immutable, typed image of one case file (docs/input-reference.md).
// io/case_reader fills it and does all validation; the engine only reads it.
// Everything here is SI and angles are RADIANS (the reader converts the file's degrees),
// except headings, which stay in degrees as the contract reports them (`*_deg`).

#include <Eigen/Dense>
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "engine/core/errors.hpp"
#include "engine/core/types.hpp"

namespace floatsweep::model {

using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat3 = Eigen::Matrix3d;
using Mat6 = Eigen::Matrix<double, 6, 6>;

/// Body DOF order everywhere: surge, sway, heave, roll, pitch, yaw.
inline constexpr std::array<const char*, 6> kDofNames = {"surge", "sway",  "heave",
                                                         "roll",  "pitch", "yaw"};

// ---------------------------------------------------------------- environment
enum class WaveSpectrum { none, jonswap, pierson_moskowitz, regular };

/// How JONSWAP's gamma-shape is scaled (docs/environment.md, section 1).
enum class WaveNormalisation {
  exact,  ///< computed so that the variance is Hs^2/16 (the default)
  dnv     ///< DNV-RP-C205 3.5.5.2, A = 1 - 0.287 ln gamma (1.75 % low at gamma = 7)
};

struct Waves {
  WaveSpectrum spectrum = WaveSpectrum::none;
  double hs_m = 0.0;             ///< significant wave height
  double tp_s = 0.0;             ///< peak period
  double gamma = 1.0;            ///< JONSWAP peak enhancement (-)
  double heading_deg = 0.0;      ///< direction of travel, CCW from +x
  double omega_min_rad_s = 0.0;  ///< discretisation range
  double omega_max_rad_s = 0.0;
  int components = 0;
  core::SourceLocation components_where;  ///< the `components` key (or the waves' mapping)
  std::uint64_t seed = 1;
  double height_m = 0.0;  ///< regular waves: crest-to-trough height
  double period_s = 0.0;  ///< regular waves: period
  /// JONSWAP only: how the spectrum is scaled (exact: its variance is Hs^2/16)
  WaveNormalisation normalisation = WaveNormalisation::exact;
};

enum class WindSpectrum { none, api, npd, constant };

struct Wind {
  WindSpectrum spectrum = WindSpectrum::none;
  double speed_m_s = 0.0;  ///< 1-hour mean speed at reference_height_m
  double reference_height_m = 10.0;
  double heading_deg = 0.0;
  std::uint64_t seed = 1;
};

struct Seabed {
  double stiffness_pa_per_m = 3.0e6;  ///< vertical penalty per unit contact area
  double damping_pa_s_per_m = 3.0e5;
  double friction = 0.0;  ///< Coulomb coefficient (-)
};

struct CurrentPoint {
  double depth_m = 0.0;  ///< below the surface, positive down
  double speed_m_s = 0.0;
};

struct Current {
  double heading_deg = 0.0;
  std::vector<CurrentPoint> profile;  ///< empty: no current
};

struct Environment {
  double water_depth_m = 0.0;
  double water_density_kg_m3 = 1025.0;
  double air_density_kg_m3 = 1.225;
  double gravity_m_s2 = 9.80665;
  Waves waves;
  Wind wind;
  Seabed seabed;
  Current current;
};

// ---------------------------------------------------------------- hydrodynamic data
struct HydroSet {
  std::string name;
  std::string wamit_path;       ///< resolved against the case file's folder, no extension
  double length_scale_m = 1.0;  ///< WAMIT ULEN
  double memory_s = 60.0;       ///< radiation memory kept in the convolution (extension key)
  /// Where the set's bodies were when its coefficients were computed, one per body of the
  /// set: (x m, y m, yaw deg) in the case's frame (extension key `body_positions`); empty: not
  /// given. A body placed elsewhere is refused: its coefficients would be another layout's.
  std::vector<core::Vec3> body_positions;
  core::SourceLocation where;
  core::SourceLocation wamit_where;  ///< the `wamit` key, for a data set that is not there
};

// ---------------------------------------------------------------- bodies
enum class HullLoadModel { none, table, coefficient, morison };

/// One Morison strip of a body's current load (`morison` model): a segment of a cylinder on
/// the body's z axis (through HullLoad::centre_m), loaded by normal drag only.
struct MorisonStrip {
  double z_top_m = 0.0;     ///< body axes, above z_bottom_m
  double z_bottom_m = 0.0;  ///< body axes
  double diameter_m = 0.0;  ///< > 0
  double cd = 0.0;          ///< normal drag coefficient (-), >= 0
};

/// Wind or current load on a hull.
struct HullLoad {
  HullLoadModel model = HullLoadModel::none;
  double frontal_area_m2 = 0.0;
  double lateral_area_m2 = 0.0;
  double length_m = 0.0;   ///< Lpp, for current tables and the yaw-moment arm
  double draft_m = 0.0;    ///< T, for current tables
  std::string table_path;  ///< resolved; CSV columns angle_deg, cx, cy, cmz
  /// The table's rows (angle_deg, cx, cy, cmz), angle from 0 to 180 (mirrored) or 360.
  std::vector<std::array<double, 4>> table;
  double coefficient = 0.0;  ///< `coefficient` model: F = c V^2, N s^2/m^2
  core::Vec3 centre_m =
      core::Vec3::Zero();  ///< point of action, body axes; `morison`: (x, y, 0) of the axis
  std::vector<MorisonStrip> strips;  ///< `morison` model (current only), in the file's order
};

enum class AppliedLoadKind { constant, harmonic, time_series };

/// A load at the body's reference point, global axes: N and N·m.
struct AppliedLoad {
  AppliedLoadKind kind = AppliedLoadKind::constant;
  Vec6 value = Vec6::Zero();   ///< constant: the load; harmonic: the amplitude
  double period_s = 0.0;       ///< harmonic
  double phase_rad = 0.0;      ///< harmonic: a cos(2 pi t / T + phase)
  std::vector<double> time_s;  ///< time series, strictly increasing
  std::vector<Vec6> series;    ///< time series values, one per time
  std::string source_path;     ///< time series CSV (for messages)
  core::SourceLocation where;
};

enum class HydrostaticsSource { none, wamit, matrix };

struct HydroRef {
  std::string set;  ///< empty: the body has no hydrodynamic data set
  int body = 1;     ///< 1-based body index within the set
  /// The body's single-body data set (computed with the body alone in the water), which
  /// `interaction: none` uses (extension key `alone: NAME` or `{set: NAME, body: N}`); empty:
  /// not given.
  std::string alone_set;
  int alone_body = 1;  ///< 1-based body index within alone_set
};

/// A turret (docs/theory.md section 5b): a turntable that carries the lines ending on it
/// (LineEnd::turret) and turns about the hull's vertical axis through `point_m` on a bearing;
/// its yaw is an unknown of its own, everything else is rigid with the hull.
struct Turret {
  core::Vec3 point_m = core::Vec3::Zero();  ///< the turret's centre, body axes (m)
  double inertia_zz_kg_m2 = 0.0;     ///< the turntable's yaw inertia about its axis, kg m^2, >= 0
  double damping_n_m_s_rad = 0.0;    ///< the bearing's linear damping, N m s/rad, >= 0
  double friction_moment_n_m = 0.0;  ///< the bearing's Coulomb friction moment, N m, >= 0
  /// the relative rate below which the friction is regularised (viscous), rad/s, > 0; unset:
  /// bodies::kBearingSlipRate_rad_s
  std::optional<double> slip_rate_rad_s;
  core::SourceLocation where;
};

struct Body {
  std::string name;
  HydroRef hydro;
  double mass_kg = 0.0;
  core::Vec3 cog_m = core::Vec3::Zero();  ///< body axes, relative to the reference point
  Mat3 inertia_cog_kg_m2 = Mat3::Zero();  ///< about the cog, body axes (from radii or matrix)
  Vec6 position = Vec6::Zero();  ///< initial x y z (m) roll pitch yaw (rad), reference point
  HydrostaticsSource hydrostatics = HydrostaticsSource::none;
  Mat6 hydrostatic_matrix = Mat6::Zero();  ///< N/m, N, N·m/rad (when `matrix`)
  std::optional<double> displaced_volume_m3;
  Mat6 linear_damping = Mat6::Zero();     ///< body axes, N s/m, N m s/rad ...
  Mat6 quadratic_damping = Mat6::Zero();  ///< body axes, F_i = -sum_j Bq_ij |v_j| v_j
  HullLoad wind;
  HullLoad current;
  std::array<bool, 6> fixed_dofs{};  ///< true: the DOF stays at its initial value
  Mat6 added_mass = Mat6::Zero();    ///< constant, body axes, about the reference point
  Mat6 stiffness = Mat6::Zero();     ///< extra linear stiffness on the generalised coordinates
  std::vector<AppliedLoad> loads;
  std::optional<Turret> turret;
  core::SourceLocation where;
};

/// Constant added-mass coupling between two bodies (the off-diagonal 6x6 block A_ab;
/// A_ba is its transpose). A case-file extension: `added_mass_coupling`.
struct AddedMassCoupling {
  std::string body_a;
  std::string body_b;
  Mat6 matrix = Mat6::Zero();  ///< kg, kg m, kg m^2: force on a from the acceleration of b
  core::SourceLocation where;
};

// ---------------------------------------------------------------- lines
struct LineType {
  std::string name;
  double diameter_m = 0.0;
  double mass_per_length_kg_m = 0.0;
  std::optional<double> weight_in_water_n_m;
  double ea_n = 0.0;
  double ei_n_m2 = 0.0;
  double cd_normal = 0.0;
  double cd_tangential = 0.0;
  double ca_normal = 0.0;
  double ca_tangential = 0.0;
  std::optional<double> mbl_n;
  core::SourceLocation where;
};

enum class LineEndKind { anchor, body, prescribed };

struct LineEnd {
  LineEndKind kind = LineEndKind::anchor;
  core::Vec3 point_m = core::Vec3::Zero();  ///< anchor/prescribed: global; body: body axes
  std::string body;
  /// On the body's turntable: point_m (and direction) in turntable axes from the turret point.
  bool turret = false;
  // prescribed motion: harmonic (amplitude, period, phase) or a time series of offsets
  bool prescribed_harmonic = false;
  core::Vec3 amplitude_m = core::Vec3::Zero();
  double period_s = 0.0;
  double phase_rad = 0.0;
  std::vector<double> time_s;
  std::vector<core::Vec3> offsets_m;
  /// Rotational spring on the line's tangent at this end (risers with bending stiffness):
  /// energy k |tau - d|^2 / 2 with tau the unit tangent dr/ds (pointing from end a towards
  /// end b) and d `direction` (global; body axes for a body end, turning with the body);
  /// k ~ the moment per radian for small angles, N m/rad. 0: a pinned end.
  double rotational_stiffness_n_m_rad = 0.0;
  core::Vec3 direction = core::Vec3::Zero();  ///< unit
  core::SourceLocation rotational_where;
  core::SourceLocation where;
};

struct Segment {
  std::string type;
  double length_m = 0.0;
  int elements = 0;
  core::SourceLocation where;
  core::SourceLocation elements_where;  ///< the `elements` key
};

/// A point mass, clump weight or buoyancy module at a line node.
struct NodeAttachment {
  int node = 0;                  ///< node index, 0 = end a
  double mass_kg = 0.0;          ///< dry mass (inertia), kg, >= 0
  double weight_in_water_n = 0;  ///< N, down positive (negative: a buoyancy module)
  double added_mass_kg = 0.0;    ///< isotropic added mass, kg, >= 0
  double cd = 0.0;               ///< drag coefficient on `area_m2` (-), >= 0
  double area_m2 = 0.0;          ///< projected area for the drag, m^2, >= 0
  core::SourceLocation where;
};

struct Line {
  std::string name;
  LineEnd end_a;
  LineEnd end_b;
  std::vector<Segment> segments;
  // outputs beyond the end tensions (case-file extension)
  std::vector<int> output_nodes;  ///< node indices (0 = end a) whose tension is recorded
  bool output_shape = false;      ///< record every node's position at each output step
  std::vector<NodeAttachment> attachments;
  core::SourceLocation where;
  core::SourceLocation segments_where;  ///< the `segments` list
};

/// Strain a line type without an MBL may take between its ends (-): well past any working
/// strain of chain, wire or polyester (a few per cent), below rubber.
inline constexpr double kMaxStrainWithoutMbl = 0.10;

/// How far a line reaches without breaking (m): each segment stretched to MBL / EA, or to
/// kMaxStrainWithoutMbl where its type gives no MBL. `types` holds every segment's type.
inline double line_reach_m(const Line& line, const std::vector<LineType>& types,
                           bool* all_mbl = nullptr) {
  double reach_m = 0.0;
  bool every = true;
  for (const auto& seg : line.segments)
    for (const auto& type : types)
      if (type.name == seg.type) {
        every = every && type.mbl_n.has_value();
        reach_m +=
            seg.length_m * (1.0 + (type.mbl_n ? *type.mbl_n / type.ea_n : kMaxStrainWithoutMbl));
        break;
      }
  if (all_mbl) *all_mbl = every;
  return reach_m;
}

// ---------------------------------------------------------------- connections
struct ConnectionEnd {
  bool is_anchor = false;
  std::string body;                         ///< when !is_anchor
  core::Vec3 point_m = core::Vec3::Zero();  ///< body axes on a body, global for an anchor
};

/// A spring (optionally with a damper) along the line between two points.
struct Connection {
  std::string name;
  ConnectionEnd a;
  ConnectionEnd b;
  double stiffness_n_m = 0.0;
  double unstretched_length_m = 0.0;
  bool tension_only = true;
  double damping_n_s_m = 0.0;
  core::SourceLocation where;
};

// ---------------------------------------------------------------- analysis
/// statics: the equilibrium; decay, dynamic: time domain; offset: a static offset test (the
/// equilibrium at each of a list of offsets of one body).
enum class AnalysisType { statics, decay, dynamic, offset };
enum class Interaction { none, iteration, combined };
enum class WaveDrift { none, mean, newman, full_qtf };
/// Linear solver of the Newton iterations: the arrow Gauss elimination, or SuiteSparse's
/// general sparse LU (UMFPACK) as an independent check.
enum class NewtonSolver { arrow, sparse_lu, klu };

/// Default generalised-alpha spectral radius of a case with lines (1 without lines).
inline constexpr double kLineRhoInfinity = 0.8;
/// Default Newton tolerance (scaled residual) of a time-domain case with lines (1e-8
/// without lines). A line's force rows are measured by its reference tension T_ref, so 1e-6
/// leaves ~1 N unbalanced at a node of a line at 1 MN; a tighter tolerance only makes the
/// touchdown rows iterate (its effect on tensions: docs/validation.md, mooring lines).
inline constexpr double kLineNewtonTolerance = 1e-6;

struct Analysis {
  AnalysisType type = AnalysisType::dynamic;
  double duration_s = 0.0;
  double time_step_s = 0.0;
  double ramp_s = 0.0;
  double output_interval_s = 0.0;  ///< 0: every step (output_interval_s(Analysis))
  Interaction interaction = Interaction::combined;
  WaveDrift wave_drift = WaveDrift::none;
  // decay
  std::string decay_body;
  int decay_dof = 0;          ///< 0..5
  double decay_offset = 0.0;  ///< m, or rad for rotations
  // offset test: the body moved by each offset in one DOF, or horizontally in one direction
  std::string offset_body;
  int offset_dof = 0;                          ///< 0..5, when no direction
  std::optional<double> offset_direction_rad;  ///< horizontal direction from x, counter-clockwise
  std::vector<double> offsets;                 ///< m, or rad for a rotational DOF
  std::vector<int> offset_hold;  ///< the body's other DOFs held at their equilibrium (0..5)
  // integrator and Newton (case-file extensions, see docs/usage.md)
  double rho_infinity = 1.0;       ///< generalised-alpha spectral radius; 1 = trapezoidal
  double newton_tolerance = 1e-8;  ///< relative residual (kLineNewtonTolerance with lines)
  int newton_max_iterations = 25;
  bool newton_reuse_tangent = true;     ///< modified Newton (time/generalized_alpha.hpp)
  bool newton_refresh_per_line = true;  ///< refresh only the slow lines' tangents (ditto)
  NewtonSolver newton_solver = NewtonSolver::arrow;
  core::SourceLocation where;
  core::SourceLocation duration_where;  ///< the `duration` key (decay, dynamic)
};

/// Whether the analysis integrates in time (decay, dynamic) or is static (statics, offset).
inline bool has_time(const Analysis& a) {
  return a.type == AnalysisType::decay || a.type == AnalysisType::dynamic;
}

/// The interval between recorded samples (s): output_interval_s, or every step when it is 0
/// (the one place this default is written).
inline double output_interval_s(const Analysis& a) {
  return a.output_interval_s > 0.0 ? a.output_interval_s : a.time_step_s;
}

// ---------------------------------------------------------------- the case
struct Case {
  int format_version = 1;
  std::string name;
  std::string source_file;  ///< the case file as given
  std::string source_text;  ///< its text, stored with the results
  Environment environment;
  std::vector<HydroSet> hydro;
  std::vector<Body> bodies;
  std::vector<AddedMassCoupling> added_mass_coupling;
  std::vector<LineType> line_types;
  std::vector<Line> lines;
  std::vector<Connection> connections;
  Analysis analysis;
};

}  // namespace floatsweep::model
