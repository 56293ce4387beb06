#pragma once
// The campaign index OUT.h5: what a user opens. It holds the case table, dense statistics
// tables for quick plots, and /cases/<id> as HDF5 external links to the per-case files
// OUT.h5.d/<id>.h5 (docs/campaigns.md, "Results"). Rebuilt whole and renamed into place,
// so a reader never sees it half written.

#include <array>
#include <cstddef>
#include <string>
#include <vector>

namespace floatsweep::io {

/// The statistics of the index's /campaign/statistics tables, in this order. rayleigh_mpm
/// is the Rayleigh most probable maximum over the record (post::rayleigh_mpm), NaN where it
/// is undefined (fewer than two up-crossings); the others are core::kStatisticFields.
inline constexpr std::array<const char*, 5> kTableStatistics = {"mean", "std", "min", "max",
                                                                "rayleigh_mpm"};

/// Everything the index holds, rows in design order (finished cases only).
struct IndexTable {
  std::string program_version;
  std::string campaign_name;
  std::string campaign_file;
  std::string folder_name;  ///< "OUT.h5.d": the per-case files' folder, beside OUT.h5
  std::size_t cases_total = 0;

  std::vector<std::string> ids;
  std::vector<std::string> statuses;  ///< "done" | "failed"
  std::vector<std::string> errors;
  std::vector<double> wall_time_s;
  /// Each row's probability (the campaign's `probability` keys, the product over the
  /// parameters that give one, not normalised); empty when the campaign gives none.
  std::vector<double> probability;

  struct Parameter {
    std::string name;  ///< the campaign's name; the dataset is named so unless reserved
    std::string path;  ///< its key path
    bool numeric = false;
    std::vector<double> numbers;     ///< one per row when numeric
    std::vector<std::string> texts;  ///< one per row otherwise
  };
  std::vector<Parameter> parameters;

  std::vector<std::string> channels;
  std::vector<std::string> channel_units;
  /// One [rows x channels] row-major table per kTableStatistics entry; NaN where a case
  /// has no such channel or failed.
  std::array<std::vector<double>, kTableStatistics.size()> statistics;
};

/// The dataset name of a parameter in /campaign: its own name, or "parameter.NAME" when
/// that would clash with a column of the table (id, status, error, ...).
std::string parameter_dataset_name(const std::string& name);

/// Writes the index crash-safely (temp file, sync, rename).
void write_index_file(const std::string& path, const IndexTable& table);

/// Reads back everything write_index_file wrote but folder_name (the links are not
/// followed). Throws core::FileError naming the file when it is not a readable index.
IndexTable read_index_file(const std::string& path);

/// Whether `path` is a campaign index that `floatsweep campaign` wrote (has /campaign with
/// a `cases_total` attribute). False for a missing or non-HDF5 file.
bool is_campaign_index(const std::string& path);

}  // namespace floatsweep::io
