#include "scheduler/execute/campaign_store.hpp"

#include <algorithm>
#include <limits>

#include "io/results_writer.hpp"

namespace floatsweep::scheduler {
namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

CampaignStore::CampaignStore(OutputPaths paths, CampaignLayout layout)
    : paths_(std::move(paths)), layout_(std::move(layout)), rows_(layout_.ids.size()) {}

void CampaignStore::record(std::size_t index, const CaseRow& row) {
  Row r;
  r.done = row.done;
  r.error = row.error;
  r.wall_time_s = row.wall_time_s;
  for (const auto& c : row.channels) {
    auto [it, added] =
        channel_index_.emplace(c.name, static_cast<std::uint32_t>(channel_names_.size()));
    if (added) {
      channel_names_.push_back(c.name);
      channel_units_.push_back(c.units);
    }
    r.channels.emplace_back(it->second, c.values);
  }
  auto& slot = rows_.at(index);
  if (!slot)
    ++finished_;
  else if (!slot->done)
    --failed_;
  if (!r.done) ++failed_;
  slot = std::move(r);
  dirty_ = true;
}

void CampaignStore::restore(std::size_t index, const CaseRow& row) {
  record(index, row);
}

void CampaignStore::commit(std::size_t index, core::CaseResults results) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::string& id = layout_.ids.at(index);
  results.id = id;
  io::write_results_file(paths_.case_file(id), {results}, io::ProgramInfo{layout_.program_version});
  record(index, row_from_results(results));
  case_write_s_ += seconds_since(t0);
}

IndexTable CampaignStore::table() const {
  IndexTable t;
  t.program_version = layout_.program_version;
  t.campaign_name = layout_.campaign_name;
  t.campaign_file = layout_.campaign_file;
  t.folder_name = paths_.folder_name;
  t.cases_total = layout_.ids.size();
  t.channels = channel_names_;
  t.channel_units = channel_units_;
  for (const auto& p : layout_.parameters) {
    IndexTable::Parameter q;
    q.name = p.name;
    q.path = p.path;
    q.numeric = p.numeric;
    t.parameters.push_back(std::move(q));
  }
  const std::size_t nc = channel_names_.size();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (std::size_t i = 0; i < rows_.size(); ++i) {
    if (!rows_[i]) continue;
    const Row& r = *rows_[i];
    t.ids.push_back(layout_.ids[i]);
    t.statuses.push_back(r.done ? "done" : "failed");
    t.errors.push_back(r.error);
    t.wall_time_s.push_back(r.wall_time_s);
    if (!layout_.probability.empty()) t.probability.push_back(layout_.probability[i]);
    for (std::size_t k = 0; k < layout_.parameters.size(); ++k) {
      const auto& p = layout_.parameters[k];
      if (p.numeric)
        t.parameters[k].numbers.push_back(p.numbers[i]);
      else
        t.parameters[k].texts.push_back(p.texts[i]);
    }
    for (auto& s : t.statistics) s.resize(s.size() + nc, nan);
    const std::size_t base = (t.ids.size() - 1) * nc;
    for (const auto& [c, values] : r.channels)
      for (std::size_t k = 0; k < values.size(); ++k) t.statistics[k][base + c] = values[k];
  }
  return t;
}

void CampaignStore::rebuild() {
  const auto t0 = std::chrono::steady_clock::now();
  io::write_index_file(paths_.index, table());
  dirty_ = false;
  last_rebuild_s_ = seconds_since(t0);
  index_write_s_ += last_rebuild_s_;
  ++rebuilds_;
  last_rebuild_at_ = std::chrono::steady_clock::now();
}

bool CampaignStore::rebuild_if_due() {
  if (!dirty_) return false;
  const double wait = std::max(min_interval_s_, 20.0 * last_rebuild_s_);
  if (rebuilds_ > 0 && seconds_since(last_rebuild_at_) < wait) return false;
  rebuild();
  return true;
}

}  // namespace floatsweep::scheduler
