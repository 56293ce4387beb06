// format_case_list (declared in expand.hpp): the --list table.

#include <algorithm>

#include "scheduler/campaign/expand.hpp"

namespace floatsweep::scheduler {

std::string format_case_list(const std::vector<CaseSpec>& cases) {
  std::vector<std::string> names;
  if (!cases.empty())
    for (const auto& [name, value] : cases.front().parameters) names.push_back(name);

  std::vector<std::vector<std::string>> rows;
  rows.push_back({"id"});
  rows.back().insert(rows.back().end(), names.begin(), names.end());
  for (const auto& c : cases) {
    std::vector<std::string> row = {c.id};
    for (const auto& name : names) {
      const auto it = c.parameters.find(name);
      row.push_back(it == c.parameters.end() ? "-" : it->second);
    }
    rows.push_back(std::move(row));
  }

  std::vector<std::size_t> width(names.size() + 1, 0);
  for (const auto& row : rows)
    for (std::size_t i = 0; i < row.size(); ++i) width[i] = std::max(width[i], row[i].size());

  std::string out;
  for (const auto& row : rows) {
    for (std::size_t i = 0; i < row.size(); ++i) {
      out += row[i];
      if (i + 1 < row.size()) out += std::string(width[i] - row[i].size() + 2, ' ');
    }
    out += '\n';
  }
  return out;
}

}  // namespace floatsweep::scheduler
