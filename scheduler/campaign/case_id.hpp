#pragma once
// Case ids and per-case seeds of a campaign (docs/campaigns.md, "Ids and seeds"): both are
// pure functions of text, so they are the same on every run, platform and rank.

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>

namespace floatsweep::scheduler {

/// Case id of a single run: the case name with anything but [A-Za-z0-9._-] replaced by '-'
/// ("case" for an empty name).
std::string case_id_from_name(const std::string& name);

/// 64-bit FNV-1a of the bytes of `text`.
std::uint64_t fnv1a64(std::string_view text);

/// A number as ids and tables show it: a whole number below 2^53 in magnitude as an
/// integer ("1868", also for 1868.0 and 1.868e3), anything else in the shortest form that
/// reads back to the same double (std::to_chars: "0.1", "2.5e-07").
std::string canonical_number(double value);

/// A parameter value as ids and tables show it: a plain number per canonical_number (a
/// plain integer keeps all its digits); a quoted text that looks like a number keeps its
/// quotes ("\"5\"", so that it differs from 5); other text as written; lists and mappings
/// in flow style, "[1, 2]" and "{k: v}", of canonical items.
std::string canonical_value(const YAML::Node& value);

/// The value of a plain-number scalar, else nothing.
std::optional<double> numeric_value(const YAML::Node& value);

/// "c-" + 12 hex digits: the top 48 bits of fnv1a64 over "NAME=VALUE\n" for every
/// parameter, sorted by name (the map's order), values canonical. So the id depends on the
/// values alone, not on the order the campaign file lists its parameters in.
std::string case_id(const std::map<std::string, std::string>& parameters);

/// The case's own seed: fnv1a64("CAMPAIGN/ID") through the SplitMix64 finaliser (so that
/// nearby ids give unrelated seeds), shifted right by one bit so that it fits the case
/// file's seed keys (whole numbers up to 2^63 - 1). A case rerun alone gets the same seed.
std::uint64_t case_seed(const std::string& campaign_name, const std::string& case_id);

}  // namespace floatsweep::scheduler
