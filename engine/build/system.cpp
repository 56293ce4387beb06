#include "engine/build/system.hpp"

namespace floatsweep::engine::build {

void System::assemble(const system::State& s, system::Assembly& out) const {
  for (const auto& c : components_) c->assemble(s, out);
}

void System::start(const system::StepContext& at, const core::VecX& q, const core::VecX& v) {
  for (auto& c : components_) c->start(at, q, v);
}

void System::begin_step(const system::StepContext& step) {
  for (auto& c : components_) c->begin_step(step);
}

void System::predict(const system::StepContext& step, const core::VecX& q_n, core::VecX& q) {
  for (auto& c : components_) c->predict(step, q_n, q);
}

void System::end_step(double t_s, const core::VecX& q, const core::VecX& v) {
  for (auto& c : components_) c->end_step(t_s, q, v);
}

std::vector<solve::ArrowBlockShape> System::block_shapes() const {
  std::vector<solve::ArrowBlockShape> out;
  for (const auto* l : lines_) {
    out.push_back({l->unknowns(), lines::kLineHalfBandwidth, lines::kLineHalfBandwidth});
  }
  return out;
}

void System::add_unknown(std::string name, double q0, bool fixed) {
  dof_names_.push_back(std::move(name));
  fixed_.push_back(fixed);
  q0_.conservativeResize(q0_.size() + 1);
  q0_(q0_.size() - 1) = q0;
}

void System::add(std::unique_ptr<system::Component> c) {
  components_.push_back(std::move(c));
}

void System::add(std::unique_ptr<bodies::BodyComponent> c) {
  bodies_.push_back(c.get());
  components_.push_back(std::move(c));
}

void System::add(std::unique_ptr<connections::Spring> c) {
  springs_.push_back(c.get());
  components_.push_back(std::move(c));
}

void System::add(std::unique_ptr<lines::LineComponent> c) {
  lines_.push_back(c.get());
  components_.push_back(std::move(c));
}

void System::add(std::unique_ptr<bodies::TurretComponent> c) {
  turrets_.push_back(c.get());
  components_.push_back(std::move(c));
}

void System::finish() {
  magnitude_ = q0_.cwiseAbs().cwiseMax(1.0);
  for (const auto* l : lines_) {
    for (int k = 0; k < l->unknowns(); ++k) magnitude_(l->offset() + k) = l->magnitude(k);
  }
}

}  // namespace floatsweep::engine::build
