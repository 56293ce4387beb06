#include "engine/hydro/hydro_component.hpp"

#include <cmath>

#include "engine/bodies/rigid_body.hpp"
#include "engine/environment/wave_components.hpp"

namespace floatsweep::engine::hydro {

Eigen::MatrixXd select_blocks(const Eigen::MatrixXd& full, const std::vector<HydroLink>& links,
                              model::Interaction interaction) {
  const Eigen::Index n = static_cast<Eigen::Index>(6 * links.size());
  Eigen::MatrixXd out = Eigen::MatrixXd::Zero(n, n);
  for (std::size_t a = 0; a < links.size(); ++a) {
    for (std::size_t b = 0; b < links.size(); ++b) {
      if (a != b && interaction != model::Interaction::combined) continue;
      out.block<6, 6>(static_cast<Eigen::Index>(6 * a), static_cast<Eigen::Index>(6 * b)) =
          full.block<6, 6>(6 * links[a].set_body, 6 * links[b].set_body);
    }
  }
  return out;
}

Eigen::MatrixXd infinite_frequency_added_mass(const HydroDatabase& db) {
  if (db.added_mass_inf_freq) return *db.added_mass_inf_freq;
  // Ogilvie (1964): A_inf = A(w) + (1/w) int_0^inf K(t) sin(w t) dt at any w; average the
  // estimates of the upper third of the frequencies, where the memory integral is smallest.
  const double w_max = db.omega_rad_s.back();
  const double dt = std::min(0.05, 0.2 / w_max);
  const auto k = retardation_functions(db.omega_rad_s, db.damping, dt, 200.0);
  Eigen::MatrixXd sum = Eigen::MatrixXd::Zero(db.dof_count(), db.dof_count());
  int count = 0;
  for (std::size_t f = 2 * db.omega_rad_s.size() / 3; f < db.omega_rad_s.size(); ++f) {
    sum += ogilvie_infinite_added_mass(k, db.added_mass[f], db.omega_rad_s[f]);
    ++count;
  }
  return sum / count;
}

HydroSetComponent::HydroSetComponent(std::string name, std::shared_ptr<const HydroDatabase> db,
                                     std::vector<HydroLink> links, const model::Environment& env,
                                     HydroSetOptions options, const core::SourceLocation& where)
    : name_(std::move(name)), db_(std::move(db)), links_(std::move(links)), options_(options) {
  a_inf_ = select_blocks(infinite_frequency_added_mass(*db_), links_, options_.interaction);
  if (options_.time_step_s > 0.0) {
    std::vector<Eigen::MatrixXd> b;
    for (const auto& full : db_->damping)
      b.push_back(select_blocks(full, links_, options_.interaction));
    k_ = retardation_functions(db_->omega_rad_s, b, options_.time_step_s,
                               std::max(options_.memory_s, 2.0 * options_.time_step_s));
    memory_.emplace(*k_);
  }
  if (options_.waves) {
    std::vector<int> set_bodies;
    std::vector<Eigen::Vector2d> origins;
    std::vector<double> yaws;
    for (const auto& l : links_) {
      set_bodies.push_back(l.set_body);
      origins.push_back(l.phase_origin_m);
      yaws.push_back(l.initial_yaw_rad);
    }
    waves_.emplace(*db_, set_bodies, origins,
                   environment::discretise(env.waves, env.water_depth_m, env.gravity_m_s2),
                   env.waves.heading_deg, options_.drift, where, yaws);
  }
}

Eigen::VectorXd HydroSetComponent::body_velocities(const core::VecX& q, const core::VecX& v) const {
  Eigen::VectorXd nu(static_cast<Eigen::Index>(6 * links_.size()));
  for (std::size_t i = 0; i < links_.size(); ++i) {
    const int o = links_[i].offset;
    const core::Mat6 j = bodies::body_velocity_map(q.segment<6>(o), v.segment<6>(o)).J;
    nu.segment<6>(static_cast<Eigen::Index>(6 * i)) = j * v.segment<6>(o);
  }
  return nu;
}

void HydroSetComponent::refresh_headings(const core::VecX& q) {
  if (!waves_) return;
  for (std::size_t i = 0; i < links_.size(); ++i) {
    waves_->update_heading(static_cast<int>(i), q(links_[i].offset + 5));
  }
  cached_t_ = -1.0;
}

void HydroSetComponent::start(const system::StepContext&, const core::VecX& q,
                              const core::VecX& v) {
  refresh_headings(q);
  if (memory_) memory_->start(body_velocities(q, v));
}

void HydroSetComponent::begin_step(const system::StepContext& step) {
  if (memory_) memory_->begin_step(step.h_s, step.alpha_f);
}

void HydroSetComponent::end_step(double, const core::VecX& q, const core::VecX& v) {
  if (memory_) memory_->end_step(body_velocities(q, v));
  refresh_headings(q);
}

void HydroSetComponent::assemble(const system::State& s, system::Assembly& out) const {
  const std::size_t nb = links_.size();
  std::vector<core::Mat6> j(nb);
  Eigen::VectorXd nu(static_cast<Eigen::Index>(6 * nb)), nudot(static_cast<Eigen::Index>(6 * nb));
  for (std::size_t i = 0; i < nb; ++i) {
    const int o = links_[i].offset;
    const auto map = bodies::body_velocity_map(s.q.segment<6>(o), s.v.segment<6>(o));
    j[i] = map.J;
    nu.segment<6>(static_cast<Eigen::Index>(6 * i)) = map.J * s.v.segment<6>(o);
    nudot.segment<6>(static_cast<Eigen::Index>(6 * i)) = map.J * s.a.segment<6>(o) + map.jdot_qdot;
  }
  // Body-axes forces that the residual carries: inertia and memory minus the wave loads,
  // each its own term of the convergence yardstick (Assembly::scale sums |each force|: the
  // added inertia and the wave force nearly cancel in a body that follows the waves)
  const auto size = static_cast<Eigen::Index>(6 * nb);
  Eigen::VectorXd &f_wave = f_wave_, &f_inertia = f_inertia_, &f_memory = f_memory_;
  for (Eigen::VectorXd* f : {&f_wave, &f_inertia, &f_memory}) f->setZero(size);
  if (waves_) {
    if (s.statics) {
      f_wave = -waves_->mean();
    } else {
      if (s.t_s != cached_t_) {
        waves_->evaluate(s.t_s, cached_first_, cached_second_);
        cached_t_ = s.t_s;
      }
      f_wave =
          -(s.ramp * cached_first_ + waves_->mean() + s.ramp * (cached_second_ - waves_->mean()));
    }
  }
  if (!s.statics) {
    f_inertia.noalias() = a_inf_ * nudot;
    if (memory_) memory_->force(nu, f_memory);
  }
  for (std::size_t i = 0; i < nb; ++i) {
    const auto k = static_cast<Eigen::Index>(6 * i);
    const core::Vec6 rw = j[i].transpose() * f_wave.segment<6>(k);
    const core::Vec6 ri = j[i].transpose() * f_inertia.segment<6>(k);
    const core::Vec6 rm = j[i].transpose() * f_memory.segment<6>(k);
    const int o = links_[i].offset;
    out.residual.segment<6>(o) += rw + ri + rm;
    out.scale.segment<6>(o) += rw.cwiseAbs() + ri.cwiseAbs() + rm.cwiseAbs();
  }
  if (!out.body_tangent() || s.statics) return;
  for (std::size_t a = 0; a < nb; ++a) {
    for (std::size_t b = 0; b < nb; ++b) {
      const Eigen::Index ra = static_cast<Eigen::Index>(6 * a),
                         rb = static_cast<Eigen::Index>(6 * b);
      out.M.body.block<6, 6>(links_[a].offset, links_[b].offset) +=
          j[a].transpose() * a_inf_.block<6, 6>(ra, rb) * j[b];
      if (memory_) {
        out.C.body.block<6, 6>(links_[a].offset, links_[b].offset) +=
            j[a].transpose() * memory_->tangent().block<6, 6>(ra, rb) * j[b];
      }
    }
  }
}

}  // namespace floatsweep::engine::hydro
