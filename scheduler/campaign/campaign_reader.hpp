#pragma once
// The campaign file (YAML) → CampaignSpec, with all its checks (docs/campaigns.md): the
// keys and their values, the base case (read with the case reader, so its errors surface
// before anything runs), every parameter's key path applied to the base case, and every
// expanded case read back with the case reader. Every error is a core::InputError naming
// the file, line, column and key path; a campaign file that cannot be read is a
// core::FileError. Expanding the spec into cases is scheduler::expand.

#include <yaml-cpp/yaml.h>

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "engine/core/errors.hpp"

namespace floatsweep::scheduler {

/// grid: full factorial; zip: element-wise; lhs: Latin hypercube sampling.
enum class CampaignDesign { grid, zip, lhs };

/// One swept parameter as the campaign file gives it.
struct CampaignParameter {
  /// values: a list; range: integers first..last; interval: lhs bounds min..max.
  enum class Kind { values, range, interval };

  std::string name;
  std::string path;  ///< key path into the case, as written
  Kind kind = Kind::values;
  /// values and range: every value, in order (a range is stored expanded, as integers).
  std::vector<YAML::Node> values;
  double min = 0.0;  ///< interval only
  double max = 0.0;  ///< interval only

  core::SourceLocation where;         ///< the parameter's name in the file
  core::SourceLocation path_where;    ///< its `path` value
  core::SourceLocation values_where;  ///< its `values`, `range` or `min` value
  core::SourceLocation max_where;     ///< interval: its `max` value
  /// values: where each value is (parallel to `values`); range: empty.
  std::vector<core::SourceLocation> value_where;
  /// `probability: [...]`, one per value (grid and zip; empty when not given): the
  /// sea-state probability of each value, weighting `floatsweep post` over the campaign.
  std::vector<double> probability;
};

/// A campaign file, read and checked.
struct CampaignSpec {
  std::string file;  ///< the campaign file, as given
  std::string name;
  std::string base_file;  ///< the base case's path (resolved against the campaign's folder)
  std::string base_dir;   ///< the base case's folder: relative paths in its cases resolve here
  std::string base_text;  ///< the base case file's text
  /// The parsed base case. Shared by copies of the spec: read it, never change it (expand
  /// works on deep copies).
  YAML::Node base;
  CampaignDesign design = CampaignDesign::grid;
  std::vector<CampaignParameter> parameters;  ///< in file order
  std::size_t samples = 0;                    ///< lhs only
  std::uint64_t seed = 0;                     ///< lhs only
  core::SourceLocation parameters_where;      ///< the `parameters` mapping
};

/// At most this many cases per campaign: a guard against a typo that asks for billions.
inline constexpr std::size_t kMaxCampaignCases = 10'000'000;

/// Reads and checks a campaign file. The base path resolves against its folder.
CampaignSpec read_campaign(const std::string& path);

/// The same from text (tests): `file_label` is used in messages, `base_dir` resolves `base`.
CampaignSpec parse_campaign(const std::string& text, const std::string& file_label,
                            const std::string& base_dir);

/// Whether PATH is a campaign file: a line that starts with the top key
/// `floatsweep_campaign:`. Looked for in the text, not with a YAML parser: campaign files may
/// write key paths with brackets in flow style, which only the campaign reader accepts.
bool is_campaign_file(const std::string& path);

}  // namespace floatsweep::scheduler
