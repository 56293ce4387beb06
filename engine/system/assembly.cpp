#include "engine/system/assembly.hpp"

namespace floatsweep::engine::system {

Assembly::Assembly(int n) : Assembly(n, {}) {}

Assembly::Assembly(int nb, const std::vector<solve::ArrowBlockShape>& blocks)
    : K(nb, blocks), C(nb, blocks), M(nb, blocks) {
  residual = core::VecX::Zero(K.size());
  scale = core::VecX::Zero(K.size());
}

void Assembly::reset(bool with_tangent) {
  with_tangent_ = with_tangent;
  residual.setZero();
  scale.setZero();
  if (with_tangent) {
    K.set_zero();
    C.set_zero();
    M.set_zero();
  }
}

}  // namespace floatsweep::engine::system
