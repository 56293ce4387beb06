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
  shares_.resize(blocks.size());
}

BodyShare::Part& BodyShare::at(int body_offset, int extra) {
  for (Part& p : parts)
    if (p.offset == body_offset && p.extra == extra) return p;
  Part& p = parts.emplace_back();
  p.offset = body_offset;
  p.extra = extra;
  return p;
}

void Assembly::clear_shares() {
  // clear() keeps the capacity: no allocation once every line has met its bodies
  for (BodyShare& s : shares_) s.parts.clear();
}

void Assembly::reset_bodies() {
  body_tangent_ = true;
  couplings_ = true;
  std::fill(block_tangent_.begin(), block_tangent_.end(), 0);
  residual.setZero();
  scale.setZero();
  clear_shares();
  for (solve::ArrowMatrix* m : {&K, &C, &M}) m->set_zero_bodies();
}

void Assembly::add_body_shares(std::size_t first, std::size_t last) {
  assert(last <= shares_.size());
  for (std::size_t k = first; k < last; ++k) {
    for (const BodyShare::Part& p : shares_[k].parts) {
      if (p.extra < 0) {
        residual.segment<6>(p.offset) += p.residual.head<6>();
        scale.segment<6>(p.offset) += p.scale.head<6>();
        if (body_tangent_)
          K.body.block<6, 6>(p.offset, p.offset) += p.stiffness.topLeftCorner<6, 6>();
        continue;
      }
      for (int i = 0; i < 7; ++i) {
        residual(p.column(i)) += p.residual(i);
        scale(p.column(i)) += p.scale(i);
        if (body_tangent_)
          for (int j = 0; j < 7; ++j) K.body(p.column(i), p.column(j)) += p.stiffness(i, j);
      }
    }
    shares_[k].parts.clear();
  }
}

void Assembly::reset(bool with_tangent) {
  body_tangent_ = with_tangent;
  couplings_ = false;
  std::fill(block_tangent_.begin(), block_tangent_.end(), with_tangent ? 1 : 0);
  residual.setZero();
  scale.setZero();
  clear_shares();
  if (with_tangent) {
    K.set_zero();
    C.set_zero();
    M.set_zero();
  }
}

void Assembly::reset_blocks(const std::vector<char>& blocks) {
  assert(blocks.size() == block_tangent_.size());
  body_tangent_ = false;
  couplings_ = false;
  block_tangent_ = blocks;
  residual.setZero();
  scale.setZero();
  clear_shares();
  for (std::size_t k = 0; k < blocks.size(); ++k) {
    if (!blocks[k]) continue;
    for (solve::ArrowMatrix* m : {&K, &C, &M}) m->set_zero_block(k);
  }
}

}  // namespace floatsweep::engine::system
