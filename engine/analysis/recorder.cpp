#include "engine/analysis/recorder.hpp"

namespace floatsweep::engine::analysis {

Recorder::Recorder(const build::System& sys)
    : sys_(sys),
      motion_(sys.bodies().size()),
      turret_(sys.turrets().size()),
      tension_(sys.springs().size()),
      line_a_(sys.lines().size()),
      line_b_(sys.lines().size()),
      moment_a_(sys.lines().size()),
      moment_b_(sys.lines().size()),
      node_t_(sys.lines().size()),
      shape_(sys.lines().size()) {}

void Recorder::record(double t_s, const core::VecX& q, const core::VecX& v) {
  if (waves_) elevation_.push_back(waves_->elevation(0.0, 0.0, t_s));
  time_s_.push_back(t_s);
  for (std::size_t b = 0; b < sys_.bodies().size(); ++b) {
    const int off = sys_.bodies()[b]->offset();
    for (int k = 0; k < 6; ++k) motion_[b].push_back(q(off + k));
  }
  for (std::size_t t = 0; t < sys_.turrets().size(); ++t) {
    const auto* turret = sys_.turrets()[t];
    const double yaw = q(turret->turret_offset());
    turret_[t].insert(turret_[t].end(),
                      {yaw, yaw - q(turret->hull_offset() + 5), turret->bearing_moment(v)});
  }
  for (std::size_t s = 0; s < sys_.springs().size(); ++s) {
    tension_[s].push_back(sys_.springs()[s]->tension(q, v));
  }
  for (std::size_t l = 0; l < sys_.lines().size(); ++l) {
    const auto* line = sys_.lines()[l];
    line_a_[l].push_back(line->tension_a(q));
    line_b_[l].push_back(line->tension_b(q));
    if (const auto m = line->end_moment_a(q)) moment_a_[l].push_back(*m);
    if (const auto m = line->end_moment_b(q)) moment_b_[l].push_back(*m);
    for (const int n : line->outputs().nodes) node_t_[l].push_back(line->node_tension(q, n));
    if (line->outputs().shape) {
      for (int n = 0; n <= line->elements(); ++n) {
        const core::Vec3 p = line->node_position(q, n);
        shape_[l].insert(shape_[l].end(), {p.x(), p.y(), p.z()});
      }
    }
  }
}

std::vector<core::Dataset> Recorder::datasets() const {
  std::vector<core::Dataset> out;
  for (std::size_t b = 0; b < sys_.bodies().size(); ++b) {
    core::Dataset d;
    d.path = "bodies/" + sys_.bodies()[b]->name() + "/motion";
    d.column_names = {"surge", "sway", "heave", "roll", "pitch", "yaw"};
    d.column_units = {"m", "m", "m", "rad", "rad", "rad"};
    d.values = motion_[b];
    out.push_back(std::move(d));
  }
  for (std::size_t t = 0; t < sys_.turrets().size(); ++t) {
    core::Dataset d;
    d.path = "bodies/" + sys_.turrets()[t]->name() + "/turret";
    d.column_names = {"turret_yaw", "bearing_angle", "bearing_moment"};
    d.column_units = {"rad", "rad", "N m"};
    d.values = turret_[t];
    out.push_back(std::move(d));
  }
  for (std::size_t l = 0; l < sys_.lines().size(); ++l) {
    const auto* line = sys_.lines()[l];
    for (const bool a : {true, false}) {
      core::Dataset d;
      d.path = "lines/" + sys_.lines()[l]->name() + (a ? "/tension_a" : "/tension_b");
      d.column_names = {"tension"};
      d.column_units = {"N"};
      d.values = a ? line_a_[l] : line_b_[l];
      out.push_back(std::move(d));
      // utilisation: tension over the breaking load of the line type at that end
      const auto& mbl = a ? line->outputs().mbl_a_n : line->outputs().mbl_b_n;
      if (!mbl) continue;
      core::Dataset u;
      u.path = "lines/" + line->name() + (a ? "/utilisation_a" : "/utilisation_b");
      u.column_names = {"utilisation"};
      u.column_units = {"-"};
      u.values = a ? line_a_[l] : line_b_[l];
      for (double& x : u.values) x /= *mbl;
      out.push_back(std::move(u));
    }
    for (const bool a : {true, false}) {
      const auto& moments = a ? moment_a_[l] : moment_b_[l];
      if (moments.empty()) continue;
      core::Dataset d;
      d.path = "lines/" + line->name() + (a ? "/moment_a" : "/moment_b");
      d.column_names = {"moment"};
      d.column_units = {"N m"};
      d.values = moments;
      out.push_back(std::move(d));
    }
    if (!line->outputs().nodes.empty()) {
      core::Dataset d;
      d.path = "lines/" + line->name() + "/node_tension";
      for (const int n : line->outputs().nodes) {
        d.column_names.push_back("tension_node_" + std::to_string(n));
        d.column_units.push_back("N");
      }
      d.values = node_t_[l];
      out.push_back(std::move(d));
    }
    if (line->outputs().shape) {
      core::Dataset d;
      d.path = "lines/" + line->name() + "/shape";
      for (int n = 0; n <= line->elements(); ++n) {
        for (const char* axis : {"x", "y", "z"}) {
          d.column_names.push_back(std::string(axis) + "_node_" + std::to_string(n));
          d.column_units.push_back("m");
        }
      }
      d.values = shape_[l];
      d.summarise = false;
      out.push_back(std::move(d));
    }
  }
  for (std::size_t s = 0; s < sys_.springs().size(); ++s) {
    core::Dataset d;
    d.path = "connections/" + sys_.springs()[s]->name() + "/tension";
    d.column_names = {"tension"};
    d.column_units = {"N"};
    d.values = tension_[s];
    out.push_back(std::move(d));
  }
  if (waves_) {
    core::Dataset d;
    d.path = "environment/wave_elevation";
    d.column_names = {"elevation"};
    d.column_units = {"m"};
    d.values = elevation_;
    out.push_back(std::move(d));
  }
  return out;
}

}  // namespace floatsweep::engine::analysis
