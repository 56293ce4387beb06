#include "engine/post/channels.hpp"

#include "engine/post/spectrum.hpp"
#include "engine/post/statistics.hpp"

namespace floatsweep::engine::post {
namespace {

std::string channel_name(const core::Dataset& d, std::size_t col) {
  if (d.columns() == 1) return d.path;
  const auto slash = d.path.rfind('/');
  return d.path.substr(0, slash + 1) + d.column_names[col];
}

}  // namespace

std::vector<core::ChannelSummary> summarise_channels(const std::vector<core::Dataset>& datasets,
                                                     double dt_s) {
  std::vector<core::ChannelSummary> out;
  for (const auto& d : datasets) {
    const std::size_t nc = d.columns();
    const std::size_t nt = nc ? d.values.size() / nc : 0;
    if (nt == 0 || !d.summarise) continue;
    for (std::size_t c = 0; c < nc; ++c) {
      std::vector<double> x(nt);
      for (std::size_t i = 0; i < nt; ++i) x[i] = d.values[i * nc + c];
      core::ChannelSummary s;
      s.name = channel_name(d, c);
      s.units = d.column_units[c];
      s.statistics = compute_statistics(x, dt_s);
      s.spectrum = welch_spectrum(x, dt_s);
      out.push_back(std::move(s));
    }
  }
  return out;
}

}  // namespace floatsweep::engine::post
