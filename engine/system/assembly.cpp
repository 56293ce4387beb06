#include "engine/system/assembly.hpp"

#include <algorithm>
#include <cassert>

namespace floatsweep::engine::system {

Assembly::Assembly(int n) : Assembly(n, {}) {}

Assembly::Assembly(int nb, const std::vector<solve::ArrowBlockShape>& blocks)
    : K(nb, blocks), C(nb, blocks), M(nb, blocks) {
  residual = core::VecX::Zero(K.size());
  scale = core::VecX::Zero(K.size());
  block_tangent_.assign(blocks.size(), 1);
}

void Assembly::reset(bool with_tangent) {
  body_tangent_ = with_tangent;
  std::fill(block_tangent_.begin(), block_tangent_.end(), with_tangent ? 1 : 0);
  residual.setZero();
  scale.setZero();
  if (with_tangent) {
    K.set_zero();
    C.set_zero();
    M.set_zero();
  }
}

void Assembly::reset_blocks(const std::vector<char>& blocks) {
  assert(blocks.size() == block_tangent_.size());
  body_tangent_ = false;
  block_tangent_ = blocks;
  residual.setZero();
  scale.setZero();
  for (std::size_t k = 0; k < blocks.size(); ++k) {
    if (!blocks[k]) continue;
    for (solve::ArrowMatrix* m : {&K, &C, &M}) m->set_zero_block(k);
  }
}

}  // namespace floatsweep::engine::system
