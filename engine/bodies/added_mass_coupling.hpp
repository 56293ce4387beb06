#pragma once
// Constant hydrodynamic added-mass coupling between two bodies (the off-diagonal blocks of a
// 6N x 6N added-mass matrix): the force on body a is A_ab nudot_b and on body b A_ab^T nudot_a,
// both in body axes and mapped to generalised forces with each body's J (rigid_body.hpp).
// Velocity-dependent (Munk-type) coupling terms are neglected: they are second order in the
// motions and the coefficients hold for the mean configuration only.

#include <string>

#include "engine/model/model.hpp"
#include "engine/system/component.hpp"

namespace floatsweep::engine::bodies {

class AddedMassCoupling : public system::Component {
 public:
  AddedMassCoupling(std::string name, int offset_a, int offset_b, const core::Mat6& a_ab);
  const std::string& name() const override { return name_; }
  void assemble(const system::State& s, system::Assembly& out) const override;

 private:
  /// Generalised forces on (a, b) from the stacked coordinates of both bodies.
  Eigen::Matrix<double, 12, 1> forces(const Eigen::Matrix<double, 12, 1>& q,
                                      const Eigen::Matrix<double, 12, 1>& v,
                                      const Eigen::Matrix<double, 12, 1>& a) const;

  std::string name_;
  int offset_a_, offset_b_;
  core::Mat6 a_ab_;  ///< kg, kg m, kg m^2
};

}  // namespace floatsweep::engine::bodies
