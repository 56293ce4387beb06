#include "scheduler/campaign/design.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <numeric>

#include "scheduler/campaign/case_id.hpp"
#include "scheduler/campaign/lhs.hpp"

namespace floatsweep::scheduler {

std::vector<KeyPath> parameter_paths(const CampaignSpec& spec) {
  std::vector<KeyPath> paths;
  for (const auto& p : spec.parameters) {
    try {
      paths.push_back(parse_key_path(p.path));
    } catch (const KeyPathError& e) {
      throw core::InputError(p.path_where,
                             "a key path such as connections[hawser].stiffness or "
                             "bodies[shuttle].position[0]",
                             "'" + p.path + "': " + e.detail());
    }
    try {
      resolve_key_path(spec.base, paths.back());
    } catch (const KeyPathError& e) {
      throw core::InputError(p.path_where, "a key path into the base case (" + spec.base_file + ")",
                             e.what());
    }
  }
  return paths;
}

namespace {

std::vector<std::vector<YAML::Node>> grid(const CampaignSpec& spec) {
  const auto& ps = spec.parameters;
  std::size_t count = 1;
  for (const auto& p : ps) count *= p.values.size();
  std::vector<std::vector<YAML::Node>> points;
  points.reserve(count);
  std::vector<std::size_t> digit(ps.size(), 0);  // a mixed-radix counter, last digit fastest
  for (std::size_t c = 0; c < count; ++c) {
    std::vector<YAML::Node> point;
    for (std::size_t i = 0; i < ps.size(); ++i) point.push_back(ps[i].values[digit[i]]);
    points.push_back(std::move(point));
    for (std::size_t i = ps.size(); i-- > 0;) {
      if (++digit[i] < ps[i].values.size()) break;
      digit[i] = 0;
    }
  }
  return points;
}

std::vector<std::vector<YAML::Node>> zip(const CampaignSpec& spec) {
  const auto& ps = spec.parameters;
  const std::size_t count = ps.empty() ? 0 : ps.front().values.size();
  std::vector<std::vector<YAML::Node>> points(count);
  for (std::size_t c = 0; c < count; ++c)
    for (const auto& p : ps) points[c].push_back(p.values.at(c));
  return points;
}

// The stratum of x when [min, max] is cut into n.
std::size_t stratum_of(double x, double min, double max, std::size_t n) {
  const double s = std::floor((x - min) / (max - min) * static_cast<double>(n));
  return s < 0 ? 0 : std::min(static_cast<std::size_t>(s), n - 1);
}

// x with as few significant digits (from 6) as keep it inside its stratum: tables and
// results then show 2276.54, not 2276.538666399876. std::to_chars rounds exactly, so this
// is the same on every platform.
double readable(double x, double min, double max, std::size_t n) {
  const std::size_t k = stratum_of(x, min, max, n);
  char buf[64];
  for (int digits = 6; digits < 17; ++digits) {
    const auto r = std::to_chars(buf, buf + sizeof buf, x, std::chars_format::general, digits);
    double y = x;
    std::from_chars(buf, r.ptr, y);
    if (y >= min && y < max && stratum_of(y, min, max, n) == k) return y;
  }
  return x;
}

std::vector<std::vector<YAML::Node>> lhs(const CampaignSpec& spec) {
  const auto& ps = spec.parameters;
  std::vector<std::size_t> by_name(ps.size());
  std::iota(by_name.begin(), by_name.end(), std::size_t{0});
  std::sort(by_name.begin(), by_name.end(),
            [&](std::size_t a, std::size_t b) { return ps[a].name < ps[b].name; });
  const auto unit = latin_hypercube(spec.samples, ps.size(), spec.seed);
  std::vector<std::vector<YAML::Node>> points(spec.samples, std::vector<YAML::Node>(ps.size()));
  for (std::size_t c = 0; c < spec.samples; ++c) {
    for (std::size_t d = 0; d < ps.size(); ++d) {
      const auto& p = ps[by_name[d]];
      const double x = readable(p.min + (p.max - p.min) * unit[c][d], p.min, p.max, spec.samples);
      points[c][by_name[d]].reset(YAML::Node(canonical_number(x)));
    }
  }
  return points;
}

}  // namespace

std::vector<std::vector<YAML::Node>> design_points(const CampaignSpec& spec) {
  switch (spec.design) {
    case CampaignDesign::grid:
      return grid(spec);
    case CampaignDesign::zip:
      return zip(spec);
    case CampaignDesign::lhs:
      return lhs(spec);
  }
  return {};
}

}  // namespace floatsweep::scheduler
