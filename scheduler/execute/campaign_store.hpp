#pragma once
// The master's side of a campaign's results: writes each finished case to its own file,
// keeps a small row per case (statistics of a few numbers per channel, never the time
// series) and rebuilds the index OUT.h5 from the rows, at most every few seconds so that
// the overhead stays small. Only the master rank, and only its main thread, uses it.

#include <chrono>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "engine/core/results.hpp"
#include "io/campaign_index.hpp"
#include "scheduler/execute/case_row.hpp"
#include "scheduler/execute/output_folder.hpp"

namespace floatsweep::scheduler {

/// What the index holds; io/campaign_index.hpp writes and reads it.
using io::IndexTable;

/// What the index says of the campaign whatever has finished: names and every case's id
/// and parameter values, in design order.
struct CampaignLayout {
  std::string program_version;
  std::string campaign_name;
  std::string campaign_file;
  std::vector<std::string> ids;
  /// Parameters with a value for every case (numbers or texts, as IndexTable::Parameter).
  std::vector<IndexTable::Parameter> parameters;
  /// Each case's CaseSpec::probability; empty when the campaign gives none.
  std::vector<double> probability;
};

class CampaignStore {
 public:
  CampaignStore(OutputPaths paths, CampaignLayout layout);

  const OutputPaths& paths() const { return paths_; }
  std::size_t cases_total() const { return layout_.ids.size(); }
  std::size_t finished() const { return finished_; }
  std::size_t failed() const { return failed_; }

  /// A case found complete on resume.
  void restore(std::size_t index, const CaseRow& row);
  /// Writes the case to OUT.h5.d/<id>.h5 (crash-safe: temp file then rename) with the
  /// campaign's parameters and records its row. Throws core::FileError when it cannot.
  void commit(std::size_t index, core::CaseResults results);

  /// Rebuilds the index if a case finished since the last rebuild and the last one is
  /// long enough ago: at least `min_interval_s`, and 20 times what the last took, so that
  /// rebuilding stays under 5 % of the master's time however large the campaign grows.
  /// Returns whether it rebuilt.
  bool rebuild_if_due();
  /// Rebuilds the index now.
  void rebuild();

  void set_min_interval(double seconds) { min_interval_s_ = seconds; }

  /// Time spent writing case files and the index (s), and rebuild count: the overhead.
  double case_write_s() const { return case_write_s_; }
  double index_write_s() const { return index_write_s_; }
  std::size_t rebuilds() const { return rebuilds_; }

 private:
  struct Row {
    bool done = false;
    std::string error;
    double wall_time_s = 0.0;
    std::vector<std::pair<std::uint32_t, TableValues>> channels;  ///< channel index, values
  };
  void record(std::size_t index, const CaseRow& row);
  IndexTable table() const;

  OutputPaths paths_;
  CampaignLayout layout_;
  std::vector<std::optional<Row>> rows_;  ///< one per case, design order
  std::vector<std::string> channel_names_, channel_units_;
  std::map<std::string, std::uint32_t> channel_index_;
  std::size_t finished_ = 0, failed_ = 0;
  bool dirty_ = true;
  double min_interval_s_ = 2.0;
  double last_rebuild_s_ = 0.0;
  std::chrono::steady_clock::time_point last_rebuild_at_{};
  double case_write_s_ = 0.0, index_write_s_ = 0.0;
  std::size_t rebuilds_ = 0;
};

}  // namespace floatsweep::scheduler
