#pragma once
// First- and second-order wave loads on the bodies of one WAMIT data set, in each body's own
// axes (WAMIT modes), per unit of the wave record's complex amplitudes
//   A_j = a_j exp(i (eps_j - k_j (x0 cos beta + y0 sin beta))),  z_j(t) = A_j exp(i w_j t),
// where (x0, y0) is the body's phase reference (its initial position for a single-body data
// set, whose WAMIT origin is the body's own; the global origin for a multi-body set, whose
// bodies WAMIT placed itself):
//   first order   F1(t) = Re sum_j X_j(beta_rel) z_j(t)                     (WAMIT Re{X e^{iwt}})
//   mean drift    Fm    = sum_j |A_j|^2 D(w_j, beta_rel)  (with the full QTF: its own diagonal,
//                 D(w_j, beta_rel) = Re Q(w_j, w_j, beta_rel))
//   Newman        F2(t) = Re[ P conj(Pt) ],  P = sum_j sgn(D_j) sqrt|D_j| z_j,
//                 Pt = sum_j sqrt|D_j| z_j
//                 (Q_jk ~ sgn(D_j) sqrt|D_j D_k|; exactly |P|^2 when all D_j share a sign)
//   full QTF      F2(t) = Re sum_j sum_k z_j conj(z_k) Q(w_j, w_k, beta_rel)  (WAMIT .12d, whole
//                 square, BETA1 = BETA2). Q is bilinear between the QTF's own frequencies w_a:
//                 Q(w_j, w_k) = sum_ab W_ja W_kb Q_ab, so F2 = Re y^T Q_g conj(y) with
//                 y_a = sum_j W_ja z_j: an exact rewriting that costs one G x G product per mode
//                 and step (G: the QTF frequencies the record touches), instead of the n x n
//                 double sum. In heading Q is linear between the two tabulated headings that
//                 bracket beta_rel (wrapping at +-180 deg for a table round the circle): Q_g is
//                 gathered once per tabulated heading (on first use) and a heading refresh
//                 blends two of those blocks, a few G x G additions per mode.
// The time average of F2 is Fm in every model (with the full QTF, Fm is the diagonal of the
// blocks in use, so it follows the heading with them). beta_rel = beta - yaw; the first-order
// transfer functions, the mean drift and the full QTF are re-interpolated when the yaw has
// moved more than kHeadingRefreshDeg since they were last taken. A beta_rel outside the
// tabulated headings is an InputError naming the WAMIT file; a QTF of one heading stands for
// beta_rel within kQtfLoneHeadingTolDeg of it (hydro_interpolation.hpp), and is refused beyond.

#include <Eigen/Dense>
#include <complex>
#include <string>
#include <vector>

#include "engine/environment/wave_components.hpp"
#include "engine/hydro/hydro_database.hpp"
#include "engine/model/model.hpp"

namespace floatsweep::engine::hydro {

/// Yaw change (deg) after which the heading-dependent data are interpolated again.
inline constexpr double kHeadingRefreshDeg = 0.5;

class WaveLoads {
 public:
  /// set_bodies: 0-based body indices in the data set; phase_origin_m: (x0, y0) per body;
  /// initial_yaw_rad: each body's yaw at the start (empty: all zero), for the relative heading.
  /// Throws core::InputError (at `where`) when the record's frequencies or heading are not
  /// covered by the data, or when the drift model needs data the set does not have.
  WaveLoads(const HydroDatabase& db, std::vector<int> set_bodies,
            std::vector<Eigen::Vector2d> phase_origin_m,
            std::vector<environment::WaveComponent> components, double heading_deg,
            model::WaveDrift drift, const core::SourceLocation& where,
            std::vector<double> initial_yaw_rad = {});

  int bodies() const { return static_cast<int>(set_bodies_.size()); }
  /// Re-interpolates body i's heading-dependent data if its yaw (rad) has moved enough.
  /// Throws core::InputError if the relative heading leaves the data's range.
  void update_heading(int i, double yaw_rad);

  /// Loads at time t (s), stacked 6 per body, body axes (N, N m): first order, and second
  /// order (mean drift included) for the case's drift model.
  void evaluate(double t_s, Eigen::VectorXd& first, Eigen::VectorXd& second) const;
  /// The time-averaged load (mean drift), stacked 6 per body: what the statics sees.
  const Eigen::VectorXd& mean() const { return mean_; }
  /// QTF frequencies the record touches, G (0 when the full QTF is not used): for the benchmark.
  int qtf_grid_size() const { return qtf_grid_; }

 private:
  void interpolate_body(int i, double beta_rel_deg);
  void build_qtf(int i, double beta_rel_deg);
  /// The compacted G x G blocks per mode of set body `set_body` at tabulated QTF heading h,
  /// gathered on first use (an empty matrix: a mode that is zero there).
  const std::vector<Eigen::MatrixXcd>& tabulated_qtf(std::size_t set_body, std::size_t h);

  const HydroDatabase& db_;
  std::vector<int> set_bodies_;
  std::vector<environment::WaveComponent> comp_;
  double heading_deg_;
  model::WaveDrift drift_;
  core::SourceLocation where_;
  std::vector<double> yaw_cached_deg_;
  // Per body i, as matrices over the components j so that each load is one matrix-vector
  // product per step.
  std::vector<Eigen::VectorXcd> amp_;                    ///< A_ij (n)
  std::vector<Eigen::MatrixXcd> x_;                      ///< X_ij (n x 6)
  std::vector<Eigen::MatrixXd> d_;                       ///< D_ij mean drift (n x 6)
  std::vector<Eigen::MatrixXd> sqrt_d_, signed_sqrt_d_;  ///< sqrt|D_ij|, sgn(D_ij) sqrt|D_ij|
  // Full QTF: each component's two interpolation weights on the compacted QTF grid, and per
  // body and mode the G x G block of the QTF there at the body's relative heading (empty for
  // a mode that is zero), blended from the blocks of the two tabulated headings around it.
  struct GridWeight {
    int lo = 0, hi = 0;
    double w_lo = 0.0, w_hi = 0.0;
  };
  std::vector<GridWeight> qtf_weights_;
  std::vector<std::size_t> qtf_used_;  ///< compact grid index -> QTF frequency index
  int qtf_grid_ = 0;
  std::vector<std::vector<Eigen::MatrixXcd>> qtf_block_;
  /// [set body][tabulated heading][mode]: the compacted blocks (no modes: not gathered yet).
  std::vector<std::vector<std::vector<Eigen::MatrixXcd>>> qtf_tabulated_;
  Eigen::VectorXd mean_;
};

}  // namespace floatsweep::engine::hydro
