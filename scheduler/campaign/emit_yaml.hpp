#pragma once
// YAML text of an expanded case.

#include <yaml-cpp/yaml.h>

#include <string>

namespace floatsweep::scheduler {

/// Emits `node` keeping what the case reader cares about: scalars exactly as written,
/// quoted scalars quoted (yaml-cpp's own emitter drops the quotes, which would turn the
/// text "5" into the number 5), and flow or block style per list and mapping. Comments
/// are not kept: yaml-cpp does not parse them.
std::string emit_yaml(const YAML::Node& node);

}  // namespace floatsweep::scheduler
