#include "scheduler/cli/post_case.hpp"

#include <cmath>

#include "engine/core/errors.hpp"
#include "engine/post/damage.hpp"

namespace floatsweep::scheduler::cli {

namespace post = engine::post;

namespace {

const post::FatigueCurve& curve_of(const io::FatigueSpec& spec,
                                   std::span<const post::FatigueCurve> user_curves) {
  if (const auto* c = post::find_curve(user_curves, spec.curve)) return *c;
  if (const auto* c = post::find_curve(post::standard_curves(), spec.curve)) return *c;
  std::string names;
  for (const auto& c : post::standard_curves()) names += (names.empty() ? "" : ", ") + c.name;
  for (const auto& c : user_curves) names += ", " + c.name;
  core::SourceLocation at = spec.where;
  at.key_path += ".curve";
  throw core::InputError(at, "a fatigue curve: " + names, "'" + spec.curve + "'");
}

post::CurveReference reference_of(const post::FatigueCurve& curve, const io::ComponentFatigue& c,
                                  double mean_tension_n) {
  const io::FatigueSpec& spec = *c.fatigue;
  post::CurveReference ref;
  ref.mean_tension_n = mean_tension_n;
  if (curve.measure == post::CurveMeasure::tension_ratio) {
    ref.breaking_strength_n = spec.reference_breaking_strength_n.value_or(c.mbl_n.value_or(kNaN));
    if (!(ref.breaking_strength_n > 0.0))
      throw core::InputError(spec.where,
                             "reference_breaking_strength (N), or an mbl of the " + c.component +
                                 ", for the T-N curve " + curve.name,
                             "neither");
  } else {
    ref.area_m2 = spec.area_m2 ? *spec.area_m2
                               : (spec.nominal_diameter_m
                                      ? post::chain_nominal_area_m2(*spec.nominal_diameter_m)
                                      : kNaN);
    if (!(ref.area_m2 > 0.0))
      throw core::InputError(spec.where,
                             "nominal_diameter (m) or area (m^2) for the S-N curve " + curve.name,
                             "neither");
  }
  return ref;
}

double mean_of(const std::vector<double>& x) {
  double s = 0.0;
  for (double v : x) s += v;
  return x.empty() ? 0.0 : s / static_cast<double>(x.size());
}

}  // namespace

io::CaseRecords after_skip(io::CaseRecords records, double skip_s, double& duration_s) {
  duration_s = 0.0;
  if (records.time_s.empty()) return records;
  std::size_t first = 0;
  while (first < records.time_s.size() && records.time_s[first] < records.time_s[0] + skip_s)
    ++first;
  records.time_s.erase(records.time_s.begin(), records.time_s.begin() + first);
  for (auto& c : records.channels) c.values.erase(c.values.begin(), c.values.begin() + first);
  if (records.time_s.size() >= 2) duration_s = records.time_s.back() - records.time_s.front();
  return records;
}

CaseFatigue case_fatigue(const io::CaseRecords& records, const io::CaseComponents& components,
                         std::span<const post::FatigueCurve> user_curves,
                         const PostOptions& options) {
  CaseFatigue out;
  out.id = records.id;
  const io::CaseRecords r = after_skip(records, options.skip_s, out.duration_s);
  for (const auto& ch : r.channels) {
    if (!io::is_tension_channel(ch.name) || ch.values.size() < 2) continue;
    ChannelFatigue f;
    f.channel = ch.name;
    f.units = ch.units;
    const auto cycles = post::rainflow(ch.values);
    for (const auto& c : cycles) f.cycles += c.count;
    f.histogram = post::range_histogram(cycles, options.histogram_bins);
    const io::ComponentFatigue* comp = components.of_channel(ch.name);
    if (comp) f.component = comp->component;
    if (comp && comp->fatigue) {
      const post::FatigueCurve& curve = curve_of(*comp->fatigue, user_curves);
      const post::CurveReference ref = reference_of(curve, *comp, mean_of(ch.values));
      f.curve = curve.name;
      f.standard = curve.standard;
      f.edition = curve.edition;
      const bool tn = curve.measure == post::CurveMeasure::tension_ratio;
      f.reference = tn ? ref.breaking_strength_n : ref.area_m2;
      f.reference_units = tn ? "N" : "m^2";
      f.damage = post::miner_damage(cycles, curve, ref);
      f.life_years = post::life_years(f.damage, out.duration_s);
    }
    out.channels.push_back(std::move(f));
  }
  return out;
}

CaseExtremes case_extremes(const io::CaseRecords& records, const io::CaseComponents& components,
                           const PostOptions& options) {
  CaseExtremes out;
  out.id = records.id;
  const io::CaseRecords r = after_skip(records, options.skip_s, out.duration_s);
  for (const auto& ch : r.channels) {
    if (ch.values.size() < 2) continue;
    ChannelExtreme e;
    e.channel = ch.name;
    e.units = ch.units;
    e.extremes = post::channel_extremes(ch.values);
    if (!(e.extremes.std > 0.0)) continue;  // a held DOF, a slack spring: nothing to say
    e.peaks = post::cycle_peaks(ch.values, e.extremes.mean).size();
    e.mpm =
        std::isfinite(e.extremes.weibull_mpm) ? e.extremes.weibull_mpm : e.extremes.rayleigh_mpm;
    if (io::is_tension_channel(ch.name)) {
      const io::ComponentFatigue* comp = components.of_channel(ch.name);
      if (comp && comp->mbl_n) {
        e.mbl_n = *comp->mbl_n;
        e.utilisation = e.mpm / e.mbl_n;
        if (std::isfinite(options.safety_factor) && std::isfinite(e.utilisation))
          e.pass = e.utilisation * options.safety_factor <= 1.0;
      }
    }
    out.channels.push_back(std::move(e));
  }
  return out;
}

io::PostGroup fatigue_group(const CaseFatigue& f) {
  io::PostGroup g;
  g.parent = "/cases/" + f.id;
  g.section = "fatigue";
  g.numbers.push_back({"duration", {f.duration_s}, true, "s"});
  for (const auto& c : f.channels) {
    const std::string p = c.channel + "/";
    g.numbers.push_back({p + "cycles", {c.cycles}, true, "1"});
    g.numbers.push_back({p + "damage", {c.damage}, true, "1"});
    g.numbers.push_back({p + "life_years", {c.life_years}, true, "year"});
    g.numbers.push_back({p + "range_lower", c.histogram.range_lower, false, c.units});
    g.numbers.push_back({p + "range_upper", c.histogram.range_upper, false, c.units});
    g.numbers.push_back({p + "range_cycles", c.histogram.cycles, false, "1"});
    if (!c.curve.empty()) {
      g.texts.push_back({p + "curve", c.curve});
      g.texts.push_back({p + "standard", c.standard + ", " + c.edition});
      g.numbers.push_back({p + "reference", {c.reference}, true, c.reference_units});
    }
  }
  return g;
}

io::PostGroup extremes_group(const CaseExtremes& e) {
  io::PostGroup g;
  g.parent = "/cases/" + e.id;
  g.section = "extremes";
  g.numbers.push_back({"duration", {e.duration_s}, true, "s"});
  for (const auto& c : e.channels) {
    const std::string p = c.channel + "/";
    g.numbers.push_back({p + "max", {c.extremes.max}, true, c.units});
    g.numbers.push_back(
        {p + "upcrossings", {static_cast<double>(c.extremes.upcrossings)}, true, "1"});
    g.numbers.push_back({p + "rayleigh_mpm", {c.extremes.rayleigh_mpm}, true, c.units});
    g.numbers.push_back({p + "weibull_shape", {c.extremes.weibull.shape}, true, "1"});
    g.numbers.push_back({p + "weibull_scale", {c.extremes.weibull.scale}, true, c.units});
    g.numbers.push_back({p + "mpm", {c.mpm}, true, c.units});
    if (std::isfinite(c.mbl_n)) {
      g.numbers.push_back({p + "mbl", {c.mbl_n}, true, "N"});
      g.numbers.push_back({p + "utilisation", {c.utilisation}, true, "1"});
    }
    if (c.pass) g.numbers.push_back({p + "pass", {*c.pass ? 1.0 : 0.0}, true, "1"});
  }
  return g;
}

}  // namespace floatsweep::scheduler::cli
