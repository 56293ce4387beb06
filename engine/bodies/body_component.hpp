#pragma once
// A rigid body's own contributions to the Newton system, at its 6 coordinates
// (x, y, z, roll, pitch, yaw of the reference point; see kinematics.hpp):
// - inertia of the rigid body plus its constant added mass (Kirchhoff, rigid_body.hpp);
// - linear and quadratic damping in body axes;
// - hydrostatic restoring C and extra stiffness K on q - q0 (q0: the initial position), with
//   buoyancy rho g V (or m g) as a constant upward force at the reference point;
// - the weight m g at the cog, as a point load, so that its restoring -m g z_G in roll and
//   pitch and its behaviour at large angles come out of the kinematics;
// - the applied loads of the case (global axes, at the reference point).

#include <array>
#include <string>
#include <vector>

#include "engine/loads/applied_load.hpp"
#include "engine/model/model.hpp"
#include "engine/system/component.hpp"

namespace floatsweep::engine::bodies {

class BodyComponent : public system::Component {
 public:
  /// offset: index of the body's first coordinate in the system.
  BodyComponent(const model::Body& body, const model::Environment& env, int offset,
                double duration_s);

  const std::string& name() const override { return name_; }
  void assemble(const system::State& s, system::Assembly& out) const override;

  int offset() const { return offset_; }
  const core::Vec6& initial_position() const { return q0_; }
  /// Body-axes mass matrix about the reference point (rigid + added), kg, kg m, kg m^2.
  const core::Mat6& mass_matrix() const { return mass_body_; }
  /// Adds a restoring matrix (N/m, N, N m/rad) on q - q0: the WAMIT hydrostatics, when the
  /// case asks for them, are added this way by build_system.
  void add_restoring(const core::Mat6& c) { restoring_ += c; }
  const core::Mat6& restoring() const { return restoring_; }
  double weight_n() const { return weight_n_; }
  const core::Vec3& cog_m() const { return cog_m_; }

 private:
  void add_inertia(const system::State& s, system::Assembly& out) const;
  void add_damping(const system::State& s, system::Assembly& out) const;
  void add_restoring(const system::State& s, system::Assembly& out) const;
  void add_loads(const system::State& s, system::Assembly& out) const;

  std::string name_;
  int offset_;
  core::Vec6 q0_;
  core::Mat6 mass_body_;
  core::Vec3 cog_m_;
  double weight_n_;
  double buoyancy_n_;
  core::Mat6 restoring_;  ///< hydrostatic matrix + extra stiffness (N/m, N, N m/rad)
  core::Mat6 linear_damping_;
  core::Mat6 quadratic_damping_;
  bool has_quadratic_damping_;
  std::array<bool, 6> fixed_;  ///< the body's fixed DOFs: no tangent columns needed
  std::vector<loads::AppliedLoad> loads_;
};

}  // namespace floatsweep::engine::bodies
