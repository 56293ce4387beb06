#pragma once
// What each tension channel of a case measures, from the case YAML stored with its results:
// the line type at a line's end or node, or the connection, with its breaking load and the
// fatigue curve the case file names for it (`fatigue:` of a line type or connection).

#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "io/fatigue_spec.hpp"

namespace floatsweep::io {

struct ComponentFatigue {
  std::string component;  ///< "line type chain" or "connection hawser"
  std::optional<double> mbl_n;
  std::optional<FatigueSpec> fatigue;
};

class CaseComponents {
 public:
  /// Reads the line types (as the case reader does), the lines' segments and the
  /// connections of a case's YAML; `label` names it in errors (core::InputError).
  static CaseComponents from_yaml(const std::string& yaml, const std::string& label);

  /// The component behind a tension channel (io::is_tension_channel), nullptr when the
  /// case has none of that name. A node between two segments belongs to the segment after
  /// it (node 0, end a, to the first; the last node, end b, to the last).
  const ComponentFatigue* of_channel(const std::string& channel) const;

 private:
  std::map<std::string, ComponentFatigue> types_;
  std::map<std::string, ComponentFatigue> connections_;
  /// line -> its segments' (type, elements), from end a
  std::map<std::string, std::vector<std::pair<std::string, int>>> lines_;
};

}  // namespace floatsweep::io
