// environment: water, waves, wind, seabed, current; and the hydro data sets.

#include <algorithm>
#include <filesystem>
#include <limits>
#include <numbers>

#include "io/case_reader_internal.hpp"

namespace floatsweep::io::detail {

namespace {

// Discretisation range defaults: 0.2-2.0 rad/s (periods 3-31 s) holds the energy of
// sea states with Tp from about 4 to 25 s.
constexpr double kOmegaMinDefault = 0.2;
constexpr double kOmegaMaxDefault = 2.0;
constexpr double kGammaDefault = 3.3;  // DNV-RP-C205 3.5.5.5, the North Sea average
constexpr long long kComponentsDefault = 100;

model::Waves read_waves(const YamlNode& w) {
  w.expect_map("a mapping of wave keys (spectrum, hs, tp, heading, ...)");
  model::Waves waves;
  static const std::vector<std::string> kinds = {"none", "jonswap", "pierson_moskowitz", "regular"};
  const std::size_t kind = w.required_enum("spectrum", kinds);
  waves.spectrum = static_cast<model::WaveSpectrum>(kind);
  switch (waves.spectrum) {
    case model::WaveSpectrum::none:
      w.check_keys({"spectrum"}, "(no other wave keys with spectrum: none)");
      return waves;
    case model::WaveSpectrum::regular:
      w.check_keys({"spectrum", "height", "period", "heading"}, "(keys of regular waves)");
      waves.height_m = w.required_positive("height", "m, crest to trough");
      waves.period_s = w.required_positive("period", "s");
      waves.heading_deg = w.required_number("heading", "deg, direction of travel");
      return waves;
    case model::WaveSpectrum::jonswap:
      w.check_keys({"spectrum", "hs", "tp", "gamma", "normalisation", "heading", "omega_min",
                    "omega_max", "components", "seed"},
                   "(keys of a JONSWAP sea)");
      // exact (default): the variance is Hs^2/16; dnv: DNV-RP-C205's A = 1 - 0.287 ln gamma.
      waves.normalisation =
          static_cast<model::WaveNormalisation>(w.enum_or("normalisation", {"exact", "dnv"}, 0));
      break;
    case model::WaveSpectrum::pierson_moskowitz:
      // Pierson-Moskowitz is exact in both normalisations: the key would mean nothing.
      w.check_keys(
          {"spectrum", "hs", "tp", "heading", "omega_min", "omega_max", "components", "seed"},
          "(keys of a Pierson-Moskowitz sea; gamma and normalisation are JONSWAP's)");
      break;
  }
  waves.hs_m = w.required_positive("hs", "m, significant wave height");
  waves.tp_s = w.required_positive("tp", "s, peak period");
  // Pierson-Moskowitz is JONSWAP with gamma = 1.
  waves.gamma = waves.spectrum == model::WaveSpectrum::jonswap ? kGammaDefault : 1.0;
  if (auto g = w.find("gamma")) waves.gamma = g->as_number_in(1.0, 10.0);
  waves.heading_deg = w.required_number("heading", "deg, direction of travel");
  waves.omega_min_rad_s = w.positive_or("omega_min", kOmegaMinDefault, "rad/s");
  waves.omega_max_rad_s = w.positive_or("omega_max", kOmegaMaxDefault, "rad/s");
  if (waves.omega_max_rad_s <= waves.omega_min_rad_s) {
    const YamlNode at = w.find("omega_max") ? *w.find("omega_max") : w;
    at.fail("omega_max greater than omega_min (" + format_number(waves.omega_min_rad_s) + " rad/s)",
            format_number(waves.omega_max_rad_s) + " rad/s");
  }
  const double omega_p = 2.0 * std::numbers::pi / waves.tp_s;
  if (omega_p < waves.omega_min_rad_s || omega_p > waves.omega_max_rad_s)
    w.at("tp").fail("a peak frequency 2 pi / tp inside omega_min..omega_max (" +
                        format_number(waves.omega_min_rad_s) + " to " +
                        format_number(waves.omega_max_rad_s) + " rad/s)",
                    "tp = " + format_number(waves.tp_s) +
                        " s, 2 pi / tp = " + format_number(omega_p) + " rad/s");
  waves.components = static_cast<int>(w.integer_or("components", kComponentsDefault, 1));
  waves.components_where = w.find("components") ? w.find("components")->where() : w.where();
  waves.seed =
      static_cast<std::uint64_t>(w.integer_or("seed", 1, 0, std::numeric_limits<long long>::max()));
  return waves;
}

model::Wind read_wind(const YamlNode& w) {
  w.expect_map("a mapping of wind keys (spectrum, speed, heading, ...)");
  model::Wind wind;
  static const std::vector<std::string> kinds = {"none", "api", "npd", "constant"};
  wind.spectrum = static_cast<model::WindSpectrum>(w.required_enum("spectrum", kinds));
  switch (wind.spectrum) {
    case model::WindSpectrum::none:
      w.check_keys({"spectrum"}, "(no other wind keys with spectrum: none)");
      return wind;
    case model::WindSpectrum::constant:
      w.check_keys({"spectrum", "speed", "reference_height", "heading"},
                   "(keys of a constant wind; seed is for api and npd)");
      break;
    case model::WindSpectrum::api:
    case model::WindSpectrum::npd:
      w.check_keys({"spectrum", "speed", "reference_height", "heading", "seed"},
                   "(keys of a wind spectrum)");
      break;
  }
  wind.speed_m_s = w.required_non_negative("speed", "m/s, 1-hour mean at reference_height");
  wind.reference_height_m = w.positive_or("reference_height", 10.0, "m above the surface");
  wind.heading_deg = w.required_number("heading", "deg, direction of travel");
  wind.seed =
      static_cast<std::uint64_t>(w.integer_or("seed", 1, 0, std::numeric_limits<long long>::max()));
  return wind;
}

model::Seabed read_seabed(const YamlNode& s) {
  s.check_keys({"stiffness", "damping", "friction"});
  model::Seabed seabed;
  seabed.stiffness_pa_per_m = s.non_negative_or("stiffness", 3.0e6, "Pa/m");
  seabed.damping_pa_s_per_m = s.non_negative_or("damping", 3.0e5, "Pa s/m");
  seabed.friction = s.non_negative_or("friction", 0.0, "Coulomb coefficient");
  return seabed;
}

model::Current read_current(const YamlNode& cur, double water_depth_m) {
  cur.check_keys({"heading", "profile"});
  model::Current current;
  current.heading_deg = cur.required_number("heading", "deg, direction of travel");
  const YamlNode profile = cur.at("profile", "a list of [depth (m), speed (m/s)] pairs");
  const auto points = profile.items("a list of [depth (m, positive down), speed (m/s)] pairs");
  if (points.size() < 2)
    profile.fail("at least 2 [depth, speed] points",
                 std::to_string(points.size()) + (points.size() == 1 ? " point" : " points"));
  const double tol = 1e-6 * water_depth_m;
  for (const auto& p : points) {
    if (!p.is_list() || p.size() != 2)
      p.fail("a pair [depth (m, positive down), speed (m/s)]",
             p.is_list() ? "a list of " + std::to_string(p.size()) : p.describe());
    model::CurrentPoint cp;
    cp.depth_m = p.item(0).as_non_negative("m below the surface");
    cp.speed_m_s = p.item(1).as_non_negative("m/s");
    if (!current.profile.empty() && cp.depth_m <= current.profile.back().depth_m)
      p.item(0).fail("depths strictly increasing (deeper than " +
                         format_number(current.profile.back().depth_m) + " m)",
                     format_number(cp.depth_m) + " m");
    if (cp.depth_m > water_depth_m + tol)
      p.item(0).fail("a depth within the water column (at most water_depth = " +
                         format_number(water_depth_m) + " m)",
                     format_number(cp.depth_m) + " m");
    current.profile.push_back(cp);
  }
  return current;
}

}  // namespace

model::Environment read_environment(const YamlNode& env) {
  env.expect_map("a mapping of environment keys (water_depth, waves, ...)");
  env.check_keys({"water_depth", "water_density", "air_density", "gravity", "waves", "wind",
                  "seabed", "current"});
  model::Environment e;
  e.water_depth_m = env.required_positive("water_depth", "m");
  e.water_density_kg_m3 = env.positive_or("water_density", 1025.0, "kg/m^3");
  e.air_density_kg_m3 = env.positive_or("air_density", 1.225, "kg/m^3");
  e.gravity_m_s2 = env.positive_or("gravity", 9.80665, "m/s^2");
  if (auto w = env.find("waves")) e.waves = read_waves(*w);
  if (auto w = env.find("wind")) e.wind = read_wind(*w);
  if (auto s = env.find("seabed")) e.seabed = read_seabed(*s);
  if (auto c = env.find("current")) e.current = read_current(*c, e.water_depth_m);
  return e;
}

std::vector<model::HydroSet> read_hydro(const YamlNode& list, const std::string& base_dir) {
  std::vector<model::HydroSet> sets;
  std::vector<std::string> names;
  for (const auto& item : list.items("a list of hydrodynamic data sets {name, wamit}")) {
    item.expect_map("a data set {name, wamit, length_scale}");
    item.check_keys({"name", "wamit", "length_scale", "memory", "body_positions"});
    model::HydroSet h;
    h.where = item.where();
    h.name = read_unique_name(item, names, "hydro set");
    const YamlNode w = item.at("wamit", "path of the WAMIT output, without extension");
    const std::string path = w.as_string("a path to WAMIT output, without extension");
    // The reader adds .1 .3 .hst ...; a path with one of them is a mistake, not a choice.
    static const std::vector<std::string> exts = {".1", ".2",   ".3",   ".hst", ".8",
                                                  ".9", ".12d", ".12s", ".out", ".gdf"};
    const std::string ext = std::filesystem::path(path).extension().string();
    if (std::find(exts.begin(), exts.end(), ext) != exts.end())
      w.fail("a WAMIT path without extension (e.g. 'hydro/tandem')", "'" + path + "'");
    h.wamit_path = resolve_path(base_dir, path);
    h.wamit_where = w.where();
    h.length_scale_m = item.positive_or("length_scale", 1.0, "m, WAMIT ULEN");
    h.memory_s = item.positive_or("memory", 60.0, "s, length of the radiation memory");
    if (auto p = item.find("body_positions")) {
      for (const auto& row : p->items("a list of [x, y, yaw] (m, m, deg), one per body of the set"))
        h.body_positions.push_back(row.as_vec3("m, m, deg"));
    }
    sets.push_back(std::move(h));
  }
  return sets;
}

}  // namespace floatsweep::io::detail
