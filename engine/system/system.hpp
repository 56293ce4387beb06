#pragma once
// The assembled model: its unknowns, which are fixed, and the components that add forces to
// them. Built once from the Model by build_system(). Unknowns: 6 per body (bodies in case
// order), then each line's 8 (N_E + 1) - 1 element unknowns (lines in case order, see
// lines/line_component.hpp for their ordering and the scaling of the lambda unknowns).

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "engine/bodies/body_component.hpp"
#include "engine/connections/spring.hpp"
#include "engine/hydro/hydro_database.hpp"
#include "engine/lines/line_component.hpp"
#include "engine/model/model.hpp"
#include "engine/system/assembly.hpp"

namespace floatsweep::engine::system {

/// The WAMIT data sets of a case, by their name in the case's `hydro` list; io reads them
/// (scheduler/load_hydro.hpp) so that the engine itself never touches a file.
using HydroLibrary = std::map<std::string, std::shared_ptr<const hydro::HydroDatabase>>;

class System {
 public:
  int size() const { return static_cast<int>(dof_names_.size()); }
  /// "body fpso surge": what a message calls coordinate i.
  const std::string& dof_name(int i) const { return dof_names_[static_cast<std::size_t>(i)]; }
  /// true where the coordinate is held at its initial value.
  const std::vector<bool>& fixed() const { return fixed_; }
  /// Initial coordinates: the bodies' positions as given in the case (m, rad), then every
  /// line's catenary start between its end points at those positions.
  const core::VecX& initial_q() const { return q0_; }
  /// Absolute size of each coordinate (1 m or 1 rad at least): what a Newton increment is
  /// compared with to call it round-off (a line end's small offset carries the round-off of
  /// its whole position).
  const core::VecX& magnitudes() const { return magnitude_; }
  /// The arrow layout of the Newton matrix: body coordinates, then one band per line.
  int body_size() const { return 6 * static_cast<int>(bodies_.size()); }
  std::vector<solve::ArrowBlockShape> block_shapes() const;
  /// An empty assembly of this system's shape.
  Assembly make_assembly() const { return Assembly(body_size(), block_shapes()); }

  void assemble(const State& s, Assembly& out) const;
  /// Forward the time integrator's calls to every component (see Component).
  void start(double t_s, const core::VecX& q, const core::VecX& v);
  void begin_step(double t_n_s, double h_s, double alpha_f);
  void predict(double t_n_s, double h_s, double alpha_f, double ramp, const core::VecX& q_n,
               core::VecX& q);
  void end_step(double t_s, const core::VecX& q, const core::VecX& v);

  const std::vector<const bodies::BodyComponent*>& bodies() const { return bodies_; }
  const std::vector<const connections::Spring*>& springs() const { return springs_; }
  const std::vector<const lines::LineComponent*>& lines() const { return lines_; }

  /// Builds the system of a case; throws core::InputError for what the Model allows but the
  /// engine cannot run yet (wind, current ...), located at the key.
  friend System build_system(const model::Case& c, const HydroLibrary& hydro);

 private:
  std::vector<std::string> dof_names_;
  std::vector<bool> fixed_;
  core::VecX q0_;
  core::VecX magnitude_;
  std::vector<std::unique_ptr<Component>> components_;
  std::vector<const bodies::BodyComponent*> bodies_;
  std::vector<const connections::Spring*> springs_;
  std::vector<const lines::LineComponent*> lines_;
};

/// `hydro` must hold every data set the case's bodies use (std::invalid_argument otherwise).
System build_system(const model::Case& c, const HydroLibrary& hydro = {});

}  // namespace floatsweep::engine::system
