#pragma once
// Shared by the execute tests: a scratch folder, small synthetic results and tiny cases.

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "engine/core/results.hpp"
#include "scheduler/execute/case_task.hpp"

namespace floatsweep::testing {

/// A fresh folder under the system's temp folder, removed with its contents at the end.
class ScratchDir {
 public:
  explicit ScratchDir(const std::string& tag) {
    static int counter = 0;
    path_ =
        std::filesystem::temp_directory_path() /
        ("fs-execute-" + tag + "-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  std::string file(const std::string& name) const { return (path_ / name).string(); }
  std::string str() const { return path_.string(); }

 private:
  std::filesystem::path path_;
};

/// Results of a made-up case: `nt` samples of one two-column dataset, one channel.
inline core::CaseResults synthetic_results(const std::string& id, double scale, bool done = true) {
  core::CaseResults r;
  r.id = id;
  r.status = done ? core::CaseStatus::done : core::CaseStatus::failed;
  r.error = done ? "" : "numerical failure at t = 1 s in body a surge: it broke";
  r.wall_time_s = 0.5 * scale;
  r.input_yaml = "floatsweep: 1\nname: " + id + "\n";
  r.parameters = {{"k", std::to_string(static_cast<int>(scale))}};
  const int nt = 11;
  for (int i = 0; i < nt; ++i) r.time_s.push_back(0.5 * i);
  core::Dataset d{"connections/hawser/tension", {"tension"}, {"N"}, {}};
  for (int i = 0; i < nt; ++i) d.values.push_back(scale * (1.0 + (i % 4)));
  r.datasets.push_back(d);
  core::ChannelSummary c;
  c.name = "connections/hawser/tension";
  c.units = "N";
  c.statistics = {scale * 2.4, scale, scale, scale * 4,
                  0.1,         1.9,   2.0,   static_cast<std::size_t>(nt)};
  r.channels.push_back(c);
  return r;
}

/// The quick-start two-mass-spring case, shortened to `duration_s` of simulated time.
inline std::string quick_case(double duration_s) {
  std::ifstream in(std::string(FLOATSWEEP_SOURCE_DIR) +
                   "/campaigns/quickstart/two-mass-spring.yaml");
  std::stringstream text;
  text << in.rdbuf();
  std::string s = text.str();
  const std::string from = "duration: 10800";
  s.replace(s.find(from), from.size(), "duration: " + std::to_string(duration_s));
  const std::string ramp = "ramp: 240";
  s.replace(s.find(ramp), ramp.size(), "ramp: 5");
  return s;
}

inline scheduler::CaseTask quick_task(std::size_t index, double duration_s) {
  scheduler::CaseTask t;
  t.index = index;
  t.id = "c-00000000000" + std::to_string(index % 10);
  t.parameters = {{"n", std::to_string(index)}};
  t.yaml = quick_case(duration_s);
  t.label = "quick as " + t.id;
  t.base_dir = std::string(FLOATSWEEP_SOURCE_DIR) + "/campaigns/quickstart";
  return t;
}

}  // namespace floatsweep::testing
