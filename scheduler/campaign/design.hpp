#pragma once
// The design of a campaign: which values each case takes (grid, zip, lhs), and the key
// paths they go to. expand.hpp turns these into cases.

#include <yaml-cpp/yaml.h>

#include <vector>

#include "scheduler/campaign/campaign_reader.hpp"
#include "scheduler/campaign/key_path.hpp"

namespace floatsweep::scheduler {

/// Every parameter's key path, parsed and checked against the base case: a syntax error
/// or a missing part is a core::InputError at the parameter's `path`, found naming the part
/// ("bodies[shuttel]: no item named 'shuttel' (items: fpso, shuttle)").
std::vector<KeyPath> parameter_paths(const CampaignSpec& spec);

/// The values of every case, [case][parameter], parameters in file order.
///  - grid: the full factorial, the last parameter varying fastest;
///  - zip: case i takes value i of every parameter (the reader checked equal lengths);
///  - lhs: latin_hypercube(samples, parameters, seed) with the dimensions taken by
///    parameter NAME in sorted order (so reordering the file changes nothing), each scaled
///    to min + (max - min) u, rounded to the fewest significant digits (6 or more) that
///    keep it in its stratum, and written as canonical_number.
std::vector<std::vector<YAML::Node>> design_points(const CampaignSpec& spec);

}  // namespace floatsweep::scheduler
