#pragma once
// Shared pieces of the case reader, split by section over case_reader_*.cpp. Not a public
// interface: include io/case_reader.hpp instead.

#include <string>
#include <vector>

#include "engine/model/model.hpp"
#include "io/fatigue_spec.hpp"
#include "io/yaml_access.hpp"

namespace floatsweep::io::detail {

/// Resolves a path written in the case file against the case file's folder.
std::string resolve_path(const std::string& base_dir, const std::string& path);

/// π/180.
double deg_to_rad(double degrees);

/// The DOF names surge..yaw, in order.
const std::vector<std::string>& dof_names();

/// Reads item.name: required, non-empty, free of '/', '[' and ']' (they separate HDF5
/// groups and campaign key paths), and not already in `seen` (appended). `what` names the
/// kind of item in messages ("body").
std::string read_unique_name(const YamlNode& item, std::vector<std::string>& seen,
                             const std::string& what);

/// The text of `node`, which must be one of `names`; otherwise fails with expected
/// "the name of a WHAT (a, b)" (and a suggestion), found "'text'".
std::string require_name(const YamlNode& node, const std::vector<std::string>& names,
                         const std::string& what);

// Sections, in reading order (later ones refer to earlier ones through `c`).
model::Environment read_environment(const YamlNode& env);
std::vector<model::HydroSet> read_hydro(const YamlNode& list, const std::string& base_dir);
std::vector<model::LineType> read_line_types(const YamlNode& list);
/// A line type's or connection's `fatigue` mapping.
FatigueSpec read_fatigue(const YamlNode& f);
std::vector<model::Body> read_bodies(const YamlNode& list, const model::Case& c,
                                     const std::string& base_dir);
std::vector<model::AddedMassCoupling> read_added_mass_coupling(const YamlNode& list,
                                                               const model::Case& c);
std::vector<model::Line> read_lines(const YamlNode& list, const model::Case& c,
                                    const std::string& base_dir);
std::vector<model::Connection> read_connections(const YamlNode& list, const model::Case& c);
model::Analysis read_analysis(const YamlNode& analysis, const model::Case& c);

}  // namespace floatsweep::io::detail
