#include "io/fatigue_curve_file.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>
#include <sstream>

#include "engine/core/errors.hpp"
#include "io/text_file.hpp"
#include "io/yaml_access.hpp"

namespace floatsweep::io {

namespace {

using engine::post::CurveMeasure;
using engine::post::FatigueCurve;

void check_name(const core::SourceLocation& where, const std::string& name,
                std::set<std::string>& seen) {
  if (engine::post::find_curve(engine::post::standard_curves(), name))
    throw core::InputError(where, "a name other than a built-in curve's", "'" + name + "'");
  if (!seen.insert(name).second)
    throw core::InputError(where, "a name not used by another curve of the file",
                           "'" + name + "' again");
}

std::vector<FatigueCurve> parse_yaml_curves(const std::string& text, const std::string& label) {
  const YamlNode root(parse_yaml(text, label), label, "");
  root.expect_map("a mapping {curves: [...]}");
  root.check_keys({"curves"});
  std::vector<FatigueCurve> out;
  std::set<std::string> seen;
  for (const auto& item : root.at("curves", "a list of curves").items("a list of curves")) {
    item.expect_map("a curve {name, type, m, k | log10_k, log10_k_per_mean_ratio, source}");
    item.check_keys({"name", "type", "m", "k", "log10_k", "log10_k_per_mean_ratio", "source"});
    FatigueCurve c;
    c.name = item.required_string("name", "the curve's name");
    check_name(item.at("name").where(), c.name, seen);
    c.measure = item.required_enum("type", {"tn", "sn"}) == 0 ? CurveMeasure::tension_ratio
                                                              : CurveMeasure::stress_mpa;
    c.m = item.required_positive("m", "-, the inverse slope");
    const std::string which = item.exactly_one_of({"k", "log10_k"}, "the curve's constant");
    c.log10_k = which == "k" ? std::log10(item.required_positive("k", "cycles (tn) or MPa^m (sn)"))
                             : item.required_number("log10_k");
    c.log10_k_per_mean_ratio = item.number_or("log10_k_per_mean_ratio", 0.0, "-");
    c.standard = "user";
    c.edition = label + (item.has("source") ? ": " + item.required_string("source") : "");
    out.push_back(std::move(c));
  }
  return out;
}

std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ',')) {
    const auto b = cell.find_first_not_of(" \t\r");
    const auto e = cell.find_last_not_of(" \t\r");
    cells.push_back(b == std::string::npos ? "" : cell.substr(b, e - b + 1));
  }
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

std::vector<FatigueCurve> parse_csv_curves(const std::string& text, const std::string& label) {
  const std::vector<std::string> required = {"name", "type", "m", "k"};
  const std::vector<std::string> optional = {"log10_k_per_mean_ratio", "source"};
  std::istringstream in(text);
  std::string line;
  int line_no = 0;
  std::vector<std::string> header;
  std::vector<FatigueCurve> out;
  std::set<std::string> seen;
  auto at = [&](const std::string& key) { return core::SourceLocation{label, line_no, 0, key}; };
  while (std::getline(in, line)) {
    ++line_no;
    if (line.find_first_not_of(" \t\r") == std::string::npos || line[0] == '#') continue;
    const auto cells = split_csv(line);
    if (header.empty()) {
      header = cells;
      for (std::size_t i = 0; i < header.size(); ++i) {
        const bool known = i < required.size() ? header[i] == required[i]
                                               : std::find(optional.begin(), optional.end(),
                                                           header[i]) != optional.end();
        if (!known)
          throw core::InputError(at("header"),
                                 "the header name,type,m,k[,log10_k_per_mean_ratio][,source]",
                                 "'" + header[i] + "' as column " + std::to_string(i + 1));
      }
      if (header.size() < required.size())
        throw core::InputError(at("header"), "the columns name,type,m,k",
                               std::to_string(header.size()) + " columns");
      continue;
    }
    if (cells.size() != header.size())
      throw core::InputError(at(""), std::to_string(header.size()) + " values, one per column",
                             std::to_string(cells.size()));
    FatigueCurve c;
    c.standard = "user";
    c.edition = label;
    auto number = [&](std::size_t i, bool positive) {
      double v = 0.0;
      if (!parse_number(cells[i], v) || (positive && !(v > 0.0)))
        throw core::InputError(at(header[i]), positive ? "a positive number" : "a number",
                               "'" + cells[i] + "'");
      return v;
    };
    c.name = cells[0];
    if (c.name.empty()) throw core::InputError(at("name"), "the curve's name", "nothing");
    check_name(at("name"), c.name, seen);
    if (cells[1] != "tn" && cells[1] != "sn")
      throw core::InputError(at("type"), "tn or sn", "'" + cells[1] + "'");
    c.measure = cells[1] == "tn" ? CurveMeasure::tension_ratio : CurveMeasure::stress_mpa;
    c.m = number(2, true);
    c.log10_k = std::log10(number(3, true));
    for (std::size_t i = required.size(); i < header.size(); ++i) {
      if (header[i] == "log10_k_per_mean_ratio") c.log10_k_per_mean_ratio = number(i, false);
      if (header[i] == "source" && !cells[i].empty()) c.edition = label + ": " + cells[i];
    }
    out.push_back(std::move(c));
  }
  if (header.empty()) throw core::InputError(at("header"), "a header line", "an empty file");
  return out;
}

}  // namespace

std::vector<FatigueCurve> parse_curve_file(const std::string& text, const std::string& label) {
  const std::string ext = std::filesystem::path(label).extension().string();
  if (ext == ".csv") return parse_csv_curves(text, label);
  if (ext == ".yaml" || ext == ".yml") return parse_yaml_curves(text, label);
  throw core::InputError(core::SourceLocation{label, 0, 0, ""},
                         "a curve file ending in .yaml, .yml or .csv", "'" + ext + "'");
}

std::vector<FatigueCurve> read_curve_file(const std::string& path) {
  return parse_curve_file(read_text_file(path), path);
}

}  // namespace floatsweep::io
