#pragma once
// `floatsweep post`: the fatigue and extremes of one case's tension and motion channels,
// and the post/ group they are written back as (docs/usage.md, "Post-processing").

#include <cstddef>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "engine/post/extremes.hpp"
#include "engine/post/fatigue_curves.hpp"
#include "engine/post/rainflow.hpp"
#include "io/case_components.hpp"
#include "io/case_records.hpp"
#include "io/post_results.hpp"

namespace floatsweep::scheduler::cli {

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct PostOptions {
  std::string curves_path;      ///< --curves FILE: user curves (YAML or CSV)
  double skip_s = 0.0;          ///< --skip: the start-up transient left out (s)
  double safety_factor = kNaN;  ///< --safety-factor: MBL / extreme tension required
  double non_exceedance = 0.9;  ///< --non-exceedance: level of the Gumbel maximum
  std::string seed_parameter;   ///< --seed-parameter; "" = every parameter whose path ends in seed
  std::size_t histogram_bins = 32;
};

struct ChannelFatigue {
  std::string channel, units, component;
  std::string curve, standard, edition;  ///< "" when the component names no curve
  double cycles = 0.0;                   ///< counted, half cycles as 0.5
  double damage = kNaN;                  ///< over the record (-)
  double life_years = kNaN;
  double reference = kNaN;      ///< the breaking strength (N, T-N) or nominal area (m^2, S-N)
  std::string reference_units;  ///< "N" or "m^2"
  engine::post::RangeHistogram histogram;  ///< ranges in N
};

struct CaseFatigue {
  std::string id;
  double duration_s = 0.0;  ///< the record after --skip
  std::vector<ChannelFatigue> channels;
};

/// Rainflow and Miner per tension channel. Throws core::InputError when a component names a
/// curve that neither the built-in set nor `user_curves` has, or lacks its reference.
CaseFatigue case_fatigue(const io::CaseRecords& records, const io::CaseComponents& components,
                         std::span<const engine::post::FatigueCurve> user_curves,
                         const PostOptions& options);

struct ChannelExtreme {
  std::string channel, units;
  engine::post::ChannelExtremes extremes;
  std::size_t peaks = 0;      ///< cycle peaks in the Weibull fit
  double mpm = kNaN;          ///< the Weibull MPM, the Rayleigh one where the fit fails
  double mbl_n = kNaN;        ///< tension channels whose component has an mbl
  double utilisation = kNaN;  ///< mpm / mbl
  std::optional<bool> pass;   ///< with --safety-factor: utilisation x factor <= 1
};

struct CaseExtremes {
  std::string id;
  double duration_s = 0.0;
  std::vector<ChannelExtreme> channels;
};

CaseExtremes case_extremes(const io::CaseRecords& records, const io::CaseComponents& components,
                           const PostOptions& options);

/// The samples of each channel at or after time[0] + skip_s (s); the duration they span.
io::CaseRecords after_skip(io::CaseRecords records, double skip_s, double& duration_s);

/// /cases/<id>/post for the fatigue or the extremes of a case.
io::PostGroup fatigue_group(const CaseFatigue& f);
io::PostGroup extremes_group(const CaseExtremes& e);

}  // namespace floatsweep::scheduler::cli
