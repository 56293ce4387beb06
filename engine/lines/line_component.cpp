#include "engine/lines/line_component.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <tuple>

#include "engine/bodies/kinematics.hpp"
#include "engine/lines/rod_residual.hpp"
#include "engine/loads/applied_load.hpp"

namespace floatsweep::engine::lines {
namespace {

bool is_lambda(int k) {
  return k % 8 == 6 || k % 8 == 7;
}

// Offset (m) of a prescribed end from its rest point at t, before ramping: harmonic
// a cos(2 pi t / T + phase), or the time series interpolated linearly (held at its ends).
core::Vec3 prescribed_offset(const model::LineEnd& m, double t_s) {
  if (m.prescribed_harmonic) {
    if (!(m.period_s > 0)) return core::Vec3::Zero();
    return m.amplitude_m * std::cos(2 * std::numbers::pi * t_s / m.period_s + m.phase_rad);
  }
  if (m.time_s.empty()) return core::Vec3::Zero();
  if (t_s <= m.time_s.front()) return m.offsets_m.front();
  if (t_s >= m.time_s.back()) return m.offsets_m.back();
  const auto hi = std::upper_bound(m.time_s.begin(), m.time_s.end(), t_s);
  const auto i = static_cast<std::size_t>(hi - m.time_s.begin());
  const double w = (t_s - m.time_s[i - 1]) / (m.time_s[i] - m.time_s[i - 1]);
  return (1 - w) * m.offsets_m[i - 1] + w * m.offsets_m[i];
}

}  // namespace

LineComponent::LineComponent(std::string name, std::vector<LineSegmentSpec> segments,
                             SeabedContact seabed, LineEndTarget end_a, LineEndTarget end_b,
                             int offset, const core::Vec3& start_a_m, const core::Vec3& start_b_m)
    : name_(std::move(name)),
      segments_(std::move(segments)),
      seabed_(seabed),
      end_a_(std::move(end_a)),
      end_b_(std::move(end_b)),
      offset_(offset) {
  for (std::size_t k = 0; k < segments_.size(); ++k) {
    const auto& seg = segments_[k];
    for (int e = 0; e < seg.elements; ++e) {
      length_.push_back(seg.length_m / seg.elements);
      segment_.push_back(static_cast<int>(k));
    }
    total_length_ += seg.length_m;
    shapes_.emplace_back(seg.length_m / seg.elements);
  }
  LineStaticsProblem p;
  p.name = name_;
  p.segments = segments_;
  p.end_a_m = start_a_m;
  p.end_b_m = start_b_m;
  p.seabed = seabed_;
  // catenary_start validates the segments (throws for an empty line)
  const core::VecX u0 = catenary_start(p, 1.0, &t_ref_);
  n_ = static_cast<int>(u0.size());
  mean_element_ = total_length_ / elements();
  double weight = 0;
  for (const auto& s : segments_) weight += std::abs(s.rod.wet_weight_n_m) * s.length_m;
  t_ref_ = std::max({t_ref_, 0.1 * weight, 1.0});  // as line_statics: a slack line still scales
  k_a_ = kEndStiffnessFactor * segments_.front().rod.ea_n / length_.front();
  k_b_ = kEndStiffnessFactor * segments_.back().rod.ea_n / length_.back();
  ref_a_ = start_a_m;
  ref_b_ = start_b_m;
  for (int k = 0; k < kElementDofs; ++k) element_factor_(k) = is_lambda(k) ? t_ref_ : 1.0;
  yardstick_.resize(n_);
  for (int k = 0; k < n_; ++k) {
    const bool position = !is_lambda(k) && k % 2 == 0;
    yardstick_(k) = position ? t_ref_ : t_ref_ * mean_element_;
  }
  x0_ = u0;
  for (int k = 0; k < n_; ++k)
    if (is_lambda(k)) x0_(k) /= t_ref_;
  for (int i = 0; i < 3; ++i) {
    x0_(2 * i) -= ref_a_(i);
    x0_(8 * elements() + 2 * i) -= ref_b_(i);
  }
}

double LineComponent::magnitude(int k) const {
  if (is_lambda(k) || k % 2 == 1) return 1.0;
  double v = x0_(k);
  const int i = (k % 8) / 2;  // 0 x, 1 y, 2 z
  if (k < 8) v += ref_a_(i);
  if (k >= 8 * elements()) v += ref_b_(i);
  return std::max(1.0, std::abs(v));
}

std::string LineComponent::unknown_name(int k) const {
  static const char* kNode[] = {"x", "x'", "y", "y'", "z", "z'", "lambda"};
  if (k % 8 == 7) return "element " + std::to_string(k / 8) + " lambda_mid";
  return "node " + std::to_string(k / 8) + " " + kNode[k % 8];
}

core::VecX LineComponent::internal_rate(const core::VecX& x) const {
  core::VecX u = x.segment(offset_, n_);
  for (int k = 0; k < n_; ++k)
    if (is_lambda(k)) u(k) *= t_ref_;
  return u;
}

core::VecX LineComponent::internal(const core::VecX& x) const {
  core::VecX u = internal_rate(x);
  for (int i = 0; i < 3; ++i) {
    u(2 * i) += ref_a_(i);
    u(8 * elements() + 2 * i) += ref_b_(i);
  }
  return u;
}

LineComponent::Target LineComponent::target(const LineEndTarget& e, const core::Vec3& r_ref,
                                            const core::VecX& q, double t_s, double ramp,
                                            bool statics) const {
  Target t;
  t.g.setZero();
  t.r = e.point_m - r_ref;  // exactly zero for fixed and prescribed ends
  switch (e.kind) {
    case model::LineEndKind::anchor:
      break;
    case model::LineEndKind::prescribed:
      // the rest point is the static position; the motion is ramped in like the loads
      if (!statics) t.r += ramp * prescribed_offset(e.motion, t_s);
      break;
    case model::LineEndKind::body: {
      const bodies::Pose pose = bodies::make_pose(q.segment<6>(*e.body_offset));
      // the body's displacement first, so that a body at rest gives exactly zero
      t.r = (q.segment<3>(*e.body_offset) - e.body_q0.head<3>()) +
            (bodies::point_position(pose, e.point_m) - q.segment<3>(*e.body_offset)) -
            (r_ref - e.body_q0.head<3>());
      t.g = bodies::point_jacobian(pose, e.point_m);
      t.on_body = true;
      break;
    }
  }
  return t;
}

void LineComponent::assemble_end(const LineEndTarget& e, const core::Vec3& r_ref, int node,
                                 double k, const system::State& s, system::Assembly& out) const {
  const Target t = target(e, r_ref, s.q, s.t_s, s.ramp, s.statics);
  const int local = 8 * node;  // x at local, y at local + 2, z at local + 4
  const int row = offset_ + local;
  const core::Vec3 r(s.q(row), s.q(row + 2), s.q(row + 4));  // relative to r_ref
  // f: the spring's pull on the attachment; the node gets -f, hence the residual +f
  const core::Vec3 f = k * (r - t.r);
  for (int i = 0; i < 3; ++i) {
    out.residual(row + 2 * i) += f(i);
    out.scale(row + 2 * i) += std::abs(f(i));
  }
  if (t.on_body) out.add_residual(*e.body_offset, -t.g.transpose() * f);
  const auto k_blk = static_cast<std::size_t>(block_index(out));
  if (out.block_tangent(k_blk)) {
    solve::ArrowBlock& blk = out.K.blocks[k_blk];
    for (int i = 0; i < 3; ++i) blk.band(local + 2 * i, local + 2 * i) += k;
    if (t.on_body) {
      for (int i = 0; i < 3; ++i) {
        blk.lower_coupling.block<1, 6>(local + 2 * i, *e.body_offset) -= k * t.g.row(i);
        blk.upper_coupling.block<6, 1>(*e.body_offset, local + 2 * i) -= k * t.g.row(i).transpose();
      }
    }
  }
  if (!t.on_body || !out.body_tangent()) return;
  const int b = *e.body_offset;
  const bodies::Pose pose = bodies::make_pose(s.q.segment<6>(b));
  out.K.body.block<6, 6>(b, b) +=
      k * t.g.transpose() * t.g - bodies::point_hessian(pose, e.point_m, f);
}

int LineComponent::block_index(const system::Assembly& out) const {
  const int k = out.K.block_of(offset_);
  if (k < 0 || out.K.blocks[static_cast<std::size_t>(k)].offset != offset_ ||
      out.K.blocks[static_cast<std::size_t>(k)].band.size() != n_) {
    throw std::logic_error("line " + name_ + ": the assembly has no block of this line's shape");
  }
  return k;
}

void LineComponent::element_state(const system::State& s, int e, ElementState& st) const {
  // read straight from the system state: the lambdas unscaled, the end nodes' offsets
  // restored (internal()), without copying the whole line per evaluation
  const int base = offset_ + 8 * e;
  st.u = s.q.segment<kElementDofs>(base).cwiseProduct(element_factor_);
  if (s.statics) {
    st.u_dot.setZero();
    st.u_ddot.setZero();
  } else {
    st.u_dot = s.v.segment<kElementDofs>(base).cwiseProduct(element_factor_);
    st.u_ddot = s.a.segment<kElementDofs>(base).cwiseProduct(element_factor_);
  }
  for (int i = 0; i < 3; ++i) {
    if (e == 0) st.u(2 * i) += ref_a_(i);
    if (e == elements() - 1) st.u(8 + 2 * i) += ref_b_(i);
  }
}

void LineComponent::assemble(const system::State& s, system::Assembly& out) const {
  const auto blk = static_cast<std::size_t>(block_index(out));
  const bool tangent = out.block_tangent(blk);
  // In statics the current drags the line at rest: the element's dynamic terms with zero
  // rates are exactly that drag (and its tangent through the line's direction).
  const bool static_current = s.statics && !current_.empty();
  const bool dynamic_terms = !s.statics || static_current;
  const bool step_water = !s.statics && fluid_.size() == static_cast<std::size_t>(elements());
  FluidAtGauss still;
  ElementState st;
  for (int e = 0; e < elements(); ++e) {
    element_state(s, e, st);
    const auto seg = static_cast<std::size_t>(segment_[e]);
    const FluidAtGauss* fluid = nullptr;
    if (step_water) fluid = &fluid_[static_cast<std::size_t>(e)];
    if (static_current) {
      const auto at = gauss_positions(length_[static_cast<std::size_t>(e)], st.u);
      for (int g = 0; g < kGaussPoints; ++g) still.velocity[g] = current_.velocity(at[g].z());
      fluid = &still;
    }
    const int local = 8 * e;
    if (!tangent) {
      ElementVector r =
          rod_element_residual(shapes_[seg], segments_[seg].rod, seabed_, st, fluid, dynamic_terms);
      out.add_residual(offset_ + local, r.cwiseProduct(element_factor_));
      continue;
    }
    const ElementOutput el = rod_element(length_[static_cast<std::size_t>(e)], segments_[seg].rod,
                                         seabed_, st, fluid, dynamic_terms);
    ElementVector r = el.residual_static;
    if (dynamic_terms) r += el.residual_dynamic;
    out.add_residual(offset_ + local, r.cwiseProduct(element_factor_));
    // column by column: (local + i, local + j) for i = 0 .. 14 is contiguous band storage
    for (int j = 0; j < kElementDofs; ++j) {
      double* kc = &out.K.blocks[blk].band(local, local + j);
      double* cc = &out.C.blocks[blk].band(local, local + j);
      double* mc = &out.M.blocks[blk].band(local, local + j);
      const double fj = element_factor_(j);
      for (int i = 0; i < kElementDofs; ++i) {
        const double f = element_factor_(i) * fj;
        double kij = el.stiffness_static(i, j);
        if (dynamic_terms) kij += el.stiffness_dynamic(i, j);
        kc[i] += f * kij;
        if (s.statics) continue;
        cc[i] += f * el.damping(i, j);
        mc[i] += f * el.mass(i, j);
      }
    }
  }
  // Yardsticks for convergence: element contributions cancel in the tangent rows of a
  // straight line and the constraint rows are near zero everywhere, so |contributions| alone
  // would make the relative residual ~1; measure force rows by T_ref, moment-like (tangent)
  // and constraint rows by T_ref L_e (the constraint row then reads as a strain).
  out.scale.segment(offset_, n_) += yardstick_;
  // point attachments (node_loads.hpp) on the node's position rows; the node's rates are
  // those of its unknowns (end offsets included)
  for (std::size_t k = 0; k < node_loads_.size(); ++k) {
    const NodeLoad& p = node_loads_[k];
    const int row = offset_ + 8 * p.node;
    Vec3 u_f = Vec3::Zero(), a_f = Vec3::Zero();
    if (s.statics) {
      if (!current_.empty()) u_f = current_.velocity(node_position(s.q, p.node).z());
    } else if (node_fluid_.size() == node_loads_.size()) {
      std::tie(u_f, a_f) = node_fluid_[k];
    }
    const Vec3 r_t = s.statics ? Vec3::Zero() : Vec3(s.v(row), s.v(row + 2), s.v(row + 4));
    const Vec3 r_tt = s.statics ? Vec3::Zero() : Vec3(s.a(row), s.a(row + 2), s.a(row + 4));
    const NodeLoadTerms t = node_load_terms(p, r_t, r_tt, u_f, a_f, s.statics);
    for (int i = 0; i < 3; ++i)
      out.add_residual(row + 2 * i, Eigen::Vector<double, 1>(t.residual(i)));
    if (!tangent || s.statics) continue;
    solve::BandMatrix& m = out.M.blocks[blk].band;
    solve::BandMatrix& c = out.C.blocks[blk].band;
    for (int i = 0; i < 3; ++i) {
      m(8 * p.node + 2 * i, 8 * p.node + 2 * i) += t.mass_kg;
      for (int j = 0; j < 3; ++j) c(8 * p.node + 2 * i, 8 * p.node + 2 * j) += t.damping(i, j);
    }
  }
  assemble_end(end_a_, ref_a_, 0, k_a_, s, out);
  assemble_end(end_b_, ref_b_, elements(), k_b_, s, out);
  assemble_end_rotation(end_a_, 0, s, out);
  assemble_end_rotation(end_b_, elements(), s, out);
}

void LineComponent::assemble_end_rotation(const LineEndTarget& e, int node, const system::State& s,
                                          system::Assembly& out) const {
  const double kr = e.rotational_stiffness_n_m_rad;
  if (!(kr > 0)) return;
  const int local = 8 * node + 1;  // x' at local, y' at local + 2, z' at local + 4
  const int row = offset_ + local;
  const core::Vec3 r1(s.q(row), s.q(row + 2), s.q(row + 4));
  const double len = std::max(r1.norm(), 1e-12);
  const core::Vec3 tau = r1 / len;
  core::Vec3 d = e.direction;
  core::Mat36 jd = core::Mat36::Zero();  // d(R d_b)/dq of a body end
  std::optional<bodies::Pose> pose;
  if (e.kind == model::LineEndKind::body) {
    pose = bodies::make_pose(s.q.segment<6>(*e.body_offset));
    d = bodies::point_position(*pose, e.direction) - pose->q.head<3>();
    jd = bodies::point_jacobian(*pose, e.direction);
    jd.leftCols<3>().setZero();  // a direction does not move with the body's translation
  }
  const core::Mat3 p = core::Mat3::Identity() - tau * tau.transpose();
  const core::Vec3 g = -(kr / len) * (p * d);  // dE/dr'
  const core::Vec3 f = kr * (tau - d);         // -dE/dd
  for (int i = 0; i < 3; ++i) {
    out.residual(row + 2 * i) += g(i);
    out.scale(row + 2 * i) += std::abs(g(i));
  }
  if (pose) out.add_residual(*e.body_offset, -jd.transpose() * f);
  const auto k_blk = static_cast<std::size_t>(block_index(out));
  if (out.block_tangent(k_blk)) {
    const core::Mat3 k_tt = (kr / (len * len)) * (tau.dot(d) * p + tau * (p * d).transpose() +
                                                  (p * d) * tau.transpose());
    solve::ArrowBlock& blk = out.K.blocks[k_blk];
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) blk.band(local + 2 * i, local + 2 * j) += k_tt(i, j);
    if (pose) {
      const core::Mat36 k_tb = -(kr / len) * p * jd;  // d g / d q_body
      for (int i = 0; i < 3; ++i) {
        blk.lower_coupling.block<1, 6>(local + 2 * i, *e.body_offset) += k_tb.row(i);
        blk.upper_coupling.block<6, 1>(*e.body_offset, local + 2 * i) += k_tb.row(i).transpose();
      }
    }
  }
  if (!pose || !out.body_tangent()) return;
  const int b = *e.body_offset;
  out.K.body.block<6, 6>(b, b) +=
      kr * jd.transpose() * jd - bodies::point_hessian(*pose, e.direction, f);
}

void LineComponent::set_node_loads(std::vector<NodeLoad> loads) {
  for (const auto& p : loads) {
    if (p.node < 0 || p.node > elements())
      throw std::invalid_argument("line " + name_ + ": attachment at node " +
                                  std::to_string(p.node) + ", the line has nodes 0 to " +
                                  std::to_string(elements()));
  }
  node_loads_ = std::move(loads);
}

void LineComponent::set_water(environment::CurrentProfile current,
                              std::shared_ptr<const environment::WaveField> waves, double ramp_s) {
  current_ = std::move(current);
  waves_ = std::move(waves);
  ramp_s_ = ramp_s;
  wave_points_.reset();
  if (waves_ && !waves_->calm()) wave_points_.emplace(*waves_);
}

void LineComponent::store_gauss_positions(const core::VecX& q) {
  if (!has_water()) return;
  node_load_at_.resize(node_loads_.size());
  for (std::size_t k = 0; k < node_loads_.size(); ++k)
    node_load_at_[k] = node_position(q, node_loads_[k].node);
  gauss_at_.resize(static_cast<std::size_t>(elements()));
  for (int e = 0; e < elements(); ++e) {
    // gauss_positions() with the segment's Hermite values at the Gauss points (ElementShapes),
    // each coordinate from its node positions and tangents (r(0), r'(0), r(L), r'(L))
    const ElementShapes& sh = shapes_[static_cast<std::size_t>(segment_[e])];
    auto& at = gauss_at_[static_cast<std::size_t>(e)];
    for (int i = 0; i < 3; ++i) {
      const double* u = q.data() + offset_ + 8 * e;
      const double r0 = u[position_index(i, 0)] + (e == 0 ? ref_a_(i) : 0.0);
      const double r1 = u[position_index(i, 2)] + (e == elements() - 1 ? ref_b_(i) : 0.0);
      const double t0 = u[position_index(i, 1)], t1 = u[position_index(i, 3)];
      for (int g = 0; g < kGaussPoints; ++g)
        at[g](i) = sh.a[g][0] * r0 + sh.a[g][1] * t0 + sh.a[g][2] * r1 + sh.a[g][3] * t1;
    }
  }
}

void LineComponent::start(double t_s, const core::VecX& q, const core::VecX& /*v*/) {
  history_a_ = {};
  history_b_ = {};
  step_.valid = false;
  store_gauss_positions(q);
  // the initial acceleration already meets the current (the static state had its drag)
  update_water(t_s);
}

void LineComponent::end_step(double /*t_s*/, const core::VecX& q, const core::VecX& /*v*/) {
  store_gauss_positions(q);
  if (!step_.valid) return;
  if (step_.h_s != history_h_s_) {
    history_a_ = {};
    history_b_ = {};
    history_h_s_ = step_.h_s;
  }
  interpolate_end_rows(step_.alpha_f, step_.q_n, q);
  auto push = [](EndHistory& h, const core::Vec3& offset) {
    h.before = h.last;
    h.last = offset;
    h.count = std::min(h.count + 1, 2);
  };
  push(history_a_, end_offset(end_a_, ref_a_, 0, q_f_));
  push(history_b_, end_offset(end_b_, ref_b_, elements(), q_f_));
  step_.valid = false;
}

template <typename F>
void LineComponent::for_end_rows(F f) const {
  for (const auto* e : {&end_a_, &end_b_}) {
    const int row = offset_ + (e == &end_a_ ? 0 : 8 * elements());
    for (int i = 0; i < 3; ++i) f(row + 2 * i);
    if (e->body_offset)
      for (int i = 0; i < 6; ++i) f(*e->body_offset + i);
  }
}

void LineComponent::interpolate_end_rows(double alpha_f, const core::VecX& q_n,
                                         const core::VecX& q) {
  q_f_.resize(q.size());
  for_end_rows([&](int i) { q_f_(i) = (1.0 - alpha_f) * q(i) + alpha_f * q_n(i); });
}

core::Vec3 LineComponent::end_offset(const LineEndTarget& e, const core::Vec3& r_ref, int node,
                                     const core::VecX& q_f) const {
  const Target t = target(e, r_ref, q_f, step_.t_f_s, step_.ramp, false);
  const int row = offset_ + 8 * node;
  return core::Vec3(q_f(row), q_f(row + 2), q_f(row + 4)) - t.r;
}

void LineComponent::predict(double t_n_s, double h_s, double alpha_f, double ramp,
                            const core::VecX& q_n, core::VecX& q) {
  step_.t_f_s = t_n_s + (1.0 - alpha_f) * h_s;
  step_.h_s = h_s;
  step_.alpha_f = alpha_f;
  step_.ramp = ramp;
  step_.q_n.resize(q_n.size());
  for_end_rows([&](int i) { step_.q_n(i) = q_n(i); });
  step_.valid = true;
  if (h_s != history_h_s_) return;
  // The target at the residual time needs the bodies' predicted q_f (body ends).
  interpolate_end_rows(alpha_f, q_n, q);
  auto place = [&](const LineEndTarget& e, const core::Vec3& r_ref, int node, const EndHistory& h) {
    if (h.count == 0) return;
    const core::Vec3 offset = h.count >= 2 ? core::Vec3(2.0 * h.last - h.before) : h.last;
    const Target t = target(e, r_ref, q_f_, step_.t_f_s, ramp, false);
    const int row = offset_ + 8 * node;
    for (int i = 0; i < 3; ++i) {
      const double r_f = t.r(i) + offset(i);
      q(row + 2 * i) = (r_f - alpha_f * q_n(row + 2 * i)) / (1.0 - alpha_f);
    }
  };
  place(end_a_, ref_a_, 0, history_a_);
  place(end_b_, ref_b_, elements(), history_b_);
}

void LineComponent::begin_step(double t_n_s, double h_s, double alpha_f) {
  update_water(t_n_s + (1.0 - alpha_f) * h_s);
}

void LineComponent::update_water(double t) {
  if (!has_water() || gauss_at_.size() != static_cast<std::size_t>(elements())) return;
  const auto clock_start = std::chrono::steady_clock::now();
  const double ramp = loads::ramp_factor(t, ramp_s_);
  const bool waves = wave_points_ && ramp > 0.0;
  // the Gauss points element by element, then the node loads' nodes
  const std::size_t gauss = gauss_at_.size() * kGaussPoints;
  if (waves) {
    water_points_.resize(gauss + node_load_at_.size());
    for (std::size_t e = 0; e < gauss_at_.size(); ++e)
      std::copy(gauss_at_[e].begin(), gauss_at_[e].end(), water_points_.begin() + e * kGaussPoints);
    std::copy(node_load_at_.begin(), node_load_at_.end(), water_points_.begin() + gauss);
    water_kinematics_.resize(water_points_.size());
    wave_points_->evaluate(water_points_, t, water_kinematics_);
  }
  // the fluid's velocity and acceleration at point i (at height z): the current, and the
  // ramped waves
  auto fluid_at = [&](std::size_t i, double z, Vec3& vel, Vec3& acc) {
    if (waves) {
      vel = ramp * water_kinematics_[i].velocity;
      acc = ramp * water_kinematics_[i].acceleration;
    } else {
      vel.setZero();
      acc.setZero();
    }
    if (!current_.empty()) vel += current_.velocity(z);
  };
  fluid_.resize(static_cast<std::size_t>(elements()));
  for (std::size_t e = 0; e < fluid_.size(); ++e) {
    for (int g = 0; g < kGaussPoints; ++g) {
      fluid_at(e * kGaussPoints + static_cast<std::size_t>(g), gauss_at_[e][g].z(),
               fluid_[e].velocity[g], fluid_[e].acceleration[g]);
    }
  }
  node_fluid_.resize(node_load_at_.size());
  for (std::size_t k = 0; k < node_fluid_.size(); ++k) {
    fluid_at(gauss + k, node_load_at_[k].z(), node_fluid_[k].first, node_fluid_[k].second);
  }
  kinematics_s_ +=
      std::chrono::duration<double>(std::chrono::steady_clock::now() - clock_start).count();
}

double LineComponent::lambda_at(const core::VecX& q, int k) const {
  return t_ref_ * q(offset_ + k);
}

core::Vec3 LineComponent::node_vector(const core::VecX& q, int n, int first) const {
  const int b = offset_ + 8 * n + first;
  return core::Vec3(q(b), q(b + 2), q(b + 4));
}

double LineComponent::node_tension(const core::VecX& q, int n) const {
  return lambda_at(q, 8 * n + 6) * node_vector(q, n, 1).norm();
}

core::Vec3 LineComponent::node_position(const core::VecX& q, int n) const {
  core::Vec3 r = node_vector(q, n, 0);
  if (n == 0) r += ref_a_;
  if (n == elements()) r += ref_b_;
  return r;
}

double LineComponent::tension_a(const core::VecX& q) const {
  return node_tension(q, 0);
}

double LineComponent::tension_b(const core::VecX& q) const {
  return node_tension(q, elements());
}

std::optional<double> LineComponent::end_moment(const LineEndTarget& e, int node,
                                                const core::VecX& q) const {
  const double kr = e.rotational_stiffness_n_m_rad;
  if (!(kr > 0)) return std::nullopt;
  const int row = offset_ + 8 * node + 1;  // the node's tangent r'
  const core::Vec3 r1(q(row), q(row + 2), q(row + 4));
  core::Vec3 d = e.direction;
  if (e.kind == model::LineEndKind::body) {
    const bodies::Pose pose = bodies::make_pose(q.segment<6>(*e.body_offset));
    d = bodies::point_position(pose, e.direction) - pose.q.head<3>();  // R d_b, as assembled
  }
  return kr * r1.normalized().cross(d).norm();
}

std::optional<double> LineComponent::end_moment_a(const core::VecX& q) const {
  return end_moment(end_a_, 0, q);
}

std::optional<double> LineComponent::end_moment_b(const core::VecX& q) const {
  return end_moment(end_b_, elements(), q);
}

core::Vec3 LineComponent::end_force(const LineEndTarget& e, const core::Vec3& r_ref, int node,
                                    double k, const core::VecX& q, double t_s, double ramp,
                                    bool statics) const {
  // the end spring's pull, k (r_node - r_target), both relative to r_ref
  return k * (node_vector(q, node, 0) - target(e, r_ref, q, t_s, ramp, statics).r);
}

core::Vec3 LineComponent::force_a(const core::VecX& q, double t_s, double ramp,
                                  bool statics) const {
  return end_force(end_a_, ref_a_, 0, k_a_, q, t_s, ramp, statics);
}

core::Vec3 LineComponent::force_b(const core::VecX& q, double t_s, double ramp,
                                  bool statics) const {
  return end_force(end_b_, ref_b_, elements(), k_b_, q, t_s, ramp, statics);
}

double LineComponent::suspended_length(const core::VecX& q) const {
  if (!seabed_.enabled || !(seabed_.stiffness_pa_per_m > 0)) return total_length_;
  const core::VecX u = internal(q);
  double s_node = 0, grounded = 0;
  for (int e = 0; e < elements(); ++e) {
    const double len = length_[static_cast<std::size_t>(e)];
    const ElementVector ue = u.segment<kElementDofs>(8 * e);
    const double kd = seabed_.stiffness_pa_per_m *
                      segments_[static_cast<std::size_t>(segment_[e])].rod.diameter_m;
    for (const auto& [x0, x1] : contact_intervals(len, ue, seabed_.depth_m)) {
      double part = (x1 - x0) * len;
      // a crossing of the plane inside the line is a touchdown: the foundation's transition
      // length sqrt(T / (k d)) lies beyond the rigid-floor touchdown (line_statics.hpp)
      for (const double xi : {x0, x1}) {
        const double s = s_node + xi * len;
        const bool interior_crossing = (xi > 0 && xi < 1) && s > 0 && s < total_length_;
        if (!interior_crossing) continue;
        const double t = element_lambda(ue, xi) * element_tangent(len, ue, xi).norm();
        part -= std::sqrt(std::max(t, 0.0) / kd);
      }
      grounded += std::max(0.0, part);
    }
    s_node += len;
  }
  return total_length_ - grounded;
}

}  // namespace floatsweep::engine::lines
