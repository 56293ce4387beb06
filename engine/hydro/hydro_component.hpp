#pragma once
// The hydrodynamic loads of one WAMIT data set on the bodies that use it, as Cummins'
// equation has them (docs/theory.md section 9):
//   A_inf nudot + int_0^t K(t - tau) nu(tau) d tau = F1(t) + F2(t)
// in body axes (nu = J qdot, rigid_body.hpp), mapped to generalised forces by J^T. Which blocks
// of the 6N x 6N matrices act is the case's `interaction`: `combined` keeps them all (the
// hydrodynamic interaction between bodies); `none` keeps each body's own 6 x 6 blocks.
// In statics only the mean drift acts (the hydrostatics are the bodies' own restoring).

#include <Eigen/Dense>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "engine/hydro/hydro_database.hpp"
#include "engine/hydro/radiation_memory.hpp"
#include "engine/hydro/wave_loads.hpp"
#include "engine/model/model.hpp"
#include "engine/system/component.hpp"

namespace floatsweep::engine::hydro {

/// A body of the case that uses the data set.
struct HydroLink {
  int set_body = 0;  ///< 0-based body index within the data set
  int offset = 0;    ///< first system coordinate of the body
  std::string name;
  /// Where the wave phase is taken for this body (m): its WAMIT origin in the case's frame.
  Eigen::Vector2d phase_origin_m = Eigen::Vector2d::Zero();
  double initial_yaw_rad = 0.0;  ///< the case's initial yaw: the first relative wave heading
};

struct HydroSetOptions {
  model::Interaction interaction = model::Interaction::combined;
  model::WaveDrift drift = model::WaveDrift::none;
  double memory_s = 60.0;    ///< radiation memory length
  double time_step_s = 0.0;  ///< the run's step (K is sampled on it); 0: statics only
  bool waves = false;        ///< whether the environment has waves
};

class HydroSetComponent : public system::Component {
 public:
  HydroSetComponent(std::string name, std::shared_ptr<const HydroDatabase> db,
                    std::vector<HydroLink> links, const model::Environment& env,
                    HydroSetOptions options, const core::SourceLocation& where);

  const std::string& name() const override { return name_; }
  void assemble(const system::State& s, system::Assembly& out) const override;
  void start(const system::StepContext& at, const core::VecX& q, const core::VecX& v) override;
  /// Throws std::logic_error for a step other than the one the memory's kernel is sampled at.
  void begin_step(const system::StepContext& step) override;
  void end_step(double t_s, const core::VecX& q, const core::VecX& v) override;

  /// The infinite-frequency added mass in use (kg ...), with the interaction mask applied.
  const Eigen::MatrixXd& added_mass_infinity() const { return a_inf_; }
  /// The retardation functions in use (masked), if the run has memory.
  const RetardationFunctions* retardation() const { return k_ ? &*k_ : nullptr; }
  const WaveLoads* wave_loads() const { return waves_ ? &*waves_ : nullptr; }

 private:
  Eigen::VectorXd body_velocities(const core::VecX& q, const core::VecX& v) const;
  void refresh_headings(const core::VecX& q);

  std::string name_;
  std::shared_ptr<const HydroDatabase> db_;
  std::vector<HydroLink> links_;
  HydroSetOptions options_;
  Eigen::MatrixXd a_inf_;
  std::optional<RetardationFunctions> k_;
  std::optional<RadiationMemory> memory_;
  std::optional<WaveLoads> waves_;
  // The wave loads at the last time asked for: Newton evaluates one instant many times.
  mutable double cached_t_ = -1.0;
  mutable Eigen::VectorXd cached_first_, cached_second_;
  /// assemble()'s body-axes wave, added-inertia and memory forces (scratch kept between
  /// evaluations, so that a Newton iteration does not allocate them)
  mutable Eigen::VectorXd f_wave_, f_inertia_, f_memory_;
};

/// The 6n x 6n block of a 6N x 6N matrix for the linked bodies, with the off-diagonal body
/// blocks zeroed unless the interaction is `combined`.
Eigen::MatrixXd select_blocks(const Eigen::MatrixXd& full, const std::vector<HydroLink>& links,
                              model::Interaction interaction);

/// A_inf from the data set's PER = 0 row, else from Ogilvie's relation averaged over the upper
/// third of the frequencies.
Eigen::MatrixXd infinite_frequency_added_mass(const HydroDatabase& db);

}  // namespace floatsweep::engine::hydro
