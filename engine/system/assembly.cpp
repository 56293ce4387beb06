#include "engine/system/assembly.hpp"

namespace floatsweep::engine::system {

Assembly::Assembly(int n)
    : residual(core::VecX::Zero(n)),
      scale(core::VecX::Zero(n)),
      K(core::MatX::Zero(n, n)),
      C(core::MatX::Zero(n, n)),
      M(core::MatX::Zero(n, n)) {}

void Assembly::reset(bool with_tangent) {
  with_tangent_ = with_tangent;
  residual.setZero();
  scale.setZero();
  if (with_tangent) {
    K.setZero();
    C.setZero();
    M.setZero();
  }
}

}  // namespace floatsweep::engine::system
